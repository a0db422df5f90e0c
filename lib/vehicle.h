/* vehicle: the vehicle file (schema vehicle/1), read by trajopt and bemt.
 *
 * The longitudinal model flies the rotors in two groups: the front rotors
 * (hub ahead of the centre of gravity) share one thrust coefficient, the rear
 * rotors another (symmetric flight, docs/physics.md §2.1). */
#ifndef VTOL_VEHICLE_H
#define VTOL_VEHICLE_H

#include "err.h"

#define VEHICLE_MAX_ROTORS 16

struct vehicle_rotor {
    char name[32];
    double hub_x_m, hub_y_m, hub_z_m; /* body frame: x nose, y right, z down */
    int spin;                         /* +1 counter-clockwise seen from above */
    int front;                        /* 1: front group, 0: rear group */
};

struct vehicle {
    char name[128];
    double mass_kg, Iyy_kgm2, drag_area_m2;
    double R_m, hub_radius_m, solidity, twist_rad, lift_slope_prad, cd0;
    double omega_radps, k_induced, ct_max, cp_max, power_available_W;
    int blades;
    int nrotors;
    struct vehicle_rotor rotor[VEHICLE_MAX_ROTORS];
    int n_front, n_rear;        /* rotors in each group */
    double x_front_m, x_rear_m; /* hub x of each group */
    char blade_file[1024];      /* resolved against the vehicle file; "" if none */
    double blade_scale;
    char rotor_map[1024]; /* rotormap/1 file resolved against the vehicle file; "" if none */
};

/* Loads and checks a vehicle file: the keys against vehicle/1, then the values
 * (positive sizes, one value per rotor in every per-rotor key, spins of +-1,
 * the front and rear groups each at one hub x, on both sides of the centre of
 * gravity).  Errors name the file and line. */
int vehicle_load(const char *path, struct vehicle *v, struct err *e);

#endif

/* fuzz_vehicle: a fuzz target for the vehicle file (vehicle/1, lib/vehicle.c
 * through lib/kv.c).  The input is the file.  A vehicle that loads must
 * hold finite numbers only (but cp_max, infinite when not given): the
 * schema's ranges refuse the rest. */
#include "fuzz.h"
#include "vehicle.h"

#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static struct vehicle v;
    struct err e;
    if (vehicle_load(fuzz_file("fuzz.vehicle", data, size), &v, &e) != 0) return 0;
    const double num[] = {
        v.mass_kg,    v.Iyy_kgm2,  v.drag_area_m2,      v.R_m,       v.hub_radius_m,
        v.solidity,   v.twist_rad, v.lift_slope_prad,   v.cd0,       v.omega_radps,
        v.k_induced,  v.ct_max,    v.power_available_W, v.x_front_m, v.x_rear_m,
        v.blade_scale};
    for (size_t i = 0; i < sizeof num / sizeof num[0]; i++)
        if (!isfinite(num[i]))
            fuzz_finding("vehicle_load accepted a non-finite value (field %zu: %g)", i, num[i]);
    if (!(v.cp_max > 0)) fuzz_finding("vehicle_load accepted cp_max = %g", v.cp_max);
    if (v.nrotors < 1 || v.nrotors > VEHICLE_MAX_ROTORS || v.blades < 1)
        fuzz_finding("vehicle_load accepted %d rotors of %d blades", v.nrotors, v.blades);
    for (int r = 0; r < v.nrotors; r++)
        if (!isfinite(v.rotor[r].hub_x_m) || !isfinite(v.rotor[r].hub_y_m) ||
            !isfinite(v.rotor[r].hub_z_m) || (v.rotor[r].spin != 1 && v.rotor[r].spin != -1))
            fuzz_finding("vehicle_load accepted rotor %d at (%g, %g, %g), spin %d", r,
                         v.rotor[r].hub_x_m, v.rotor[r].hub_y_m, v.rotor[r].hub_z_m,
                         v.rotor[r].spin);
    return 0;
}

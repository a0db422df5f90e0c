#include "vehicle.h"

#include "kv.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A key's value, or dflt where the file does not set it.  Every value is in
 * the range of its key (schemas/vehicle-1.schema), which kv_load checks. */
static double num_or(const struct kv *kv, const char *key, double dflt)
{
    return kv_lines(kv, key) ? kv_num(kv, key, 0, 0) : dflt;
}

static int load_rotors(const struct kv *kv, struct vehicle *v, struct err *e)
{
    int n = kv_count(kv, "rotors", 0);
    if (n > VEHICLE_MAX_ROTORS)
        return kv_error(kv, "rotors", e, "%d rotors, at most %d", n, VEHICLE_MAX_ROTORS);
    static const char *per_rotor[] = {"hub_x_m", "hub_y_m", "hub_z_m", "spin"};
    for (int k = 0; k < 4; k++)
        if (kv_count(kv, per_rotor[k], 0) != n)
            return kv_error(kv, per_rotor[k], e, "%d values for %d rotors",
                            kv_count(kv, per_rotor[k], 0), n);
    v->nrotors = n;
    v->n_front = v->n_rear = 0;
    for (int i = 0; i < n; i++) {
        struct vehicle_rotor *r = &v->rotor[i];
        const char *name = kv_str(kv, "rotors", 0, i);
        if (strlen(name) >= sizeof r->name)
            return kv_error(kv, "rotors", e, "rotor name '%s' is too long", name);
        for (int j = 0; j < i; j++)
            if (strcmp(v->rotor[j].name, name) == 0)
                return kv_error(kv, "rotors", e, "rotor '%s' is named twice", name);
        strcpy(r->name, name);
        r->hub_x_m = kv_num(kv, "hub_x_m", 0, i);
        r->hub_y_m = kv_num(kv, "hub_y_m", 0, i);
        r->hub_z_m = kv_num(kv, "hub_z_m", 0, i);
        r->spin = (int)kv_int(kv, "spin", 0, i);
        if (r->hub_x_m == 0)
            return kv_error(kv, "hub_x_m", e,
                            "rotor '%s' is at x = 0: the model needs front and rear rotors", name);
        r->front = r->hub_x_m > 0;
        double *gx = r->front ? &v->x_front_m : &v->x_rear_m;
        int *gn = r->front ? &v->n_front : &v->n_rear;
        if (*gn > 0 && fabs(r->hub_x_m - *gx) > 1e-9)
            return kv_error(kv, "hub_x_m", e,
                            "rotor '%s': the %s rotors must share one hub x for symmetric flight "
                            "(%g and %g)",
                            name, r->front ? "front" : "rear", *gx, r->hub_x_m);
        *gx = r->hub_x_m;
        (*gn)++;
    }
    if (!v->n_front || !v->n_rear)
        return kv_error(kv, "hub_x_m", e,
                        "the model needs rotors both ahead of and behind the "
                        "centre of gravity");
    return 0;
}

int vehicle_load(const char *path, struct vehicle *v, struct err *e)
{
    memset(v, 0, sizeof *v);
    struct kv *kv = kv_load(path, "vehicle/1", e);
    if (!kv) return -1;
    int st = -1;
    const char *name = kv_str(kv, "name", 0, 0);
    snprintf(v->name, sizeof v->name, "%s", name);
    v->blades = (int)kv_int(kv, "blades", 0, 0);
    v->twist_rad = kv_num(kv, "twist_deg", 0, 0) * M_PI / 180;
    v->mass_kg = kv_num(kv, "mass_kg", 0, 0);
    v->Iyy_kgm2 = kv_num(kv, "Iyy_kgm2", 0, 0);
    v->drag_area_m2 = kv_num(kv, "drag_area_m2", 0, 0);
    v->R_m = kv_num(kv, "R_m", 0, 0);
    v->solidity = kv_num(kv, "solidity", 0, 0);
    v->lift_slope_prad = kv_num(kv, "lift_slope_prad", 0, 0);
    v->cd0 = kv_num(kv, "cd0", 0, 0);
    v->omega_radps = kv_num(kv, "omega_radps", 0, 0);
    v->k_induced = kv_num(kv, "k_induced", 0, 0);
    v->ct_max = kv_num(kv, "ct_max", 0, 0);
    v->power_available_W = kv_num(kv, "power_available_W", 0, 0);
    v->cp_max = num_or(kv, "cp_max", INFINITY);
    v->hub_radius_m = num_or(kv, "hub_radius_m", 0.2 * v->R_m);
    v->blade_scale = num_or(kv, "blade_scale", 1);
    if (kv_lines(kv, "blade_file") &&
        !kv_path(kv, "blade_file", 0, 0, v->blade_file, sizeof v->blade_file)) {
        kv_error(kv, "blade_file", e, "the path is too long");
        goto out;
    }
    if (kv_lines(kv, "rotor_map") &&
        !kv_path(kv, "rotor_map", 0, 0, v->rotor_map, sizeof v->rotor_map)) {
        kv_error(kv, "rotor_map", e, "the path is too long");
        goto out;
    }
    st = load_rotors(kv, v, e);
out:
    kv_free(kv);
    return st;
}

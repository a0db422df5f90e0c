#include "vehicle.h"

#include "kv.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A scalar that must lie in (lo, hi]. */
static int positive(const struct kv *kv, const char *key, double hi, double *out, struct err *e)
{
    double v = kv_num(kv, key, 0, 0);
    if (!(v > 0 && v <= hi))
        return kv_error(kv, key, e, "%g is not in (0, %g]", v, hi);
    *out = v;
    return 0;
}

static int optional_positive(const struct kv *kv, const char *key, double hi, double dflt,
                             double *out, struct err *e)
{
    if (!kv_lines(kv, key)) {
        *out = dflt;
        return 0;
    }
    return positive(kv, key, hi, out, e);
}

static int load_rotors(const struct kv *kv, struct vehicle *v, struct err *e)
{
    int n = kv_count(kv, "rotors", 0);
    if (n > VEHICLE_MAX_ROTORS)
        return kv_error(kv, "rotors", e, "%d rotors, at most %d", n, VEHICLE_MAX_ROTORS);
    static const char *per_rotor[] = {"hub_x_m", "hub_y_m", "hub_z_m", "spin"};
    for (int k = 0; k < 4; k++)
        if (kv_count(kv, per_rotor[k], 0) != n)
            return kv_error(kv, per_rotor[k], e, "%d values for %d rotors", kv_count(kv, per_rotor[k], 0),
                            n);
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
        /* a vehicle's rotors lie within a kilometre of its centre of gravity */
        const char *hub_keys[3] = {"hub_x_m", "hub_y_m", "hub_z_m"};
        const double hub[3] = {r->hub_x_m, r->hub_y_m, r->hub_z_m};
        for (int k = 0; k < 3; k++)
            if (!(fabs(hub[k]) <= 1e3))
                return kv_error(kv, hub_keys[k], e, "rotor '%s': %g is not in [-1000, 1000] m",
                                name, hub[k]);
        long long s = kv_int(kv, "spin", 0, i);
        if (s != 1 && s != -1)
            return kv_error(kv, "spin", e, "rotor '%s': spin %lld is not +1 or -1", name, s);
        r->spin = (int)s;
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
        return kv_error(kv, "hub_x_m", e, "the model needs rotors both ahead of and behind the "
                                          "centre of gravity");
    return 0;
}

int vehicle_load(const char *path, struct vehicle *v, struct err *e)
{
    memset(v, 0, sizeof *v);
    struct kv *kv = kv_load(path, "vehicle/1", e);
    if (!kv)
        return -1;
    int st = -1;
    const char *name = kv_str(kv, "name", 0, 0);
    snprintf(v->name, sizeof v->name, "%s", name);
    long long blades = kv_int(kv, "blades", 0, 0);
    double twist_deg = kv_num(kv, "twist_deg", 0, 0);
    if (positive(kv, "mass_kg", 1e6, &v->mass_kg, e) || positive(kv, "Iyy_kgm2", 1e9, &v->Iyy_kgm2, e) ||
        positive(kv, "drag_area_m2", 1e3, &v->drag_area_m2, e) || positive(kv, "R_m", 100, &v->R_m, e) ||
        positive(kv, "solidity", 1, &v->solidity, e) ||
        positive(kv, "lift_slope_prad", 20, &v->lift_slope_prad, e) ||
        positive(kv, "cd0", 1, &v->cd0, e) || positive(kv, "omega_radps", 1e4, &v->omega_radps, e) ||
        positive(kv, "k_induced", 10, &v->k_induced, e) || positive(kv, "ct_max", 1, &v->ct_max, e) ||
        positive(kv, "power_available_W", 1e9, &v->power_available_W, e) ||
        optional_positive(kv, "cp_max", 1, INFINITY, &v->cp_max, e) ||
        optional_positive(kv, "hub_radius_m", v->R_m, 0.2 * v->R_m, &v->hub_radius_m, e) ||
        optional_positive(kv, "blade_scale", 1e6, 1, &v->blade_scale, e))
        goto out;
    if (blades < 1 || blades > 64) {
        kv_error(kv, "blades", e, "%lld blades is not in [1, 64]", blades);
        goto out;
    }
    v->blades = (int)blades;
    if (!(fabs(twist_deg) <= 90)) {
        kv_error(kv, "twist_deg", e, "%g is not in [-90, 90]", twist_deg);
        goto out;
    }
    v->twist_rad = twist_deg * M_PI / 180;
    if (v->hub_radius_m >= v->R_m) {
        kv_error(kv, "hub_radius_m", e, "the hub radius %g is not below R = %g", v->hub_radius_m,
                 v->R_m);
        goto out;
    }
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

#include "model.h"

#include <math.h>
#include <string.h>

/* Drag in body components: D_x = c V u, D_z = c V w with c = rho A_eq / 2
 * (seed Eq. 10 with D cos alpha = D u / V); no alpha is needed at hover. */
static double drag_coef(const struct model *p)
{
    return 0.5 * p->rho_kgpm3 * p->drag_area_m2;
}

static double speed(const struct model *p, double u, double w)
{
    return sqrt(u * u + w * w + p->v_smooth_mps * p->v_smooth_mps);
}

void model_f(const struct model *p, const double x[NX], const double u[NU], double f[NX])
{
    double uu = x[X_U], w = x[X_W], q = x[X_Q], th = x[X_TH];
    double c = drag_coef(p) / p->mass_kg, V = speed(p, uu, w);
    double tf = p->n_front * p->kT_N * x[X_CTF], tr = p->n_rear * p->kT_N * x[X_CTR];
    f[X_U] = -q * w - p->g_mps2 * sin(th) - c * V * uu;
    f[X_W] = q * uu + p->g_mps2 * cos(th) - c * V * w - (tf + tr) / p->mass_kg;
    f[X_Q] = (tf * p->x_front_m + tr * p->x_rear_m) / p->Iyy_kgm2;
    f[X_XE] = uu * cos(th) + w * sin(th);
    f[X_H] = uu * sin(th) - w * cos(th);
    f[X_TH] = q;
    f[X_CTF] = u[U_DCTF];
    f[X_CTR] = u[U_DCTR];
}

void model_jacobian(const struct model *p, const double x[NX], const double u[NU], double J[NX][NZ])
{
    (void)u;
    memset(J, 0, sizeof(double) * NX * NZ);
    double uu = x[X_U], w = x[X_W], q = x[X_Q], th = x[X_TH];
    double c = drag_coef(p) / p->mass_kg, V = speed(p, uu, w);
    double g = p->g_mps2, s = sin(th), co = cos(th);
    /* d(V u)/du = V + u^2/V, d(V u)/dw = u w / V, d(V w)/dw = V + w^2/V */
    J[X_U][X_U] = -c * (V + uu * uu / V);
    J[X_U][X_W] = -q - c * uu * w / V;
    J[X_U][X_Q] = -w;
    J[X_U][X_TH] = -g * co;
    J[X_W][X_U] = q - c * uu * w / V;
    J[X_W][X_W] = -c * (V + w * w / V);
    J[X_W][X_Q] = uu;
    J[X_W][X_TH] = -g * s;
    J[X_W][X_CTF] = -p->n_front * p->kT_N / p->mass_kg;
    J[X_W][X_CTR] = -p->n_rear * p->kT_N / p->mass_kg;
    J[X_Q][X_CTF] = p->n_front * p->kT_N * p->x_front_m / p->Iyy_kgm2;
    J[X_Q][X_CTR] = p->n_rear * p->kT_N * p->x_rear_m / p->Iyy_kgm2;
    J[X_XE][X_U] = co;
    J[X_XE][X_W] = s;
    J[X_XE][X_TH] = -uu * s + w * co;
    J[X_H][X_U] = s;
    J[X_H][X_W] = -co;
    J[X_H][X_TH] = uu * co + w * s;
    J[X_TH][X_Q] = 1;
    J[X_CTF][NX + U_DCTF] = 1;
    J[X_CTR][NX + U_DCTR] = 1;
}

void model_hessian(const struct model *p, const double x[NX], const double u[NU],
                   const double lambda[NX], double H[NZ][NZ])
{
    (void)u;
    memset(H, 0, sizeof(double) * NZ * NZ);
    double uu = x[X_U], w = x[X_W], th = x[X_TH];
    double c = drag_coef(p) / p->mass_kg, V = speed(p, uu, w);
    double g = p->g_mps2, s = sin(th), co = cos(th);
    double V3 = V * V * V;
    /* second derivatives of V u and V w (V smoothed, so never 0) */
    double Vu_uu = (2 * uu * V * V + uu * (V * V - uu * uu)) / V3; /* d2(Vu)/du2 */
    double Vu_uw = w * (V * V - uu * uu) / V3;                     /* d2(Vu)/dudw */
    double Vu_ww = uu * (V * V - w * w) / V3;                      /* d2(Vu)/dw2 */
    double Vw_uu = w * (V * V - uu * uu) / V3;
    double Vw_uw = uu * (V * V - w * w) / V3;
    double Vw_ww = (2 * w * V * V + w * (V * V - w * w)) / V3;
    double lu = lambda[X_U], lw = lambda[X_W], lx = lambda[X_XE], lh = lambda[X_H];
    /* f_u = -q w - g sin th - c V u */
    H[X_U][X_U] += lu * (-c * Vu_uu);
    H[X_U][X_W] += lu * (-c * Vu_uw);
    H[X_W][X_W] += lu * (-c * Vu_ww);
    H[X_W][X_Q] += lu * -1;
    H[X_TH][X_TH] += lu * g * s;
    /* f_w = q u + g cos th - c V w - T/m */
    H[X_U][X_U] += lw * (-c * Vw_uu);
    H[X_U][X_W] += lw * (-c * Vw_uw);
    H[X_W][X_W] += lw * (-c * Vw_ww);
    H[X_U][X_Q] += lw * 1;
    H[X_TH][X_TH] += lw * -g * co;
    /* f_x = u cos th + w sin th */
    H[X_U][X_TH] += lx * -s;
    H[X_W][X_TH] += lx * co;
    H[X_TH][X_TH] += lx * (-uu * co - w * s);
    /* f_h = u sin th - w cos th */
    H[X_U][X_TH] += lh * co;
    H[X_W][X_TH] += lh * s;
    H[X_TH][X_TH] += lh * (-uu * s + w * co);
    for (int j = 0; j < NZ; j++)
        for (int k = 0; k < j; k++) {
            double v = H[k][j] + H[j][k];
            H[j][k] = H[k][j] = v;
        }
}

int model_trim(const struct model *p, double V, double altitude_m, double x[NX], struct err *e)
{
    if (!(V >= 0) || !isfinite(V))
        return err_set(e, "trim: speed %g m/s is not a non-negative number", V);
    double W = p->mass_kg * p->g_mps2, D = drag_coef(p) * V * V;
    double th = atan(-D / W);
    /* Eq. 2 with zero rates: T_front + T_rear = W cos th - D sin th, and Eq. 3:
     * T_front x_front + T_rear x_rear = 0 (group totals). */
    double total = W * cos(th) - D * sin(th);
    double t_front = total / (1 - p->x_front_m / p->x_rear_m);
    double t_rear = -t_front * p->x_front_m / p->x_rear_m;
    if (!(t_front >= 0 && t_rear >= 0))
        return err_set(e,
                       "trim at %g m/s needs a negative thrust (front %g N, rear %g N): the "
                       "rotors must lie on both sides of the centre of gravity",
                       V, t_front, t_rear);
    memset(x, 0, sizeof(double) * NX);
    x[X_U] = V * cos(th);
    x[X_W] = V * sin(th);
    x[X_H] = altitude_m;
    x[X_TH] = th;
    x[X_CTF] = t_front / (p->n_front * p->kT_N);
    x[X_CTR] = t_rear / (p->n_rear * p->kT_N);
    return 0;
}

double model_path_angle(double xdot, double hdot)
{
    double V = hypot(xdot, hdot), r = V / MODEL_GAMMA_HOLD_MPS;
    double b = r < 1 ? (1 - r * r) * (1 - r * r) : 0;
    return atan2(hdot, xdot + MODEL_GAMMA_HOLD_MPS * b);
}

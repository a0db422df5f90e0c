#include "element.h"

#include "roots.h"

#include <math.h>
#include <string.h>

static double sign(double v)
{
    return v < 0 ? -1 : 1;
}

/* Prandtl's loss factor for one edge: f = (B/2)(distance factor)/|sin phi|. */
static double prandtl(double f)
{
    return 2 / M_PI * acos(exp(-f));
}

double element_residual(const struct element *el, const struct flow *fl, double phi,
                        struct element_result *o)
{
    const double Vx = fl->Vx_mps, Vy = fl->Vy_mps, r = el->r_m, c = el->chord_m;
    const double B = el->blades;
    double sphi = sin(phi), cphi = cos(phi);
    double W0 = sqrt(Vx * Vx + Vy * Vy);
    o->phi_rad = phi;
    o->alpha_rad = el->pitch_rad - phi;
    o->re = fl->rho_kgpm3 * W0 * c / fl->mu_Pas;
    o->mach = W0 / fl->c_mps;
    el->airfoil(el->airfoil_ctx, o->alpha_rad, o->re, o->mach, &o->cl, &o->cd);
    double cn = o->cl * cphi - o->cd * sphi, ct = o->cl * sphi + o->cd * cphi;
    double F = 1, asp = fmax(fabs(sphi), 1e-12);
    if (el->tip_loss) F *= prandtl(B / 2 * (el->r_tip_m / r - 1) / asp);
    if (el->hub_loss) F *= prandtl(B / 2 * (r / el->r_hub_m - 1) / asp);
    F = fmax(F, 1e-12);
    o->F = F;
    double sig = B * c / (2 * M_PI * r);
    double k = cn * sig / (4 * F * sphi * sphi), kp = ct * sig / (4 * F * sphi * cphi);
    double R, W, a, ap;
    if (fabs(Vx) < 1e-4 * fabs(Vy)) {
        /* hover: the axial momentum balance alone, k = 1 */
        R = sign(phi) - k;
        ap = kp / (1 + kp);
        W = Vy * (1 - ap) / cphi;
        a = 0; /* the axial induced speed is Vy (1 - a') tan phi; no Vx to scale */
    } else {
        if (phi < 0) k = -k;
        if (fabs(k - 1) < 1e-6) {
            R = 1;
            a = ap = 0;
            W = W0;
        } else {
            if (k >= -2.0 / 3)
                a = k / (1 - k);
            else { /* Buhl's high-induction correction */
                double g1 = 2 * k + 1.0 / 9, g2 = -2 * k - 1.0 / 3, g3 = -2 * k - 7.0 / 9;
                a = (g1 + sqrt(fmax(g2, 0))) / g3;
            }
            if (Vx < 0) kp = -kp;
            if (fabs(kp + 1) < 1e-6) {
                R = 1;
                ap = 0;
            } else {
                ap = kp / (1 + kp);
                R = sphi / (1 + a) - Vx / Vy * cphi / (1 - ap);
            }
            W = sqrt(Vx * (1 + a) * Vx * (1 + a) + Vy * (1 - ap) * Vy * (1 - ap));
        }
    }
    o->a = a;
    o->ap = ap;
    o->W_mps = W;
    double q = 0.5 * fl->rho_kgpm3 * W * W * c;
    o->fx_Npm = cn * q;
    o->fphi_Npm = ct * q;
    return R;
}

struct rctx {
    const struct element *el;
    const struct flow *fl;
};

static double rfun(double phi, void *p)
{
    struct rctx *c = p;
    struct element_result o;
    return element_residual(c->el, c->fl, phi, &o);
}

/* The first sign change of R on [lo, hi] sampled at n + 1 points. */
static int bracket(const struct element *el, const struct flow *fl, double lo, double hi, int n,
                   double *a, double *b)
{
    struct rctx c = {el, fl};
    double x0 = lo, f0 = rfun(lo, &c);
    for (int i = 1; i <= n; i++) {
        double x1 = lo + (hi - lo) * i / n, f1 = rfun(x1, &c);
        if (f0 * f1 <= 0) {
            *a = x0;
            *b = x1;
            return 1;
        }
        x0 = x1;
        f0 = f1;
    }
    return 0;
}

void element_solve(const struct element *el, const struct flow *fl, struct element_result *out)
{
    const double eps = 1e-6, h = M_PI / 2;
    double lo = 0, hi = 0;
    int found = 0;
    if (fl->Vx_mps >= 0) {
        /* R(0+) < 0 < R(pi/2): one bracket holds the root */
        struct rctx c = {el, fl};
        if (rfun(eps, &c) * rfun(h, &c) <= 0) {
            lo = eps, hi = h, found = 1;
        } else {
            found = bracket(el, fl, -h, -eps, 10, &lo, &hi) ||
                    bracket(el, fl, h, M_PI, 10, &lo, &hi) ||
                    bracket(el, fl, -M_PI, -h, 10, &lo, &hi);
        }
    } else {
        /* CCBlade.jl's order for Vx < 0 */
        found = bracket(el, fl, -h, -eps, 10, &lo, &hi) || bracket(el, fl, eps, h, 10, &lo, &hi) ||
                bracket(el, fl, h, M_PI, 10, &lo, &hi) || bracket(el, fl, -M_PI, -h, 10, &lo, &hi);
    }
    if (found) {
        struct rctx c = {el, fl};
        double phi = root_brent(rfun, &c, lo, hi, 1e-10, 0, 200);
        element_residual(el, fl, phi, out);
        out->found = 1;
    } else {
        memset(out, 0, sizeof *out);
        out->found = 0;
    }
}

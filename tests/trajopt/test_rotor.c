/* Unit tests of trajopt/rotor: Glauert inflow (root, choice of root,
 * derivatives), power and collective (docs/physics.md §2.2), against closed forms,
 * the momentum numbers of docs/physics.md §2.3, the roots of the quartic that
 * Glauert's equation squares to (GSL), and central finite differences.
 *
 * Precision.  The solver stops within ~2 ulps of lambda_i; the closed forms
 * below are a handful of correctly rounded operations.  Where a tolerance of
 * 1e-12 relative is used it is ~4500 ulps: room for rounding in any order of
 * evaluation, but no room for a wrong formula or a loose iteration (a solver
 * stopped at 1e-10 fails it). */
#include "check.h"
#include "rotor.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* A rotor of the seed's vehicle size: R = 1.92 m (seed Table 1), tip speed
 * 150 m/s (our choice; Table 2 is missing), ISA 200 m density (docs/physics.md §1.7),
 * and textbook blade values (kappa 1.15, a = 5.73/rad, -12 deg twist). */
static struct rotor_params rotor(void)
{
    struct rotor_params p = {
        .R_m = 1.92,
        .omega_radps = 150.0 / 1.92,
        .rho_kgpm3 = 1.2017,
        .solidity = 0.1,
        .cd0 = 0.011,
        .k_induced = 1.15,
        .lift_slope_prad = 5.73,
        .twist_rad = -12.0 * M_PI / 180.0,
    };
    return p;
}

static double rel(double got, double want)
{
    return want == 0 ? fabs(got) : fabs(got - want) / fabs(want);
}

/* Glauert's residual in C_T units, computed here independently of rotor.c. */
static double glauert_residual(const struct rotor_params *p, double ct, double u, double w,
                               double w_in)
{
    double vt = p->omega_radps * p->R_m;
    double l = w_in / vt, mu = u / vt, lw = w / vt;
    return 2.0 * l * sqrt(mu * mu + (l - lw) * (l - lw)) - ct;
}

static double inflow(const struct rotor_params *p, double ct, double u, double w)
{
    struct err e = {{0}};
    double w_in = NAN;
    if (rotor_inflow(p, ct, u, w, &w_in, &e) != 0)
        printf("# rotor_inflow(%g, %g, %g): %s\n", ct, u, w, e.msg);
    return w_in;
}

static void test_hover(void)
{
    struct rotor_params p = rotor();
    double vt = p.omega_radps * p.R_m;
    const double cts[] = {1e-8, 1e-4, 0.002, 0.0038, 0.01, 0.05, 0.2};
    int ok = 1;
    for (size_t i = 0; i < sizeof cts / sizeof cts[0]; i++) {
        double w_in = inflow(&p, cts[i], 0, 0);
        double want = vt * sqrt(cts[i] / 2);
        if (!(rel(w_in, want) <= 1e-12)) {
            ok = 0;
            printf("# hover ct %g: w_in %.17g, want %.17g\n", cts[i], w_in, want);
        }
    }
    CHECK(ok, "hover: w_in = Omega R sqrt(C_T/2) to 1e-12 for C_T from 1e-8 to 0.2");
}

/* docs/physics.md §2.3: hover of the m = 455 kg vehicle at ISA 200 m. */
static void test_momentum(void)
{
    struct rotor_params p = rotor();
    const double rho = 1.2017, R = 1.92, A = M_PI * R * R;
    const double g0 = 9.80665, W = 455.0 * g0, x_fr = 2.39, x_re = -2.79;

    /* The pair totals quoted in 2.3 follow from trim (seed Eq. 26) with
     * theta = D = 0; quoted to 0.01 N, so +-0.005 N rounding. */
    double T_fr_pair = W / (1.0 - x_fr / x_re), T_re_pair = -T_fr_pair * x_fr / x_re;
    CHECK_NEAR(T_fr_pair, 2403.29, 0.005, "docs/physics.md 2.3: hover front pair thrust 2403.29 N");
    CHECK_NEAR(T_re_pair, 2058.73, 0.005, "docs/physics.md 2.3: hover rear pair thrust 2058.73 N");

    const double T_f = 2403.29 / 2, T_r = 2058.73 / 2; /* per rotor, as the brief gives them */
    double vt = p.omega_radps * p.R_m;
    double ct_f = T_f / (rho * M_PI * vt * vt * R * R);
    double ct_r = T_r / (rho * M_PI * vt * vt * R * R);
    /* T(C_T(T)) is two divisions and three products: a few ulps. */
    CHECK(rel(rotor_thrust_N(&p, ct_f), T_f) <= 1e-14, "thrust: T = rho pi Omega^2 R^4 C_T");

    double v_f = inflow(&p, ct_f, 0, 0), v_r = inflow(&p, ct_r, 0, 0);
    /* Momentum theory v_h = sqrt(T/(2 rho A)) must equal Glauert at hover
     * whatever Omega is: 1e-12 as in test_hover. */
    CHECK(rel(v_f, sqrt(T_f / (2 * rho * A))) <= 1e-12, "front hover w_in = sqrt(T/(2 rho A))");
    CHECK(rel(v_r, sqrt(T_r / (2 * rho * A))) <= 1e-12, "rear hover w_in = sqrt(T/(2 rho A))");
    /* The references have 4 significant figures: +-5e-4 m/s rounding, 1e-3 tolerance. */
    CHECK_NEAR(v_f, 6.571, 1e-3, "front rotor (1201.645 N) v_h = 6.571 m/s");
    CHECK_NEAR(v_r, 6.081, 1e-3, "rear rotor (1029.365 N) v_h = 6.081 m/s");

    /* Ideal hover power: Sum T v_h over the 4 rotors; 28.31 kW quoted to
     * 4 figures (+-0.005 kW), tolerance 0.01 kW. */
    double P_ideal = 2 * (T_f * v_f + T_r * v_r);
    CHECK_NEAR(P_ideal / 1000, 28.31, 0.01, "ideal hover power 28.31 kW (4 rotors)");
    /* The same through C_P with kappa = 1 and no profile drag: C_P = C_T lambda_i
     * and P = rho pi Omega^3 R^5 C_P = T w_in, identical up to rounding. */
    struct rotor_params q = p;
    q.k_induced = 1.0;
    q.cd0 = 0.0;
    double P = 2 * (rotor_power_W(&q, rotor_power_coefficient(&q, ct_f, 0, 0, v_f)) +
                    rotor_power_W(&q, rotor_power_coefficient(&q, ct_r, 0, 0, v_r)));
    CHECK(rel(P, P_ideal) <= 1e-12, "rotor_power_W(C_P) = Sum T v_h with kappa = 1, C_d0 = 0");
}

/* lambda_i -> C_T/(2 mu) as mu grows (w = 0).  Exactly, lambda_i =
 * lambda_inf / sqrt(1 + lambda_i^2/mu^2) with lambda_inf = C_T/(2 mu), so
 * 0 <= 1 - lambda_i/lambda_inf <= lambda_inf^2/(2 mu^2) = C_T^2/(8 mu^4) =: b,
 * and the deviation is b to leading order (>= 0.9 b once b < 0.02). */
static void test_high_speed(void)
{
    struct rotor_params p = rotor();
    double vt = p.omega_radps * p.R_m;
    const double ct = 0.0038;
    const double mus[] = {0.1, 0.2, 0.267, 0.5, 1.0, 2.0};
    int ok_bound = 1, ok_rate = 1;
    for (size_t i = 0; i < sizeof mus / sizeof mus[0]; i++) {
        double mu = mus[i];
        double l = inflow(&p, ct, mu * vt, 0) / vt, linf = ct / (2 * mu);
        double dev = 1 - l / linf, b = ct * ct / (8 * pow(mu, 4));
        if (!(dev >= -1e-15 && dev <= b + 1e-15)) /* 1e-15: rounding of l/linf */
            ok_bound = 0;
        if (!(dev >= 0.9 * b - 1e-15)) ok_rate = 0;
        printf("# mu %.3g: 1 - lambda_i/(C_T/(2 mu)) = %.3e, bound %.3e\n", mu, dev, b);
        if (mu == 0.5)
            CHECK(fabs(dev) <= 1e-2, "mu = 0.5: lambda_i within 1 % of C_T/(2 mu) (bound 2.9e-5)");
        if (mu == 2.0)
            CHECK(fabs(dev) <= 1e-3, "mu = 2: lambda_i within 0.1 % of C_T/(2 mu) (bound 1.1e-7)");
    }
    CHECK(ok_bound, "high speed: 0 <= 1 - lambda_i/(C_T/(2mu)) <= C_T^2/(8 mu^4)");
    CHECK(ok_rate, "high speed: the deviation is C_T^2/(8 mu^4) to leading order (>= 0.9 of it)");

    /* Cruise-like, disk nose-down (w < 0): Glauert's high-speed limit
     * w_in -> T/(2 rho A V).  V = 40 m/s, alpha_d = -10 deg, hover-size
     * thrust: the first correction is about w_in |w| / V^2 = 0.5 %, so 1 %. */
    double V = 40, a = -10 * M_PI / 180, T = 1201.645;
    double ctT = T / (p.rho_kgpm3 * M_PI * vt * vt * p.R_m * p.R_m);
    double w_in = inflow(&p, ctT, V * cos(a), V * sin(a));
    double want = T / (2 * p.rho_kgpm3 * M_PI * p.R_m * p.R_m * V);
    CHECK(rel(w_in, want) <= 1e-2, "cruise V = 40 m/s, alpha -10 deg: w_in = T/(2 rho A V) to 1 %");
}

/* The largest nonnegative real root of the quartic that Glauert squares to,
 * 4 l^4 - 8 lw l^3 + 4 (mu^2 + lw^2) l^2 - C_T^2 = 0 (every nonnegative real
 * root of it is a root of Glauert, since both sides are >= 0), by GSL's
 * companion-matrix solver.  Roots with |Im| <= 1e-7 |z| count as real (a
 * double root at a fold splits by ~sqrt(eps) = 1.5e-8). */
static double quartic_largest_root(double ct, double mu, double lw)
{
    double a[5] = {-ct * ct, 0.0, 4 * (mu * mu + lw * lw), -8 * lw, 4.0}, z[8];
    gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(5);
    int rc = gsl_poly_complex_solve(a, 5, ws, z);
    gsl_poly_complex_workspace_free(ws);
    if (rc != GSL_SUCCESS) return NAN;
    double best = -1;
    for (int i = 0; i < 4; i++) {
        double re = z[2 * i], im = z[2 * i + 1];
        if (fabs(im) <= 1e-7 * hypot(re, im) && re >= 0 && re > best) best = re;
    }
    return best;
}

/* Residual and choice of root on a grid in (C_T, u, w): climb and cruise
 * (w < 0), hover, descent in and beyond the vortex-ring range (w > 0), and
 * backwards flight (u < 0). */
static void test_grid(void)
{
    struct rotor_params p = rotor();
    double vt = p.omega_radps * p.R_m;
    const double cts[] = {1e-6, 1e-4, 1e-3, 0.0038, 0.01, 0.05};
    const double us[] = {-3, 0, 0.3, 3, 10, 40, 150};
    const double ws[] = {-40, -10, -3, 0, 1, 3, 6.5, 10, 13, 14, 15, 20, 40};
    int n = 0, n_ok = 0, n_res = 0, n_largest = 0, n_closed = 0, n_closed_ok = 0, n_multi = 0;
    int n_multi_outside = 0;
    double worst_res = 0, worst_scaled = 0, worst_q = 0;
    for (size_t i = 0; i < sizeof cts / sizeof cts[0]; i++)
        for (size_t j = 0; j < sizeof us / sizeof us[0]; j++)
            for (size_t k = 0; k < sizeof ws / sizeof ws[0]; k++) {
                double ct = cts[i], u = us[j], w = ws[k];
                struct err e = {{0}};
                double w_in = NAN;
                n++;
                if (rotor_inflow(&p, ct, u, w, &w_in, &e) == 0 && isfinite(w_in) && w_in >= 0)
                    n_ok++;
                /* Residual <= 1e-12 max(C_T, l |F_l|), F_l = dF/dl.  Rounding
                 * l = w_in/(Omega R) by half an ulp alone moves F by
                 * ~eps l |F_l|, which dwarfs eps C_T where Glauert is
                 * ill-conditioned: at u = 0, C_T = 1e-6, w = 40 m/s,
                 * l - lw = 2e-6 << l = 0.27 and l |F_l| = 1.4e5 C_T, so even the
                 * double nearest the root leaves 3e-11 C_T.  The bound is
                 * therefore "the Newton correction F/F_l is <= 1e-12 of l, or
                 * the residual <= 1e-12 C_T". */
                double mu = u / vt, lw = w / vt, l = w_in / vt;
                double s_ = hypot(mu, l - lw);
                double F_l = s_ > 0 ? 2 * s_ + 2 * l * (l - lw) / s_ : 0;
                double res = fabs(glauert_residual(&p, ct, u, w, w_in));
                double r = res / fmax(ct, l * fabs(F_l));
                if (res / ct > worst_res) worst_res = res / ct;
                if (r > worst_scaled) worst_scaled = r;
                if (r <= 1e-12) n_res++;
                /* Several roots iff the quartic has more than one
                 * nonnegative real root; count such points. */
                {
                    double a[5] = {-ct * ct, 0.0, 4 * (mu * mu + lw * lw), -8 * lw, 4.0}, z[8];
                    gsl_poly_complex_workspace *ws_ = gsl_poly_complex_workspace_alloc(5);
                    gsl_poly_complex_solve(a, 5, ws_, z);
                    gsl_poly_complex_workspace_free(ws_);
                    int nreal = 0;
                    for (int m = 0; m < 4; m++)
                        if (fabs(z[2 * m + 1]) <= 1e-7 * hypot(z[2 * m], z[2 * m + 1]) &&
                            z[2 * m] > 0)
                            nreal++;
                    if (nreal > 1) {
                        n_multi++;
                        double vh = vt * sqrt(ct / 2);
                        if (!(fabs(u) < 0.6204 * vh && w > 2 * M_SQRT2 * fabs(u) && w > 1.75 * vh))
                            n_multi_outside++;
                    }
                }
                /* The largest root: the companion-matrix roots are accurate to
                 * ~1e-13 relative for simple roots (backward stable, condition
                 * ~10-1000 here), so 1e-9. */
                double q = quartic_largest_root(ct, mu, lw);
                double dq = rel(w_in / vt, q);
                if (dq > worst_q) worst_q = dq;
                if (dq <= 1e-9)
                    n_largest++;
                else
                    printf("# ct %g u %g w %g: w_in %.17g, largest quartic root %.17g\n", ct, u, w,
                           w_in, q * vt);
                if (u == 0) {
                    /* Closed form at u = 0: the largest root of
                     * 2 w_in |w_in - w| = C_T (Omega R)^2 is
                     * (w + S)/2, S = sqrt(w^2 + 2 (Omega R)^2 C_T), for either
                     * sign of w; written (Omega R)^2 C_T/(S - w) for w < 0 to
                     * avoid the cancellation w + S.  A few ulps: 1e-12. */
                    double S = sqrt(w * w + 2 * vt * vt * ct);
                    double want = w >= 0 ? 0.5 * (w + S) : vt * vt * ct / (S - w);
                    n_closed++;
                    if (rel(w_in, want) <= 1e-12)
                        n_closed_ok++;
                    else
                        printf("# u = 0, ct %g, w %g: w_in %.17g, closed form %.17g\n", ct, w, w_in,
                               want);
                }
            }
    printf("# grid: %d points, %d with several roots, worst residual %.2e C_T (%.2e of "
           "max(C_T, l F_l)), worst vs quartic %.2e\n",
           n, n_multi, worst_res, worst_scaled, worst_q);
    CHECK(n_ok == n, "grid: rotor_inflow succeeds with a finite w_in >= 0 everywhere");
    CHECK(n_res == n, "grid: Glauert residual <= 1e-12 max(C_T, l F_l) everywhere");
    CHECK(n_largest == n, "grid: w_in is the largest real root of the squared (quartic) equation");
    CHECK(n_closed_ok == n_closed, "grid, u = 0: w_in = (w + sqrt(w^2 + 2 (Omega R)^2 C_T))/2");
    CHECK(n_multi >= 20, "grid: covers the range with several Glauert roots (>= 20 points)");
    CHECK(n_multi_outside == 0,
          "grid: several roots only where |u| < 0.620 v_h and w > max(2 sqrt(2) |u|, 1.75 v_h)");
}

/* The fold where the hover branch ends at (ct, u > 0): the w at which the
 * local minimum of g(l) = 2 l sqrt(mu^2 + (l - lw)^2), at
 * l2 = (3 lw + sqrt(lw^2 - 8 mu^2))/4, rises to C_T.  Bisection in w on
 * [2 sqrt(2) u, hi], where h(w) = g(l2) - C_T changes sign. */
static double fold_w(const struct rotor_params *p, double ct, double u, double hi)
{
    double vt = p->omega_radps * p->R_m, mu = u / vt;
    double lo = 2 * M_SQRT2 * u * (1 + 1e-12);
    for (int it = 0; it < 200; it++) {
        double w = 0.5 * (lo + hi), lw = w / vt;
        double l2 = 0.25 * (3 * lw + sqrt(lw * lw - 8 * mu * mu));
        double h = 2 * l2 * sqrt(mu * mu + (l2 - lw) * (l2 - lw)) - ct;
        if (h < 0)
            lo = w;
        else
            hi = w;
    }
    return 0.5 * (lo + hi);
}

/* Continuity along w from -10 to +15 m/s on a 1 mm/s grid. */
static void test_continuity(void)
{
    struct rotor_params p = rotor();
    const double ct = 0.0038375, dw = 1e-3; /* ~ the front rotor in hover, v_h = 6.57 m/s */
    const int n = 25000;

    /* u = 0: w_in = (w + sqrt(w^2 + 2 (Omega R)^2 C_T))/2 has slope in (0, 1),
     * so each step is at most dw (plus rounding, 1e-12). */
    double prev = inflow(&p, ct, 0, -10), maxstep = 0;
    for (int k = 1; k <= n; k++) {
        double w_in = inflow(&p, ct, 0, -10 + k * dw);
        double s = fabs(w_in - prev);
        if (s > maxstep) maxstep = s;
        prev = w_in;
    }
    printf("# u = 0: largest step %.3e m/s for dw = %.0e m/s\n", maxstep, dw);
    CHECK(maxstep <= dw + 1e-12, "continuity at u = 0, w in [-10, 15]: every step <= dw");

    /* u = 3 m/s: the hover branch ends at a fold w_f (~ v_h^2/u; 14.71 m/s
     * here), beyond which only the windmill-brake root exists: one jump, and
     * no choice of Glauert root avoids it.  Checks: (a) where the through-flow
     * w_in - w is >= 0 at both ends of a step, the slope is in (0, 1) (from the
     * implicit derivative, -F_lw/F_l = q/(2 s + q), q = 2 l (l - lw)/s >= 0), so
     * each step is <= dw; (b) near the fold w_in ~ c sqrt(w_f - w) with
     * c ~ 0.6 m/s^(1/2), so steps there are < c sqrt(dw) ~ 0.02 m/s: every
     * step but one is <= 0.05 m/s; (c) the one larger step straddles w_f. */
    const double u = 3.0;
    double wf = fold_w(&p, ct, u, 15.0);
    int n_big = 0, big_ok = 0, flow_ok = 1;
    double big = 0;
    prev = inflow(&p, ct, u, -10);
    double w_prev = -10;
    maxstep = 0;
    for (int k = 1; k <= n; k++) {
        double w = -10 + k * dw, w_in = inflow(&p, ct, u, w);
        double s = fabs(w_in - prev);
        if (prev >= w_prev && w_in >= w && s > dw + 1e-12) flow_ok = 0;
        if (s > 0.05) {
            n_big++;
            big = s;
            big_ok = w_prev < wf && wf <= w;
        } else if (s > maxstep)
            maxstep = s;
        prev = w_in;
        w_prev = w;
    }
    printf("# u = 3: fold at w = %.6f m/s, jump %.4f m/s, largest other step %.3e m/s\n", wf, big,
           maxstep);
    CHECK(flow_ok, "continuity at u = 3: steps <= dw wherever the through-flow is >= 0");
    CHECK(n_big == 1 && big_ok, "continuity at u = 3: one jump (> 0.05 m/s), at the fold");
    CHECK(wf > 14 && wf < 15, "u = 3: the fold is near v_h^2/u = 14.4 m/s (in (14, 15))");
    CHECK(maxstep <= 0.05, "continuity at u = 3: every other step <= 0.05 m/s");
    /* Just before the fold w_in is on the hover branch (> w - a bit: the
     * through-flow reverses slightly before the fold), just after it is the
     * windmill-brake root (w_in < w/2). */
    double before = inflow(&p, ct, u, wf - 1e-6), after = inflow(&p, ct, u, wf + 1e-6);
    CHECK(before > 0.9 * wf && after < 0.5 * wf,
          "u = 3: hover branch before the fold, windmill after");

    /* u = 5 m/s > 0.620 v_h = 4.08 m/s: the root is unique for every w (see
     * rotor.h), so w_in is continuous in w: no step on [-10, 40] m/s exceeds
     * 0.01 m/s (10 dw; the slope stays below ~2 this close to the cusp, a
     * branch switch would be metres per second). */
    prev = inflow(&p, ct, 5, -10);
    maxstep = 0;
    for (int k = 1; k <= 50000; k++) {
        double w_in = inflow(&p, ct, 5, -10 + k * dw);
        if (fabs(w_in - prev) > maxstep) maxstep = fabs(w_in - prev);
        prev = w_in;
    }
    printf("# u = 5: largest step %.3e m/s\n", maxstep);
    CHECK(maxstep <= 0.01, "continuity at u = 5 (> 0.62 v_h), w in [-10, 40]: no jump");
}

/* Implicit-function derivatives against central differences of rotor_inflow.
 * Steps h = 1e-5 relative (C_T) and 1e-4 m/s (u, w): truncation ~ h^2 w'''/6
 * ~ 1e-10 relative, rounding ~ 2 ulp(w_in)/h ~ 1e-11; 1e-6 relative plus an
 * absolute 1e-9 for a derivative that is 0 (d/du at u = 0, where the central
 * difference is exactly 0 by symmetry). */
static void test_grad(void)
{
    struct rotor_params p = rotor();
    const struct {
        double ct, u, w;
        const char *what;
    } pts[] = {
        {0.0038, 0, 0, "hover"},
        {0.0038, 0.5, 0.2, "near hover"},
        {0.0038, 30, -1.2, "cruise"},
        {0.0038, 0, -5, "climb"},
        {0.0038, 0, 5, "axial descent (vortex-ring range)"},
        {0.0038, 3, 8, "descent, u = 3"},
        {0.0038, 3, 20, "beyond the fold (windmill-brake root)"},
        {0.0038, 0, 20, "axial descent beyond 2 v_h (hover branch)"},
        {0.01, 80, -10, "fast, high C_T"},
        {1e-5, 10, 0, "light"},
        {0.0038, -12, 2, "backwards"},
    };
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        double ct = pts[i].ct, u = pts[i].u, w = pts[i].w;
        double w_in = inflow(&p, ct, u, w), d_ct, d_u, d_w;
        int rc = rotor_inflow_grad(&p, ct, u, w, w_in, &d_ct, &d_u, &d_w);
        double hc = 1e-5 * ct, hv = 1e-4;
        double f_ct = (inflow(&p, ct + hc, u, w) - inflow(&p, ct - hc, u, w)) / (2 * hc);
        double f_u = (inflow(&p, ct, u + hv, w) - inflow(&p, ct, u - hv, w)) / (2 * hv);
        double f_w = (inflow(&p, ct, u, w + hv) - inflow(&p, ct, u, w - hv)) / (2 * hv);
        char what[160];
        snprintf(what, sizeof what, "grad, %s: returns 0", pts[i].what);
        CHECK(rc == 0, what);
        snprintf(what, sizeof what, "grad, %s: dw_in/dC_T = %.6g (FD %.6g)", pts[i].what, d_ct,
                 f_ct);
        CHECK(fabs(d_ct - f_ct) <= 1e-6 * fmax(fabs(d_ct), fabs(f_ct)) + 1e-9, what);
        snprintf(what, sizeof what, "grad, %s: dw_in/du = %.6g (FD %.6g)", pts[i].what, d_u, f_u);
        CHECK(fabs(d_u - f_u) <= 1e-6 * fmax(fabs(d_u), fabs(f_u)) + 1e-9, what);
        snprintf(what, sizeof what, "grad, %s: dw_in/dw = %.6g (FD %.6g)", pts[i].what, d_w, f_w);
        CHECK(fabs(d_w - f_w) <= 1e-6 * fmax(fabs(d_w), fabs(f_w)) + 1e-9, what);
    }
    /* Closed form at hover: w_in = Omega R sqrt(C_T/2), dw_in/dC_T = Omega R/(2 sqrt(2 C_T)). */
    double vt = p.omega_radps * p.R_m, ct = 0.0038, d;
    rotor_inflow_grad(&p, ct, 0, 0, vt * sqrt(ct / 2), &d, NULL, NULL);
    CHECK(rel(d, vt / (2 * sqrt(2 * ct))) <= 1e-12, "grad at hover: Omega R/(2 sqrt(2 C_T))");
}

static void test_power_collective(void)
{
    struct rotor_params p = rotor();
    double vt = p.omega_radps * p.R_m, sa = p.solidity * p.lift_slope_prad;
    const double cts[] = {1e-4, 0.002, 0.0038, 0.01};
    int ok_cp = 1, ok_th = 1;
    for (size_t i = 0; i < sizeof cts / sizeof cts[0]; i++) {
        double ct = cts[i], w_in = inflow(&p, ct, 0, 0);
        double cp = rotor_power_coefficient(&p, ct, 0, 0, w_in);
        double cp_want = p.k_induced * pow(ct, 1.5) / M_SQRT2 + p.solidity * p.cd0 / 8;
        if (!(rel(cp, cp_want) <= 1e-12)) ok_cp = 0;
        double th = rotor_collective_rad(&p, ct, 0, 0, w_in);
        double th_want = 6 * ct / sa + 1.5 * sqrt(ct / 2);
        if (!(rel(th, th_want) <= 1e-12)) ok_th = 0;
    }
    CHECK(ok_cp, "hover: C_P = kappa C_T^1.5/sqrt(2) + sigma C_d0/8 (1e-12)");
    CHECK(ok_th, "hover: theta_.75 = 6 C_T/(sigma a) + 1.5 sqrt(C_T/2), twist drops out (1e-12)");

    /* Profile power alone and its mu^2 growth: exact up to rounding. */
    double mu = 0.3;
    CHECK(rel(rotor_power_coefficient(&p, 0, mu * vt, 0, 0),
              p.solidity * p.cd0 / 8 * (1 + 4.65 * mu * mu)) <= 1e-14,
          "profile power: sigma C_d0/8 (1 + 4.65 mu^2)");
    /* P = rho pi Omega^3 R^5 C_P. */
    CHECK(rel(rotor_power_W(&p, 1e-4),
              p.rho_kgpm3 * M_PI * pow(p.omega_radps, 3) * pow(p.R_m, 5) * 1e-4) <= 1e-14,
          "rotor_power_W = rho pi Omega^3 R^5 C_P");

    /* Forward flight: theta_.75 put back into the C_T line of docs/physics.md §2.2, and
     * into the seed's root-pitch form with theta_0 = theta_.75 - 3/4 theta_tw:
     * (sigma a/2)[theta_0/3 (1 + 1.5 mu^2) + theta_tw/4 (1 + mu^2) - lambda/2].
     * The bracket cancels by a factor < 10 here: 1e-12. */
    const struct {
        double ct, u, w;
    } ff[] = {{0.0038, 30, -1.2}, {0.0038, 40, -7}, {0.005, 10, 2}, {0.0038, 0, -5}};
    int ok_rt = 1, ok_seed = 1;
    for (size_t i = 0; i < sizeof ff / sizeof ff[0]; i++) {
        double ct = ff[i].ct, u = ff[i].u, w = ff[i].w, w_in = inflow(&p, ct, u, w);
        double th = rotor_collective_rad(&p, ct, u, w, w_in);
        double m = u / vt, lam = (w_in - w) / vt, tw = p.twist_rad;
        double c1 = sa / 2 * (th / 3 * (1 + 1.5 * m * m) - tw * m * m / 8 - lam / 2);
        double th0 = th - 0.75 * tw;
        double c2 = sa / 2 * (th0 / 3 * (1 + 1.5 * m * m) + tw / 4 * (1 + m * m) - lam / 2);
        if (!(rel(c1, ct) <= 1e-12)) ok_rt = 0;
        if (!(rel(c2, ct) <= 1e-12)) ok_seed = 0;
    }
    CHECK(ok_rt, "collective: C_T(theta_.75) round trip in forward flight, climb, descent");
    CHECK(ok_seed, "collective: equals the seed's root-pitch form of Eq. 14 (theta_0 = theta_.75 - "
                   "3/4 theta_tw)");

    /* Level trim at V = 30 m/s (docs/physics.md §2.3): the -C_T w/(Omega R) term alone
     * (kappa = 0, C_d0 = 0) summed over the 4 rotors is the propulsive power
     * D V, so no separate D V is to be added.  Trim is closed form, the sum a
     * few operations: 1e-12. */
    const double rho = 1.2017, A_eq = 0.32, V = 30, W = 455 * 9.80665;
    const double x_fr = 2.39, x_re = -2.79;
    double D = 0.5 * rho * V * V * A_eq, th = atan(-D / W);
    double T_fr = (W * cos(th) - D * sin(th)) / (1 - x_fr / x_re), T_re = -T_fr * x_fr / x_re;
    CHECK_NEAR(D, 173.04, 0.005, "docs/physics.md 2.3: D = 173.04 N at 30 m/s");
    /* atan(-173.0448/4462.0258) = -2.22091 deg (docs/physics.md §2.3): the
     * -2.2208 of an earlier draft is that truncated, so the check allows
     * 1.5e-4 deg. */
    CHECK_NEAR(th * 180 / M_PI, -2.2208, 1.5e-4,
               "docs/physics.md 2.3: trim pitch -2.2208 deg at 30 m/s");
    CHECK_NEAR(th * 180 / M_PI, -2.22091, 5e-6, "trim pitch at 30 m/s is -2.22091 deg");
    CHECK_NEAR(T_fr + T_re, 4465.38, 0.005,
               "docs/physics.md 2.3: T_fr + T_re = 4465.38 N at 30 m/s");
    CHECK(rel(T_fr + T_re, hypot(W, D)) <= 1e-14,
          "docs/physics.md 2.3: T_fr + T_re = sqrt(W^2 + D^2)");
    struct rotor_params q = p;
    q.k_induced = 0;
    q.cd0 = 0;
    double u = V * cos(th), w = V * sin(th), P = 0;
    double T4[4] = {T_fr / 2, T_fr / 2, T_re / 2, T_re / 2};
    for (int i = 0; i < 4; i++) {
        double ct = T4[i] / (rho * M_PI * vt * vt * p.R_m * p.R_m);
        P += rotor_power_W(&q, rotor_power_coefficient(&q, ct, u, w, inflow(&q, ct, u, w)));
    }
    CHECK(rel(P, D * V) <= 1e-12, "level trim: Sum rho pi Omega^3 R^5 C_T (-w)/(Omega R) = D V");
}

static void test_errors(void)
{
    struct rotor_params p = rotor();
    struct err e;
    double w_in;

#define EXPECT_FAIL(call, needle, what)                                                            \
    do {                                                                                           \
        e.msg[0] = 0;                                                                              \
        w_in = 1.0;                                                                                \
        int rc_ = (call);                                                                          \
        CHECK(rc_ == -1 && strstr(e.msg, needle) != NULL, what);                                   \
        if (!strstr(e.msg, needle)) printf("# message: '%s'\n", e.msg);                            \
    } while (0)

    EXPECT_FAIL(rotor_inflow(&p, -1e-3, 0, 0, &w_in, &e), "negative", "negative C_T: -1, message");
    CHECK(isnan(w_in), "negative C_T: w_in set to NaN");
    EXPECT_FAIL(rotor_inflow(&p, NAN, 0, 0, &w_in, &e), "not finite", "NaN C_T: -1, message");
    EXPECT_FAIL(rotor_inflow(&p, INFINITY, 0, 0, &w_in, &e), "not finite", "inf C_T: -1, message");
    EXPECT_FAIL(rotor_inflow(&p, 0.004, NAN, 0, &w_in, &e), "not finite", "NaN u: -1, message");
    EXPECT_FAIL(rotor_inflow(&p, 0.004, 0, NAN, &w_in, &e), "not finite", "NaN w: -1, message");
    EXPECT_FAIL(rotor_inflow(&p, 0.004, -INFINITY, 0, &w_in, &e), "not finite",
                "inf u: -1, message");
    struct rotor_params bad = p;
    bad.omega_radps = 0;
    EXPECT_FAIL(rotor_inflow(&bad, 0.004, 0, 0, &w_in, &e), "rotational speed",
                "Omega = 0: -1, message");
    bad.omega_radps = -78;
    EXPECT_FAIL(rotor_inflow(&bad, 0.004, 0, 0, &w_in, &e), "rotational speed",
                "Omega < 0: -1, message");
    bad.omega_radps = NAN;
    EXPECT_FAIL(rotor_inflow(&bad, 0.004, 0, 0, &w_in, &e), "rotational speed",
                "Omega NaN: -1, message");
    bad = p;
    bad.R_m = 0;
    EXPECT_FAIL(rotor_inflow(&bad, 0.004, 0, 0, &w_in, &e), "radius", "R = 0: -1, message");
    EXPECT_FAIL(rotor_inflow(NULL, 0.004, 0, 0, &w_in, &e), "parameters",
                "no parameters: -1, message");
    EXPECT_FAIL(rotor_inflow(&p, 0.004, 0, 0, NULL, &e), "output", "no output: -1, message");
    CHECK(rotor_inflow(&p, -1, 0, 0, &w_in, NULL) == -1, "error with e = NULL: -1, no crash");

    CHECK(rotor_inflow(&p, 0, 0, 0, &w_in, &e) == 0 && w_in == 0, "C_T = 0: w_in = 0 (hover)");
    CHECK(rotor_inflow(&p, 0, 0, 5, &w_in, &e) == 0 && w_in == 0, "C_T = 0: w_in = 0 (descent)");
    CHECK(rotor_inflow(&p, 0, 20, -3, &w_in, &e) == 0 && w_in == 0, "C_T = 0: w_in = 0 (cruise)");

    double a, b, c;
    bad = p;
    bad.omega_radps = 0;
    CHECK(rotor_inflow_grad(&bad, 0.004, 0, 0, 5, &a, &b, &c) == -1 && isnan(a) && isnan(b) &&
              isnan(c),
          "grad: Omega = 0: -1, outputs NaN");
    CHECK(rotor_inflow_grad(&p, 0, 0, 0, 0, &a, &b, &c) == -1 && isnan(a),
          "grad: C_T = 0 at hover (infinite dw_in/dC_T): -1");
    CHECK(rotor_inflow_grad(&p, 0.004, NAN, 0, 5, &a, &b, &c) == -1, "grad: NaN u: -1");
    CHECK(rotor_inflow_grad(&p, 0.004, 0, 0, -1, &a, &b, &c) == -1, "grad: w_in < 0: -1");
    CHECK(isnan(rotor_power_coefficient(&bad, 0.004, 0, 0, 5)), "C_P with Omega = 0: NaN");
    CHECK(isnan(rotor_collective_rad(&bad, 0.004, 0, 0, 5)), "collective with Omega = 0: NaN");

    CHECK(rotor_params_check(&p, &e) == 0, "params check: the test rotor is valid");
    bad = p;
    bad.solidity = -0.1;
    CHECK(rotor_params_check(&bad, &e) == -1 && strstr(e.msg, "solidity"),
          "params check: names solidity");
    bad = p;
    bad.cd0 = 0;
    CHECK(rotor_params_check(&bad, &e) == 0, "params check: C_d0 = 0 allowed");
    bad.twist_rad = INFINITY;
    CHECK(rotor_params_check(&bad, &e) == -1 && strstr(e.msg, "twist_rad"),
          "params check: names twist_rad");
#undef EXPECT_FAIL
}

int main(void)
{
    gsl_set_error_handler_off();
    test_hover();
    test_momentum();
    test_high_speed();
    test_grid();
    test_continuity();
    test_grad();
    test_power_collective();
    test_errors();
    return check_done();
}

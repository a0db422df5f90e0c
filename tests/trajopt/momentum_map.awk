# momentum_map.awk: a synthetic rotormap/1 stream from trajopt's own momentum
# model (docs/physics.md §2.2), for the tests and the benchmark of
# trajopt --rotor-map until bemt --map writes the real one.
#
#   awk -f tests/trajopt/momentum_map.awk -v rho=1.2016514844862909 > map.ecsv
#
# Variables (-v NAME=VALUE), with quad1's values as defaults:
#   R omega blades sigma cd0 kappa a twist_deg   the rotor (vehicle file)
#   rho c                                        the air of the map
#   nu umax                u = 0 .. umax [m/s] in nu values
#   nw wmin wmax           w = wmin .. wmax [m/s] in nw values
#   nct ctmin ctmax        C_T = ctmin .. ctmax in nct values
# Power and collective are those of trajopt without a map: Glauert's inflow
# (the largest root, by Newton's method from above: the residual is convex
# there), C_P = C_T (kappa w_in - w)/(Omega R) + (sigma C_d0/8)(1 + 4.65 mu^2),
# theta_.75 = 3 (2 C_T/(sigma a) + theta_tw mu^2/8 + lambda/2)/(1 + 1.5 mu^2).
function glauert(ct, mu, lw,    l, d, s, g, dg, k)
{
    l = (lw > 0 ? lw : 0) + sqrt(ct / 2) + (mu > 0 ? mu : -mu) + 0.1
    for (k = 0; k < 200; k++) {
        d = l - lw
        s = sqrt(mu * mu + d * d)
        g = 2 * l * s - ct
        dg = 2 * s + 2 * l * d / s
        if (g / dg < 1e-16 * l && g / dg > -1e-16 * l)
            break
        l -= g / dg
    }
    return l
}
function num(x) { return sprintf("%.17g", x) }
BEGIN {
    if (R == "") R = 1.92
    if (omega == "") omega = 70
    if (blades == "") blades = 3
    if (sigma == "") sigma = 0.145
    if (cd0 == "") cd0 = 0.011
    if (kappa == "") kappa = 1.15
    if (a == "") a = 5.73
    if (twist_deg == "") twist_deg = -41.5
    if (rho == "") rho = 1.2016514844862909
    if (c == "") c = 339.5237981349761
    if (nu == "") nu = 16
    if (umax == "") umax = 40
    if (nw == "") nw = 13
    if (wmin == "") wmin = -10
    if (wmax == "") wmax = 10
    if (nct == "") nct = 21
    if (ctmin == "") ctmin = 0.002
    if (ctmax == "") ctmax = 0.010
    pi = atan2(0, -1)
    vt = omega * R
    kT = rho * pi * omega * omega * R ^ 4
    kP = kT * vt
    tw = twist_deg * pi / 180
    print "# %ECSV 1.0"
    print "# ---"
    print "# delimiter: ','"
    print "# datatype:"
    n = split("u_mps:m/s:float64 w_mps:m/s:float64 ct::float64 V_mps:m/s:float64 " \
              "alpha_disk_deg:deg:float64 rho_kgpm3:kg/m3:float64 c_mps:m/s:float64 " \
              "blades::int64 R_m:m:float64 omega_radps:rad/s:float64 thrust_N:N:float64 " \
              "power_W:W:float64 torque_Nm:N*m:float64 cp::float64 collective_deg:deg:float64",
              cols, " ")
    names = ""
    for (i = 1; i <= n; i++) {
        split(cols[i], f, ":")
        unit = f[2] == "" ? "" : ", unit: " f[2]
        print "# - {name: " f[1] unit ", datatype: " f[3] "}"
        names = names (i > 1 ? "," : "") f[1]
    }
    print "# meta:"
    print "#   schema: rotormap/1"
    print "#   history:"
    print "#   - 'momentum_map.awk: the momentum model of trajopt sampled on a grid'"
    print names
    for (i = 0; i < nu; i++)
        for (j = 0; j < nw; j++)
            for (k = 0; k < nct; k++) {
                u = umax * i / (nu - 1)
                w = wmin + (wmax - wmin) * j / (nw - 1)
                ct = ctmin + (ctmax - ctmin) * k / (nct - 1)
                mu = u / vt
                wi = vt * glauert(ct, mu, w / vt)
                cp = ct * (kappa * wi - w) / vt + sigma * cd0 / 8 * (1 + 4.65 * mu * mu)
                lam = (wi - w) / vt
                th = 3 * (2 * ct / (sigma * a) + tw * mu * mu / 8 + lam / 2) / (1 + 1.5 * mu * mu)
                print num(u) "," num(w) "," num(ct) "," num(sqrt(u * u + w * w)) "," \
                      num(atan2(w, u) * 180 / pi) "," num(rho) "," num(c) "," blades "," \
                      num(R) "," num(omega) "," num(ct * kT) "," num(cp * kP) "," \
                      num(cp * kP / omega) "," num(cp) "," num(th * 180 / pi)
            }
}

/* test_export: band indices against the base-10 band definitions; the
 * NoiseModelling table's angles (PHI 90 is the right side, lon 270) and
 * attenuations (the directivity index: a vertical dipole's poles +4.77 dB,
 * 10 lg 3, to 0.02 dB on a 5 deg grid); the hemisphere table's emission
 * angles (theta 90, phi 0 straight down; phi 90 the right side). */
#include "check.h"
#include "export.h"
#include "synth.h"

#include <stdlib.h>

static double left_lobe(double lat, double lon)
{
    double c = cos(lat * M_PI / 180) * sin(lon * M_PI / 180); /* d . y, y to the left */
    return db_to_prms(60 + 10 * c);
}

static void test_bands(void)
{
    CHECK(band_index(1000, 1) == 0 && band_index(1000, 0) == 0, "1 kHz is band 0");
    CHECK(band_index(33.42, 1) == -15 && strcmp(band_nominal(-15), "31.5") == 0,
          "33.4 Hz is in the 31.5 Hz third");
    CHECK(band_index(66.84, 0) == -4, "66.8 Hz is in the 63 Hz octave");
    CHECK(band_index(1000 * pow(10, 0.05), 1) == 0 &&
              band_index(1000 * pow(10, 0.05) * 1.0001, 1) == 1,
          "the upper edge 1122 Hz belongs to the 1 kHz third, just above it to 1.25 kHz");
    CHECK(band_index(8000, 0) == 3 && band_index(16000, 0) == 4, "8 kHz is octave 3");
    CHECK(band_nominal(14) == NULL && strcmp(band_nominal(13), "20000") == 0,
          "thirds end at 20 kHz");
}

/* The value of column col in the row whose THETA and PHI are given. */
static double nm_value(FILE *fp, double theta, double phi, int col)
{
    char line[512];
    rewind(fp);
    if (!fgets(line, sizeof line, fp)) return NAN;
    while (fgets(line, sizeof line, fp)) {
        double v[8] = {0};
        int n = sscanf(line, "%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4]);
        if (n > col && v[1] == theta && v[2] == phi) return v[col];
    }
    return NAN;
}

static void test_noisemodelling(void)
{
    struct sph_set set;
    set_init(&set);
    set.st = (struct sph_state){0, 0, 0, 0, 100, 0, 0, 0, 0};
    synth(set_add(&set), 5, 1000, 10, dipole_z, NULL);
    struct export_opts o = {0, "HZ", 5, NULL};
    FILE *fp = tmpfile();
    int bands[8], nb;
    struct err e;
    CHECK(export_nm_header(fp, &set, &o, bands, &nb, &e) == 0 && nb == 1, "one band: 1 kHz");
    CHECK(export_nm_set(fp, &set, 7, bands, nb, &o, &e) == 0, "the table of a dipole");
    char head[128] = "";
    rewind(fp);
    CHECK(fgets(head, sizeof head, fp) && strcmp(head, "DIR_ID,THETA,PHI,HZ1000\n") == 0,
          "header DIR_ID,THETA,PHI,HZ1000");
    int rows = 0;
    char line[256];
    while (fgets(line, sizeof line, fp))
        rows++;
    CHECK(rows == 37 * 72, "one row per direction of the 5 deg grid");
    CHECK_NEAR(nm_value(fp, 90, 0, 3), 10 * log10(3.0), 0.02,
               "the dipole's top: +4.77 dB (its DI) re the mean");
    CHECK_NEAR(nm_value(fp, -90, 135, 3), 10 * log10(3.0), 0.02, "its bottom likewise");
    CHECK(nm_value(fp, 0, 0, 3) <= -200 + 1e-9, "its silent equator: -200 dB (no sound)");
    CHECK_NEAR(nm_value(fp, 0, 0, 0), 7, 0, "DIR_ID as asked");
    fclose(fp);
    set_clear(&set);

    synth(set_add(&set), 5, 1000, 10, left_lobe, NULL);
    fp = tmpfile();
    export_nm_header(fp, &set, &o, bands, &nb, &e);
    export_nm_set(fp, &set, 1, bands, nb, &o, &e);
    double left = nm_value(fp, 0, 270, 3), right = nm_value(fp, 0, 90, 3);
    CHECK(left > 0 && right < 0 && fabs(left - right - 20) < 1e-9,
          "PHI 270 is the left side (70 dB), PHI 90 the right (50 dB), about the mean");
    fclose(fp);
    o.reference_max = 1;
    fp = tmpfile();
    export_nm_header(fp, &set, &o, bands, &nb, &e);
    export_nm_set(fp, &set, 1, bands, nb, &o, &e);
    CHECK_NEAR(nm_value(fp, 0, 270, 3), 0, 1e-9, "--reference max: the loudest direction is 0 dB");
    fclose(fp);
    struct sph *other = set_add(&set);
    synth(other, 5, 1000, 10, omni, NULL);
    strcpy(other->source, "fl");
    CHECK(export_nm_header(stdout, &set, &o, bands, &nb, &e) == -1 && strstr(e.msg, "one source"),
          "two sources at a waypoint are refused");
    set_free(&set);
}

static void test_hemisphere(void)
{
    struct sph_set set;
    set_init(&set);
    set.st = (struct sph_state){4, 1.5, 0, 0, 100, 0, 10, 2, 20};
    synth(set_add(&set), 5, 1000, 46.08, left_lobe, NULL);
    struct sph *h2 = set_add(&set);
    synth(h2, 5, 2000, 46.08, omni, NULL);
    h2->m = 2;
    int bands[8];
    struct err e;
    int nb = export_hemi_bands(&set, bands, 8, &e);
    CHECK(nb == 2 && bands[0] == 0 && bands[1] == 3, "bands 1000 and 2000 Hz");
    struct export_opts o = {0, "HZ", 30, "one\ntwo"};
    FILE *fp = tmpfile();
    export_hemi_header(fp, bands, nb, &o);
    CHECK(export_hemi_set(fp, &set, bands, nb, &o, &e) == 0, "the hemisphere table");
    rewind(fp);
    char line[1024];
    int comments = 0, rows = 0, header = 0;
    double down = NAN, right = NAN, nose = NAN, alpha = NAN;
    while (fgets(line, sizeof line, fp)) {
        if (line[0] == '#') {
            comments++;
            continue;
        }
        if (!header) {
            header =
                strcmp(
                    line,
                    "wp,t_s,V_mps,alpha_disk_deg,radius_m,theta_deg,phi_deg,L1000_dB,L2000_dB\n") ==
                0;
            continue;
        }
        double v[9];
        if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                   &v[5], &v[6], &v[7], &v[8]) != 9)
            continue;
        rows++;
        alpha = v[3];
        if (v[5] == 90 && v[6] == 0) down = v[7];
        if (v[5] == 90 && v[6] == 90) right = v[7];
        if (v[5] == 0 && v[6] == 0) nose = v[7];
    }
    fclose(fp);
    CHECK(header && comments >= 8, "comment lines, then the header row");
    CHECK(rows == 7 * 7, "theta 0..180 by phi -90..90 in 30 deg steps");
    CHECK_NEAR(down, 60, 1e-9, "theta 90, phi 0 is straight down (60 dB: no left-right part)");
    CHECK_NEAR(right, 50, 1e-9, "theta 90, phi 90 is the right side (60 - 10 dB)");
    CHECK_NEAR(nose, 60, 1e-9, "theta 0 is the nose");
    CHECK_NEAR(alpha, 8, 1e-12, "alpha_disk_deg = pitch - gamma");
    set_free(&set);
}

int main(void)
{
    test_bands();
    test_noisemodelling();
    test_hemisphere();
    return check_done();
}

/* The schemas' value ranges (`range` lines): schema_value_ok and its
 * message, the checks lib/rec makes on every row and lib/kv on every key,
 * and the agreement of the waypoint columns' ranges across the streams that
 * carry them. */
#include "check.h"
#include "err.h"
#include "kv.h"
#include "memsrc.h"
#include "rec.h"
#include "schema.h"

#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

/* Rows read from s as `schema`, or -1 with e set. */
static long read_as(const char *s, const char *schema, struct err *e)
{
    struct src src = {s, strlen(s), 0, SIZE_MAX};
    struct rec_reader *r = rec_open_fn(read_src, &src, "t.csv", schema, 0, e);
    if (!r) return -1;
    long rows = 0;
    int st;
    while ((st = rec_next(r, e)) > 0)
        rows++;
    rec_close(r);
    return st < 0 ? -1 : rows;
}

static const char *wp_names = "wp,t_s,x_m,y_m,z_m,heading_deg,pitch_deg,gamma_deg,V_mps,"
                              "alpha_disk_deg,rho_kgpm3,c_mps,rotor,blades,R_m,hub_x_m,hub_y_m,"
                              "hub_z_m,spin,omega_radps,ct,w_in_mps,collective_deg,power_W";
static const char *wp_row[] = {"0",   "2.5", "0",   "0",   "-100", "0", "2",    "0",
                               "30",  "-3",  "1.2", "340", "fl",   "3", "1.92", "2.39",
                               "1.5", "-1",  "1",   "70",  "0.01", "5", "12",   "50000"};
enum { WP_NCOL = sizeof wp_row / sizeof *wp_row };

/* A plain-CSV waypoints/1 stream of one row with column `col` (0-based) set
 * to v (NULL: the row as it is), read; want NULL: it must read, else fail
 * with a message holding want. */
static void wp_case(int col, const char *v, const char *want, const char *what)
{
    char text[1024];
    size_t n = (size_t)snprintf(text, sizeof text, "%s\n", wp_names);
    for (int i = 0; i < WP_NCOL; i++)
        n += (size_t)snprintf(text + n, sizeof text - n, "%s%s", i ? "," : "",
                              i == col && v ? v : wp_row[i]);
    snprintf(text + n, sizeof text - n, "\n");
    struct err e = {""};
    long rows = read_as(text, "waypoints/1", &e);
    int ok = want ? rows < 0 && strstr(e.msg, want) != NULL : rows == 1;
    CHECK(ok, what);
    if (!ok) printf("#   got: %s\n", rows < 0 ? e.msg : "(read)");
}

static void test_rows(void)
{
    wp_case(-1, NULL, NULL, "a waypoint row inside every range reads");
    wp_case(22, "1e300", "t.csv:2: column 23 'collective_deg': outside [-90, 90]: '1e300'",
            "collective_deg = 1e300: file, line, column number and name, range, value");
    wp_case(22, "-90", NULL, "a closed end is inside: collective_deg = -90");
    wp_case(22, "inf", "column 23 'collective_deg': outside [-90, 90]: 'inf'",
            "inf is outside a finite range");
    wp_case(22, "nan", "column 23 'collective_deg': nan is not allowed",
            "nan where the schema forbids it (before the range)");
    wp_case(8, "339.99", NULL, "V_mps just below c_mps reads (the end refers to the row's c_mps)");
    wp_case(8, "340", "column 9 'V_mps': outside [0, c_mps) (c_mps = 340): '340'",
            "V_mps = c_mps: the open end refers to the row's c_mps, and names its value");
    wp_case(8, "0", NULL, "V_mps = 0: the closed end");
    wp_case(8, "-1e-300", "outside [0, c_mps)", "V_mps below its closed end");
    wp_case(11, "1000.5", "column 12 'c_mps': outside [100, 1000]: '1000.5'",
            "c_mps above its range");
    wp_case(18, "0", "column 19 'spin': outside {-1, 1}: '0'", "spin = 0: outside the set");
    wp_case(18, "7", "column 19 'spin': outside {-1, 1}: '7'", "spin = 7: outside the set");
    wp_case(13, "33", "column 14 'blades': outside [1, 32]: '33'", "an integer range");
    wp_case(16, "inf", "column 17 'hub_y_m': outside [-1000, 1000]: 'inf'", "a hub at y = inf");
    wp_case(14, "-1", "column 15 'R_m': outside (0, 100]: '-1'", "an open end at 0");

    /* the columns in another order: a range's other column may come later */
    struct err e = {""};
    long rows = read_as("c_mps,V_mps,wp,t_s,x_m,y_m,z_m,heading_deg,pitch_deg,gamma_deg,"
                        "alpha_disk_deg,rho_kgpm3,rotor,blades,R_m,hub_x_m,hub_y_m,hub_z_m,spin,"
                        "omega_radps,ct,w_in_mps,collective_deg,power_W\n"
                        "300,310,0,0,0,0,0,0,0,0,0,1.2,fl,3,1.92,2,1,0,1,70,0.01,5,12,5e4\n",
                        "waypoints/1", &e);
    CHECK(rows < 0 && strstr(e.msg, "column 2 'V_mps': outside [0, c_mps) (c_mps = 300): '310'"),
          "the columns reordered: V_mps against the row's c_mps, wherever it stands");

    /* an ECSV stream: the declared schema's ranges, checked when asked */
    static const char *ecsv = "# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n"
                              "# - {name: x_m, unit: m, datatype: float64}\n"
                              "# - {name: y_m, unit: m, datatype: float64}\n"
                              "# - {name: z_m, unit: m, datatype: float64}\n"
                              "# meta:\n#   schema: points/1\nx_m,y_m,z_m\n1,2,3\n4,5e6,6\n";
    rows = read_as(ecsv, "points/1", &e);
    CHECK(rows < 0 && strstr(e.msg, "t.csv:12: column 2 'y_m': outside [-1e6, 1e6]: '5e6'"),
          "an ECSV points/1 stream: its second row's y_m 5e6 m is refused at its line");
}

/* A field by hand: float64, with range r (NULL: none). */
static struct schema_field field(const struct schema_range *r)
{
    return (struct schema_field){"x", "", "float64", 1, 0, 1, 0, "test", r};
}

static void test_value_ok(void)
{
    struct schema_field f = field(NULL);
    CHECK(schema_value_ok(&f, 1e300, NAN, NAN) && !schema_value_ok(&f, INFINITY, NAN, NAN) &&
              !schema_value_ok(&f, -INFINITY, NAN, NAN),
          "no range: any finite float, no infinity");
    char why[128];
    schema_value_why(&f, NAN, NAN, why, sizeof why);
    CHECK_STR(why, "not finite", "no range: the reason");

    /* [-inf, 300]: a closed infinite end lets -inf through */
    struct schema_range lvl = {{-INFINITY, NULL, 0}, {300, NULL, 0}, 0, NULL, "[-inf, 300]"};
    f = field(&lvl);
    CHECK(schema_value_ok(&f, -INFINITY, NAN, NAN) && schema_value_ok(&f, 300, NAN, NAN) &&
              !schema_value_ok(&f, INFINITY, NAN, NAN) && !schema_value_ok(&f, 300.0001, NAN, NAN),
          "[-inf, 300]: -inf and 300 inside, +inf and 300.0001 outside");

    /* (0, 2*R] with R a field: the end scales the other field's value */
    struct schema_range half = {{0, NULL, 1}, {2, "R", 0}, 0, NULL, "(0, 2*R]"};
    f = field(&half);
    CHECK(!schema_value_ok(&f, 0, NAN, 1.5) && schema_value_ok(&f, 3, NAN, 1.5) &&
              !schema_value_ok(&f, 3.0000001, NAN, 1.5),
          "(0, 2*R] with R = 1.5: 0 outside, 3 inside, 3.0000001 outside");
    CHECK(schema_value_ok(&f, 1e9, NAN, NAN) && !schema_value_ok(&f, -1, NAN, NAN),
          "(0, 2*R] without R: the upper end is not checked, the lower is");
    schema_value_why(&f, NAN, 1.5, why, sizeof why);
    CHECK_STR(why, "outside (0, 2*R] (R = 1.5)", "the reason names the other field's value");

    static const double odd[] = {1, 3, 5};
    struct schema_range set = {{0, NULL, 0}, {0, NULL, 0}, 3, odd, "{1, 3, 5}"};
    f = field(&set);
    CHECK(schema_value_ok(&f, 3, NAN, NAN) && !schema_value_ok(&f, 2, NAN, NAN) &&
              !schema_value_ok(&f, NAN, NAN, NAN),
          "a set: its members only");
}

/* The vehicle file of the tests with `line` added at its top. */
static struct kv *vehicle_with(const char *line, struct err *e)
{
    char path[] = "/tmp/test_range.XXXXXX";
    int fd = mkstemp(path);
    FILE *out = fd >= 0 ? fdopen(fd, "w") : NULL, *in = fopen("tests/data/test.vehicle", "r");
    if (!out || !in) {
        err_set(e, "cannot write the scratch vehicle");
        return NULL;
    }
    fprintf(out, "%s", line);
    char buf[512];
    while (fgets(buf, sizeof buf, in))
        if (strncmp(buf, line, strcspn(line, " ")) != 0 || buf[strcspn(line, " ")] != ' ')
            fputs(buf, out);
    fclose(in);
    fclose(out);
    struct kv *kv = kv_load(path, "vehicle/1", e);
    remove(path);
    return kv;
}

static void test_keys(void)
{
    struct err e = {""};
    struct kv *kv = vehicle_with("", &e);
    CHECK(kv != NULL, "the test vehicle is inside every range");
    kv_free(kv);
    kv = vehicle_with("hub_radius_m = 1.92\n", &e);
    CHECK(!kv && strstr(e.msg, ":1: key 'hub_radius_m': 1.92 is outside [0, R_m) (R_m = 1.92)"),
          "a key against another key set further down: hub_radius_m = R_m refused at its line");
    if (kv) kv_free(kv);
    kv = vehicle_with("hub_radius_m = 0.3\n", &e);
    CHECK(kv != NULL, "hub_radius_m below R_m reads");
    kv_free(kv);
    kv = vehicle_with("spin = 1 -1 2 1\n", &e);
    CHECK(!kv && strstr(e.msg, ":1: key 'spin': value 3, 2, is outside {-1, 1}"),
          "a value of a many-valued key: its place in the list");
    if (kv) kv_free(kv);
    kv = vehicle_with("mass_kg = inf\n", &e);
    CHECK(!kv && strstr(e.msg, "key 'mass_kg': inf is outside (0, 1e6]"), "an infinite mass");
    if (kv) kv_free(kv);
}

/* Every column of the waypoint block has one range in every stream that
 * carries the block. */
static void test_agreement(void)
{
    const struct schema *wp = schema_find("waypoints/1");
    static const char *others[] = {"loads/1", "totals/1"};
    for (int k = 0; k < 2; k++) {
        const struct schema *s = schema_find(others[k]);
        int same = wp && s, n = 0;
        for (int i = 0; same && i < wp->nfields; i++) {
            const struct schema_field *a = &wp->fields[i], *b = schema_field_find(s, a->name);
            const char *ta = a->range ? a->range->text : "",
                       *tb = b && b->range ? b->range->text : "";
            if (!b || strcmp(ta, tb) != 0) {
                printf("# %s: %s '%s' in waypoints/1, '%s' in %s\n", others[k], a->name, ta, tb,
                       others[k]);
                same = 0;
            }
            n += a->range != NULL;
        }
        char what[128];
        snprintf(what, sizeof what, "the waypoint columns' ranges (%d) are the same in %s", n,
                 others[k]);
        CHECK(same && n == wp->nfields - 1, what);
    }
}

int main(void)
{
    test_rows();
    test_value_ok();
    test_keys();
    test_agreement();
    return check_done();
}

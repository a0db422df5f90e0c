/* Unit tests of lib/opt's size parser: the forms and limits of the three
 * programs that take --size (footprint, sphere, rec plot). */
#include "check.h"
#include "opt.h"

int main(void)
{
    double w = -1, h = -1;
    CHECK(opt_parse_size("800x600", 100, 10000, 0, &w, &h) == 0 && w == 800 && h == 600, "WxH");
    CHECK(opt_parse_size("800.5x1e3", 100, 10000, 0, &w, &h) == 0 && w == 800.5 && h == 1000,
          "numbers, not only whole ones");
    w = h = -1;
    CHECK(opt_parse_size("800", 100, 10000, 0, &w, &h) < 0 && w == -1 && h == -1,
          "W alone is refused unless asked for, and nothing is set");
    CHECK(opt_parse_size("800", 100, 20000, OPT_SIZE_W_ALONE, &w, &h) == 0 && w == 800 && h == 0,
          "W alone: the height 0");
    CHECK(opt_parse_size("99x600", 100, 10000, 0, &w, &h) < 0, "below the limit");
    CHECK(opt_parse_size("800x10001", 100, 10000, 0, &w, &h) < 0, "above the limit");
    CHECK(opt_parse_size("100x10000", 100, 10000, 0, &w, &h) == 0, "the limits themselves");
    CHECK(opt_parse_size("nanx600", 100, 10000, 0, &w, &h) < 0, "nan");
    CHECK(opt_parse_size("infx600", 100, 10000, 0, &w, &h) < 0, "inf");
    CHECK(opt_parse_size("800x", 100, 10000, OPT_SIZE_W_ALONE, &w, &h) < 0, "an empty height");
    CHECK(opt_parse_size("x600", 100, 10000, 0, &w, &h) < 0, "an empty width");
    CHECK(opt_parse_size("800x600x2", 100, 10000, 0, &w, &h) < 0, "three numbers");
    CHECK(opt_parse_size("640.5", 100, 20000, OPT_SIZE_WHOLE | OPT_SIZE_W_ALONE, &w, &h) < 0,
          "whole numbers only when asked");
    CHECK(opt_parse_size("640x480", 100, 20000, OPT_SIZE_WHOLE, &w, &h) == 0 && w == 640 &&
              h == 480,
          "whole WxH");
    CHECK(opt_parse_size("1e3", 100, 20000, OPT_SIZE_WHOLE | OPT_SIZE_W_ALONE, &w, &h) < 0,
          "a whole number is digits");
    CHECK(opt_parse_size("99999999999999999999", 100, 20000, OPT_SIZE_WHOLE | OPT_SIZE_W_ALONE, &w,
                         &h) < 0,
          "a whole number out of range");
    return check_done();
}

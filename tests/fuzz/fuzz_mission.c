/* fuzz_mission: a fuzz target for the mission file (mission/1,
 * lib/mission.c through lib/kv.c).  The input is the file.  A mission
 * that loads must hold finite numbers and at least one collocation node. */
#include "fuzz.h"
#include "mission.h"

#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct mission m;
    struct err e;
    if (mission_load(fuzz_file("fuzz.mission", data, size), &m, &e) != 0) return 0;
    const double num[] = {m.altitude_m,          m.cruise_speed_mps, m.x_end_m,
                          m.x_start_m,           m.u_max_mps,        m.q_max_radps,
                          m.pitch_max_rad,       m.ct_rate_max_ps,   m.t_max_s,
                          m.energy_weight_pJ,    m.rate_weight,      m.dt_s,
                          m.temperature_offset_K};
    for (size_t i = 0; i < sizeof num / sizeof num[0]; i++)
        if (!isfinite(num[i]))
            fuzz_finding("mission_load accepted a non-finite value (field %zu: %g)", i, num[i]);
    if (m.nodes < 1) fuzz_finding("mission_load accepted %d nodes", m.nodes);
    return 0;
}

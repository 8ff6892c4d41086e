/* The MAVLink endpoint's parser under random bytes (a fixed budget; built with the sanitizers in CI, which catch any
 * out-of-bounds access): random bytes, and valid frames of the vehicle's own messages spliced into them, cut short
 * and with single bytes changed. Whatever arrives, nothing the link commands changes unless a complete CRC-valid
 * frame of a command arrived: random bytes never arm, never move the reference, never change a parameter. The frames'
 * meaning is tested from Python against pymavlink (tests/test_mavlink.py). */
#include "oc_mavlink.h"
#include "oc_params_generated.h"
#include "oc_test.h"
#include <string.h>

/* the budget: bytes fed in all */
#define FUZZ_BYTES 20000000L

static uint64_t xorshift(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

typedef struct {
    oc_flight_params params;
    oc_flight_cache cache;
    oc_flight_state state;
    oc_flight_sensors sensors;
    oc_fc_reference ref;
    oc_flight_output out;
    oc_mav_params link_params;
    oc_mav_state link;
    oc_mav_vehicle view;
} vehicle;

static void make(vehicle *v)
{
    memset(v, 0, sizeof *v);
    v->params = OC_FLIGHT_PARAMS;
    oc_flight_init(&v->params, &v->cache);
    oc_flight_reset(&v->params, &v->state, 0);
    oc_mav_init(&v->link_params, OC_GEN_ATTITUDE_HZ);
    oc_mav_reset(&v->link_params, &v->link);
    v->view.params = &v->params;
    v->view.cache = &v->cache;
    v->view.state = &v->state;
    v->view.sensors = &v->sensors;
    v->view.ref = &v->ref;
    v->view.out = &v->out;
}

static void test_random_bytes_never_command(void)
{
    static vehicle v;
    static vehicle clean;
    uint8_t frames[64][OC_MAV_FRAME_MAX];
    int32_t lengths[64], n_frames = 0, tick;
    uint64_t seed = 0x9E3779B97F4A7C15ULL;
    long fed = 0;
    make(&v);
    /* the vehicle's own frames, valid MAVLink 2 of messages it does not act on when it receives them */
    for (tick = 0; tick < 2 * OC_GEN_ATTITUDE_HZ && n_frames < 64; ++tick) {
        int32_t n;
        oc_mav_tick(&v.link_params, &v.link, &v.view);
        while (n_frames < 64 && (n = oc_mav_transmit(&v.link_params, &v.link, &v.view, frames[n_frames])) > 0)
            lengths[n_frames++] = n;
    }
    OC_CHECK(n_frames > 10);
    clean = v;
    while (fed < FUZZ_BYTES) {
        const uint64_t r = xorshift(&seed);
        if (r % 4 == 0) {
            /* a frame, whole, cut short, or with one byte changed */
            const int32_t k = (int32_t)((r >> 8) % (uint64_t)n_frames), len = lengths[k];
            uint8_t f[OC_MAV_FRAME_MAX];
            int32_t i, n = len;
            memcpy(f, frames[k], (size_t)len);
            if ((r >> 16) % 3 == 1) n = (int32_t)((r >> 24) % (uint64_t)len);
            if ((r >> 16) % 3 == 2) f[(r >> 24) % (uint64_t)len] ^= (uint8_t)(1 + (r >> 40) % 255);
            for (i = 0; i < n; ++i) oc_mav_receive(&v.link_params, &v.link, f[i], &v.view);
            fed += n;
        } else {
            const int32_t n = (int32_t)((r >> 8) % 64);
            int32_t i;
            for (i = 0; i < n; ++i) oc_mav_receive(&v.link_params, &v.link, (uint8_t)xorshift(&seed), &v.view);
            fed += n;
        }
    }
    OC_CHECK(v.sensors.arm_command == OC_ARM_NONE);
    OC_CHECK(memcmp(&v.ref, &clean.ref, sizeof v.ref) == 0);
    OC_CHECK(memcmp(&v.params, &clean.params, sizeof v.params) == 0);
    OC_CHECK(memcmp(&v.link_params, &clean.link_params, sizeof v.link_params) == 0);
    OC_CHECK(v.link.rx_bad > 0);
    /* a fix can come from random bytes only through a valid frame; none of the vehicle's own is one */
    OC_CHECK(v.link.fix_tick < 0);
}

int main(void)
{
    test_random_bytes_never_command();
    return OC_TEST_RESULT();
}

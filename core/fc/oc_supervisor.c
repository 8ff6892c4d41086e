#include "oc_supervisor.h"

#include "oc_link.h"

void oc_supervisor_reset(oc_supervisor_state *s, int armed)
{
    int k;
    s->state = armed ? OC_STATE_ARMED : OC_STATE_DISARMED;
    s->cause = OC_CAUSE_NONE;
    s->overruns = 0;
    s->stuck_count = s->landed_count = 0;
    s->airborne = armed; /* a simulation that starts in flight is airborne */
    s->v_down_filtered = s->depth_filtered = OC_R(0.0);
    for (k = 0; k < 3; ++k) {
        s->last_gyro[k] = OC_R(0.0);
        s->last_gyro_bits[k] = 0;
    }
}

#ifdef OC_FC_DOUBLE
/* The double build (precision tests only): plain comparisons. */
int32_t oc_supervisor_check_imu(const oc_supervisor_params *p, oc_supervisor_state *s, int32_t imu_valid,
                                const oc_real gyro_B[3], const oc_real accel_B[3])
{
    int k, same = 1;
    if (!imu_valid) return OC_CAUSE_IMU_READ;
    for (k = 0; k < 3; ++k) {
        if (!(OC_FABS(gyro_B[k]) < p->gyro_max_rad_s) || !(OC_FABS(accel_B[k]) < p->accel_max_m_s2))
            return OC_CAUSE_IMU_RANGE;
        same &= gyro_B[k] == s->last_gyro[k];
        s->last_gyro[k] = gyro_B[k];
    }
    s->stuck_count = same ? s->stuck_count + 1 : 0;
    return p->stuck_ticks > 0 && s->stuck_count >= p->stuck_ticks ? OC_CAUSE_IMU_STUCK : OC_CAUSE_NONE;
}
#else
static uint32_t bits_of(oc_real x)
{
    union {
        float f;
        uint32_t u;
    } v;
    v.f = x;
    return v.u;
}

/* On the bit patterns, because soft-float comparisons are dear on the AVR: positive IEEE-754 floats order as
 * their integers and every NaN's magnitude lies above infinity's, so |x| < max is a comparison of integers
 * that a NaN fails; a stuck sensor repeats its registers exactly, so "unchanged" is equality of the patterns
 * (the gyro's: the MPU-6000 latches all its sample registers together, and the gyro's noise, unlike a resting
 * accelerometer's quantised reading, changes every sample). */
int32_t oc_supervisor_check_imu(const oc_supervisor_params *p, oc_supervisor_state *s, int32_t imu_valid,
                                const oc_real gyro_B[3], const oc_real accel_B[3])
{
    const uint32_t gmax = bits_of(p->gyro_max_rad_s), amax = bits_of(p->accel_max_m_s2);
    int k, same = 1;
    if (!imu_valid) return OC_CAUSE_IMU_READ;
    for (k = 0; k < 3; ++k) {
        const uint32_t g = bits_of(gyro_B[k]);
        if ((g & 0x7FFFFFFFUL) >= gmax || (bits_of(accel_B[k]) & 0x7FFFFFFFUL) >= amax) return OC_CAUSE_IMU_RANGE;
        same &= g == s->last_gyro_bits[k];
        s->last_gyro_bits[k] = g;
    }
    s->stuck_count = same ? s->stuck_count + 1 : 0;
    return p->stuck_ticks > 0 && s->stuck_count >= p->stuck_ticks ? OC_CAUSE_IMU_STUCK : OC_CAUSE_NONE;
}
#endif

int32_t oc_supervisor_arm_refusal(const oc_supervisor_params *p, oc_real tilt_cos, const oc_real omega_B[3],
                                  oc_real throttle)
{
    int k;
    if (!(tilt_cos >= p->arm_tilt_cos_min)) return OC_ARM_REFUSED_TILT;
    if (!(throttle < p->arm_throttle_max)) return OC_ARM_REFUSED_THROTTLE;
    for (k = 0; k < 3; ++k)
        if (!(OC_FABS(omega_B[k]) < p->arm_rate_max_rad_s)) return OC_ARM_REFUSED_RATE;
    return OC_ARM_OK;
}

int oc_supervisor_may_arm(const oc_supervisor_params *p, oc_real tilt_cos, const oc_real omega_B[3], oc_real throttle)
{
    return oc_supervisor_arm_refusal(p, tilt_cos, omega_B, throttle) == OC_ARM_OK;
}

int oc_supervisor_landed(const oc_supervisor_params *p, oc_supervisor_state *s, oc_real v_down_m_s, oc_real depth_m,
                         int descending)
{
    s->v_down_filtered += p->speed_filter_gain * (v_down_m_s - s->v_down_filtered);
    s->depth_filtered += p->speed_filter_gain * (depth_m - s->depth_filtered);
    if (s->depth_filtered < -p->landed_depth_m) s->airborne = 1;
    if (s->airborne && OC_FABS(s->v_down_filtered) < p->landed_speed_m_s &&
        (descending || s->depth_filtered > p->landed_depth_m))
        ++s->landed_count;
    else s->landed_count = 0;
    return s->landed_count >= p->landed_ticks;
}

static void put16(uint8_t *b, uint16_t v)
{
    b[0] = (uint8_t)(v & 0xFF);
    b[1] = (uint8_t)(v >> 8);
}

void oc_telemetry_pack(const oc_supervisor_state *s, uint32_t tick, oc_real battery_v, int32_t saturation, uint8_t seq,
                       uint8_t out[OC_TELEMETRY_BYTES])
{
    const uint8_t extra = OC_TELEMETRY_CRC_EXTRA;
    uint8_t *pl = out + 6;
    oc_real mv = battery_v * OC_R(1000.0);
    uint16_t crc;
    out[0] = 0xFE;
    out[1] = OC_TELEMETRY_PAYLOAD;
    out[2] = seq;
    out[3] = 1;
    out[4] = 1;
    out[5] = OC_TELEMETRY_MSG_ID;
    put16(pl, (uint16_t)(tick & 0xFFFF));
    put16(pl + 2, (uint16_t)(tick >> 16));
    put16(pl + 4, (uint16_t)(s->overruns > 65535 ? 65535 : (s->overruns < 0 ? 0 : s->overruns)));
    if (!(mv > OC_R(0.0))) mv = OC_R(0.0);
    if (mv > OC_R(65535.0)) mv = OC_R(65535.0);
    put16(pl + 6, (uint16_t)(mv + OC_R(0.5)));
    pl[8] = (uint8_t)s->state;
    pl[9] = (uint8_t)s->cause;
    put16(pl + 10, (uint16_t)(saturation & 0xFFFF));
    crc = oc_crc_x25(0xFFFF, out + 1, 5 + OC_TELEMETRY_PAYLOAD);
    crc = oc_crc_x25(crc, &extra, 1);
    put16(out + 6 + OC_TELEMETRY_PAYLOAD, crc);
}

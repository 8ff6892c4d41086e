#include "oc_mavlink.h"

#include <stddef.h>
#include <string.h>

/* The library's helpers without message signing (the link has no keys) and with no function that keeps its own
 * state: the endpoint passes its own status and message buffers (mavlink_frame_char_buffer, *_pack_status). */
#define MAVLINK_NO_SIGN_PACKET
#define MAVLINK_NO_SIGNATURE_CHECK
/* The generated library's own warnings (its encode helpers take addresses of packed members, which the endpoint
 * never calls) are not the flight code's: silenced for its headers only. */
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpragmas"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Waddress-of-packed-member"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#include "mavlink/omnicopter/mavlink.h"
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

/* MAV_TYPE_GENERIC_MULTIROTOR: rotors and fans, none of MAVLink's named frames (a coaxial pair and three tilting
 * ducted fans). */
#define VEHICLE_TYPE MAV_TYPE_GENERIC_MULTIROTOR
#define MS_PER_S 1000
/* A velocity beyond this (m/s) is no motion-capture measurement of this vehicle (it hovers, it moves at a few m/s). */
#define SPEED_MAX 100.0f
#define HUNDRED 100

/* ---- parameters ---------------------------------------------------------------------------------------------- */
#define FP(field) 0, 0, (uint16_t)offsetof(oc_flight_params, field)
#define FP_INT(field) 0, 1, (uint16_t)offsetof(oc_flight_params, field)
#define LP(field) 1, 0, (uint16_t)offsetof(oc_mav_params, field)

/* Names of at most 16 characters; ranges wide enough for any vehicle of this kind, narrow enough that a typing
 * slip (a gain 100 times too large, a negative time) is refused. */
static const oc_mav_param PARAMS[] = {
    {"POS_KP_N", FP(fc.pos_kp[0]), 0.0f, 50.0f},
    {"POS_KP_E", FP(fc.pos_kp[1]), 0.0f, 50.0f},
    {"POS_KP_D", FP(fc.pos_kp[2]), 0.0f, 50.0f},
    {"POS_KD_N", FP(fc.pos_kd[0]), 0.0f, 50.0f},
    {"POS_KD_E", FP(fc.pos_kd[1]), 0.0f, 50.0f},
    {"POS_KD_D", FP(fc.pos_kd[2]), 0.0f, 50.0f},
    {"POS_INT_ON", FP_INT(fc.integral), 0.0f, 1.0f},
    {"POS_KI_N", FP(fc.pos_ki[0]), 0.0f, 50.0f},
    {"POS_KI_E", FP(fc.pos_ki[1]), 0.0f, 50.0f},
    {"POS_KI_D", FP(fc.pos_ki[2]), 0.0f, 50.0f},
    {"POS_INT_MAX", FP(fc.integral_max_m_s2), 0.0f, 10.0f},
    {"ATT_KP_ROLL", FP(fc.pd_kp[0]), 0.0f, 1000.0f},
    {"ATT_KP_PITCH", FP(fc.pd_kp[1]), 0.0f, 1000.0f},
    {"ATT_KP_YAW", FP(fc.pd_kp[2]), 0.0f, 1000.0f},
    {"ATT_KD_ROLL", FP(fc.pd_kd[0]), 0.0f, 1000.0f},
    {"ATT_KD_PITCH", FP(fc.pd_kd[1]), 0.0f, 1000.0f},
    {"ATT_KD_YAW", FP(fc.pd_kd[2]), 0.0f, 1000.0f},
    {"TILT_MAX_RAD", FP(fc.tilt_max_rad), 0.02f, 1.2f},
    {"FS_DESCENT", FP(sv.descent_rate_m_s), 0.1f, 3.0f},
    {"FS_FIX_TIMEOUT", LP(fix_timeout_s), 0.1f, 10.0f},
    {"FS_GCS_TIMEOUT", LP(gcs_timeout_s), 1.0f, 120.0f},
    {"TKOFF_MAX_M", LP(takeoff_max_m), 0.1f, 50.0f},
};
#define N_PARAMS ((int32_t)(sizeof PARAMS / sizeof PARAMS[0]))
/* the answers due are bits of oc_mav_state.param_want */
typedef char params_fit_the_answer_bits[N_PARAMS <= 32 ? 1 : -1];

int32_t oc_mav_param_count(void)
{
    return N_PARAMS;
}

const oc_mav_param *oc_mav_param_at(int32_t i)
{
    return i >= 0 && i < N_PARAMS ? &PARAMS[i] : NULL;
}

static void *param_field(const oc_mav_param *d, const oc_mav_params *p, const oc_flight_params *fp)
{
    const char *base = d->link ? (const char *)p : (const char *)fp;
    return (void *)(base + d->offset);
}

float oc_mav_param_get(const oc_mav_params *p, const oc_flight_params *fp, int32_t i)
{
    const oc_mav_param *d = oc_mav_param_at(i);
    if (!d) return 0.0f;
    if (d->is_int) return (float)*(const int *)param_field(d, p, fp);
    return (float)*(const oc_real *)param_field(d, p, fp);
}

static int32_t param_index(const char id[16])
{
    int32_t i;
    for (i = 0; i < N_PARAMS; ++i)
        if (strncmp(PARAMS[i].name, id, 16) == 0) return i;
    return -1;
}

/* ---- set-up ---------------------------------------------------------------------------------------------------- */
static int32_t ticks_of(int32_t tick_hz, int32_t per_s)
{
    const int32_t t = tick_hz / per_s;
    return t > 0 ? t : 1;
}

void oc_mav_init(oc_mav_params *p, int32_t tick_hz)
{
    /* rates per second of each stream, and the fastest a ground station may ask for: 57,600 baud carries 5,760
     * bytes/s, and the attitude at 50 Hz (2,200 bytes/s) with everything else at its default fits beside the
     * fixes coming the other way on their own half of the link (docs/ground-station.md, "Link budget") */
    static const int32_t rate[OC_MAV_STREAMS] = {1, 1, 25, 10, 5, 1, 2, 10};
    static const int32_t fastest[OC_MAV_STREAMS] = {1, 2, 50, 25, 10, 2, 5, 25};
    int k;
    memset(p, 0, sizeof *p);
    p->system_id = 1;
    p->component_id = MAV_COMP_ID_AUTOPILOT1;
    p->tick_hz = tick_hz > 0 ? tick_hz : 1;
    for (k = 0; k < OC_MAV_STREAMS; ++k) {
        p->period_ticks[k] = ticks_of(p->tick_hz, rate[k]);
        p->min_period_ticks[k] = ticks_of(p->tick_hz, fastest[k]);
    }
    p->fix_timeout_s = 0.5f;
    p->gcs_timeout_s = 5.0f;
    p->takeoff_max_m = 5.0f;
    p->position_max_m = 1000.0f;
}

void oc_mav_reset(const oc_mav_params *p, oc_mav_state *s)
{
    int k;
    memset(s, 0, sizeof *s);
    for (k = 0; k < OC_MAV_STREAMS; ++k) {
        s->period[k] = p->period_ticks[k];
        s->wait[k] = p->period_ticks[k]; /* every stream due at the first tick: a ground station sees us at once */
    }
    s->param_next = -1;
    s->fix_tick = s->speed_tick = s->gcs_tick = -1;
    s->last_state = OC_STATE_DISARMED;
}

/* ---- what the vehicle says ------------------------------------------------------------------------------------ */
static void event(oc_mav_state *s, uint8_t code, int32_t value)
{
    if (s->events >= OC_MAV_EVENTS) {
        ++s->events_dropped;
        return;
    }
    s->event_code[s->events] = code;
    s->event_value[s->events] = (int16_t)(value > 32767 ? 32767 : value < -32768 ? -32768 : value);
    ++s->events;
}

static void ack(oc_mav_state *s, uint16_t command, uint8_t result, const mavlink_message_t *from)
{
    if (s->acks >= OC_MAV_ACKS) return; /* the ground station repeats a command it has no answer to */
    s->ack_command[s->acks] = command;
    s->ack_result[s->acks] = result;
    s->ack_system[s->acks] = from->sysid;
    s->ack_component[s->acks] = from->compid;
    ++s->acks;
}

/* A message for this vehicle: addressed to it, or to every system (target 0, MAVLink's broadcast: a ground station
 * that has not heard a heartbeat yet sends so). */
static int for_us(const oc_mav_params *p, uint8_t target_system)
{
    return target_system == p->system_id || target_system == 0;
}

static int finite(float x)
{
    return x - x == 0.0f; /* false for NaN and both infinities, without libm */
}

static int in_range(float x, float lim)
{
    return finite(x) && x <= lim && x >= -lim;
}

static oc_real fix_age_s(const oc_mav_params *p, const oc_mav_state *s)
{
    return s->fix_tick < 0 ? (oc_real)1e30f : (oc_real)(s->tick - s->fix_tick) / (oc_real)p->tick_hz;
}

/* ---- commands -------------------------------------------------------------------------------------------------- */
static int32_t arm_refusal(const oc_mav_params *p, const oc_mav_state *s, const oc_mav_vehicle *v)
{
    const oc_flight_state *fs = v->state;
    if (fs->sv.state == OC_STATE_FAILSAFE) return OC_MAV_ARM_REFUSED_FAILSAFE;
    if (!fs->est.initialised) return OC_MAV_ARM_REFUSED_ALIGNING;
    if (fs->tasks_bad) return OC_MAV_ARM_REFUSED_IMU;
    if (fix_age_s(p, s) > p->fix_timeout_s) return OC_MAV_ARM_REFUSED_NO_FIX;
    return oc_supervisor_arm_refusal(&v->params->sv, fs->meas.tilt_cos, fs->meas.omega_B, v->sensors->throttle);
}

static uint8_t arm_disarm(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, float arm, float force)
{
    const int32_t state = v->state->sv.state;
    if (arm == 1.0f) {
        int32_t why;
        if (state == OC_STATE_ARMED) return MAV_RESULT_ACCEPTED;
        why = arm_refusal(p, s, v);
        if (why != OC_ARM_OK) {
            event(s, OC_MAV_EV_ARM_REFUSED, why);
            return MAV_RESULT_DENIED;
        }
        v->sensors->arm_command = OC_ARM_REQUEST;
        return MAV_RESULT_ACCEPTED;
    }
    if (arm != 0.0f) return MAV_RESULT_DENIED; /* param1 is 0 or 1 (NaN is no default here) */
    if (state == OC_STATE_DISARMED) return MAV_RESULT_ACCEPTED;
    if (force == (float)OC_MAV_FORCE_DISARM) {
        event(s, OC_MAV_EV_EMERGENCY_STOP, 0);
    } else if (state == OC_STATE_FAILSAFE || v->state->sv.airborne) {
        event(s, OC_MAV_EV_DISARM_REFUSED, 0);
        return MAV_RESULT_DENIED;
    }
    v->sensors->arm_command = OC_DISARM_REQUEST;
    s->landing = 0;
    return MAV_RESULT_ACCEPTED;
}

static uint8_t takeoff(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, float height)
{
    int k;
    if (!finite(height) || !(height > 0.0f) || height > p->takeoff_max_m) return MAV_RESULT_DENIED;
    if (v->state->sv.state != OC_STATE_ARMED || !s->home_valid) {
        event(s, OC_MAV_EV_COMMAND_REFUSED, MAV_CMD_NAV_TAKEOFF);
        return MAV_RESULT_DENIED;
    }
    for (k = 0; k < 2; ++k) v->ref->p_N[k] = v->sensors->p_N[k];
    v->ref->p_N[2] = s->home_N[2] - (oc_real)height;
    s->landing = 0;
    event(s, OC_MAV_EV_TAKEOFF, (int32_t)(height * HUNDRED + 0.5f));
    return MAV_RESULT_ACCEPTED;
}

static uint8_t land(oc_mav_state *s, const oc_mav_vehicle *v)
{
    int k;
    if (v->state->sv.state != OC_STATE_ARMED) return MAV_RESULT_DENIED;
    for (k = 0; k < 2; ++k) v->ref->p_N[k] = v->sensors->p_N[k];
    v->ref->p_N[2] = v->sensors->p_N[2];
    s->landing = 1;
    event(s, OC_MAV_EV_LANDING, 0);
    return MAV_RESULT_ACCEPTED;
}

static int32_t stream_of(float message_id)
{
    if (!(message_id >= 0.0f && message_id < 16777216.0f)) return -1; /* MAVLink's ids are 24-bit */
    switch ((int32_t)message_id) {
    case MAVLINK_MSG_ID_HEARTBEAT:
        return OC_MAV_STREAM_HEARTBEAT;
    case MAVLINK_MSG_ID_SYS_STATUS:
        return OC_MAV_STREAM_SYS_STATUS;
    case MAVLINK_MSG_ID_ATTITUDE_QUATERNION:
        return OC_MAV_STREAM_ATTITUDE;
    case MAVLINK_MSG_ID_LOCAL_POSITION_NED:
        return OC_MAV_STREAM_POSITION;
    case MAVLINK_MSG_ID_SERVO_OUTPUT_RAW:
        return OC_MAV_STREAM_SERVOS;
    case MAVLINK_MSG_ID_EXTENDED_SYS_STATE:
        return OC_MAV_STREAM_EXTENDED;
    case MAVLINK_MSG_ID_POSITION_TARGET_LOCAL_NED:
        return OC_MAV_STREAM_TARGET;
    default:
        return -1;
    }
}

static uint8_t request_message(oc_mav_state *s, float message_id)
{
    const int32_t k = stream_of(message_id);
    if (message_id == (float)MAVLINK_MSG_ID_AUTOPILOT_VERSION) {
        s->want_version = 1;
        return MAV_RESULT_ACCEPTED;
    }
    if (message_id == (float)MAVLINK_MSG_ID_HOME_POSITION) {
        if (!s->home_valid) return MAV_RESULT_DENIED; /* no home before the first arming */
        s->want_home = 1;
        return MAV_RESULT_ACCEPTED;
    }
    if (k < 0) return MAV_RESULT_DENIED;
    s->wait[k] = s->period[k] > 0 ? s->period[k] : 1; /* due at once */
    return MAV_RESULT_ACCEPTED;
}

static uint8_t message_interval(const oc_mav_params *p, oc_mav_state *s, float message_id, float interval_us)
{
    const int32_t k = stream_of(message_id);
    float ticks;
    if (k < 0 || !finite(interval_us)) return MAV_RESULT_DENIED;
    if (interval_us == 0.0f) {
        s->period[k] = p->period_ticks[k]; /* the default */
        return MAV_RESULT_ACCEPTED;
    }
    if (interval_us == -1.0f) {
        if (k == OC_MAV_STREAM_HEARTBEAT) return MAV_RESULT_DENIED; /* the link's liveness */
        s->period[k] = 0;
        return MAV_RESULT_ACCEPTED;
    }
    ticks = interval_us * 1e-6f * (float)p->tick_hz;
    if (!(interval_us > 0.0f) || ticks > 1e6f) return MAV_RESULT_DENIED;
    if (ticks < (float)p->min_period_ticks[k]) return MAV_RESULT_DENIED; /* more than the link carries */
    s->period[k] = (int32_t)(ticks + 0.5f);
    return MAV_RESULT_ACCEPTED;
}

static void command_long(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, const mavlink_message_t *m)
{
    mavlink_command_long_t c;
    uint8_t result;
    mavlink_msg_command_long_decode(m, &c);
    switch (c.command) {
    case MAV_CMD_COMPONENT_ARM_DISARM:
        result = arm_disarm(p, s, v, c.param1, c.param2);
        break;
    case MAV_CMD_NAV_TAKEOFF:
        result = takeoff(p, s, v, c.param7);
        break;
    case MAV_CMD_NAV_LAND:
        result = land(s, v);
        break;
    case MAV_CMD_REQUEST_MESSAGE:
        result = request_message(s, c.param1);
        break;
    case MAV_CMD_SET_MESSAGE_INTERVAL:
        result = message_interval(p, s, c.param1, c.param2);
        break;
    case MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
        s->want_version = 1;
        result = MAV_RESULT_ACCEPTED;
        break;
    default:
        result = MAV_RESULT_UNSUPPORTED;
        break;
    }
    if (result == MAV_RESULT_DENIED) ++s->rx_refused;
    ack(s, c.command, result, m);
}

/* ---- setpoints, fixes, parameters ----------------------------------------------------------------------------- */
/* SET_POSITION_TARGET_LOCAL_NED's type_mask: the position used, velocity, acceleration and yaw rate ignored; the
 * yaw used or ignored (then the reference keeps its heading). Anything else asks for what the position loop does
 * not take. */
#define MASK_IGNORED                                                                                                   \
    (POSITION_TARGET_TYPEMASK_VX_IGNORE | POSITION_TARGET_TYPEMASK_VY_IGNORE | POSITION_TARGET_TYPEMASK_VZ_IGNORE |    \
     POSITION_TARGET_TYPEMASK_AX_IGNORE | POSITION_TARGET_TYPEMASK_AY_IGNORE | POSITION_TARGET_TYPEMASK_AZ_IGNORE |    \
     POSITION_TARGET_TYPEMASK_YAW_RATE_IGNORE)

static int32_t setpoint(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, const mavlink_message_t *m)
{
    mavlink_set_position_target_local_ned_t t;
    const uint16_t yaw_ignored = POSITION_TARGET_TYPEMASK_YAW_IGNORE;
    mavlink_msg_set_position_target_local_ned_decode(m, &t);
    if (!for_us(p, t.target_system)) return OC_MAV_RX_IGNORED;
    if (t.coordinate_frame != MAV_FRAME_LOCAL_NED || (t.type_mask & (uint16_t)~yaw_ignored) != MASK_IGNORED) {
        event(s, OC_MAV_EV_SETPOINT_REFUSED, t.type_mask);
        return OC_MAV_RX_REFUSED;
    }
    if (!in_range(t.x, p->position_max_m) || !in_range(t.y, p->position_max_m) || !in_range(t.z, p->position_max_m) ||
        (!(t.type_mask & yaw_ignored) && !in_range(t.yaw, 7.0f))) {
        event(s, OC_MAV_EV_SETPOINT_REFUSED, -1);
        return OC_MAV_RX_REFUSED;
    }
    v->ref->p_N[0] = (oc_real)t.x;
    v->ref->p_N[1] = (oc_real)t.y;
    v->ref->p_N[2] = (oc_real)t.z;
    if (!(t.type_mask & yaw_ignored)) v->ref->yaw_rad = (oc_real)t.yaw;
    s->landing = 0;
    return MAVLINK_MSG_ID_SET_POSITION_TARGET_LOCAL_NED;
}

/* A position fix (motion capture): its velocity from VISION_SPEED_ESTIMATE when one came within the fix timeout,
 * else from the difference with the previous fix over their own time stamps. */
static int32_t fix(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, uint64_t usec, float x, float y,
                   float z, int32_t id)
{
    const float lim = p->position_max_m;
    const float pos[3] = {x, y, z};
    int k;
    if (!in_range(x, lim) || !in_range(y, lim) || !in_range(z, lim)) return OC_MAV_RX_REFUSED;
    if (s->speed_tick < 0 || (oc_real)(s->tick - s->speed_tick) / (oc_real)p->tick_hz > p->fix_timeout_s) {
        const oc_real dt = (oc_real)(int32_t)(usec - s->fix_usec) * (oc_real)1e-6f;
        const int fresh = s->fix_tick >= 0 && usec > s->fix_usec && dt > (oc_real)0.0f && dt <= p->fix_timeout_s;
        for (k = 0; k < 3; ++k) v->sensors->v_N[k] = fresh ? ((oc_real)pos[k] - s->fix_p_N[k]) / dt : (oc_real)0.0f;
    }
    for (k = 0; k < 3; ++k) v->sensors->p_N[k] = s->fix_p_N[k] = (oc_real)pos[k];
    s->fix_usec = usec;
    s->fix_tick = s->tick;
    return id;
}

static int32_t speed(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, const mavlink_message_t *m)
{
    mavlink_vision_speed_estimate_t e;
    mavlink_msg_vision_speed_estimate_decode(m, &e);
    if (!in_range(e.x, SPEED_MAX) || !in_range(e.y, SPEED_MAX) || !in_range(e.z, SPEED_MAX)) return OC_MAV_RX_REFUSED;
    (void)p;
    v->sensors->v_N[0] = (oc_real)e.x;
    v->sensors->v_N[1] = (oc_real)e.y;
    v->sensors->v_N[2] = (oc_real)e.z;
    s->speed_tick = s->tick;
    return MAVLINK_MSG_ID_VISION_SPEED_ESTIMATE;
}

static int32_t param_set(oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, const mavlink_message_t *m)
{
    mavlink_param_set_t ps;
    const oc_mav_param *d;
    int32_t i;
    mavlink_msg_param_set_decode(m, &ps);
    if (!for_us(p, ps.target_system)) return OC_MAV_RX_IGNORED;
    i = param_index(ps.param_id);
    if (i < 0) return OC_MAV_RX_REFUSED; /* no answer: the ground station's time-out says it is unknown */
    d = &PARAMS[i];
    s->param_want |= (uint32_t)1 << i; /* the answer carries the value the vehicle has, changed or not */
    if (!finite(ps.param_value) || ps.param_value < d->min || ps.param_value > d->max ||
        (d->is_int && ps.param_value != 0.0f && ps.param_value != 1.0f) || ps.param_type != MAV_PARAM_TYPE_REAL32) {
        event(s, OC_MAV_EV_PARAM_REFUSED, i);
        return OC_MAV_RX_REFUSED;
    }
    {
        /* the field's old bytes, put back if the flight code's cache does not initialise with the new value */
        void *field = param_field(d, p, v->params);
        const size_t size = d->is_int ? sizeof(int) : sizeof(oc_real);
        unsigned char old[sizeof(oc_real) > sizeof(int) ? sizeof(oc_real) : sizeof(int)];
        memcpy(old, field, size);
        if (d->is_int) *(int *)field = ps.param_value != 0.0f;
        else *(oc_real *)field = (oc_real)ps.param_value;
        if (!d->link && oc_flight_init(v->params, v->cache) != 0) {
            memcpy(field, old, size);
            oc_flight_init(v->params, v->cache);
            event(s, OC_MAV_EV_PARAM_REFUSED, i);
            return OC_MAV_RX_REFUSED;
        }
    }
    return MAVLINK_MSG_ID_PARAM_SET;
}

static int32_t param_read(const oc_mav_params *p, oc_mav_state *s, const mavlink_message_t *m)
{
    mavlink_param_request_read_t r;
    int32_t i;
    mavlink_msg_param_request_read_decode(m, &r);
    if (!for_us(p, r.target_system)) return OC_MAV_RX_IGNORED;
    i = r.param_index >= 0 ? r.param_index : param_index(r.param_id);
    if (i < 0 || i >= N_PARAMS) return OC_MAV_RX_REFUSED;
    s->param_want |= (uint32_t)1 << i;
    return MAVLINK_MSG_ID_PARAM_REQUEST_READ;
}

static int32_t dispatch(oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, const mavlink_message_t *m)
{
    switch (m->msgid) {
    case MAVLINK_MSG_ID_HEARTBEAT:
        if (mavlink_msg_heartbeat_get_type(m) != MAV_TYPE_GCS) return OC_MAV_RX_IGNORED;
        s->gcs_tick = s->tick;
        return MAVLINK_MSG_ID_HEARTBEAT;
    case MAVLINK_MSG_ID_COMMAND_LONG:
        if (!for_us(p, mavlink_msg_command_long_get_target_system(m))) return OC_MAV_RX_IGNORED;
        command_long(p, s, v, m);
        return MAVLINK_MSG_ID_COMMAND_LONG;
    case MAVLINK_MSG_ID_COMMAND_INT:
        if (!for_us(p, mavlink_msg_command_int_get_target_system(m))) return OC_MAV_RX_IGNORED;
        ack(s, mavlink_msg_command_int_get_command(m), MAV_RESULT_UNSUPPORTED, m);
        return MAVLINK_MSG_ID_COMMAND_INT;
    case MAVLINK_MSG_ID_SET_POSITION_TARGET_LOCAL_NED:
        return setpoint(p, s, v, m);
    case MAVLINK_MSG_ID_ATT_POS_MOCAP: {
        mavlink_att_pos_mocap_t f;
        mavlink_msg_att_pos_mocap_decode(m, &f);
        return fix(p, s, v, f.time_usec, f.x, f.y, f.z, MAVLINK_MSG_ID_ATT_POS_MOCAP);
    }
    case MAVLINK_MSG_ID_VISION_POSITION_ESTIMATE: {
        mavlink_vision_position_estimate_t f;
        mavlink_msg_vision_position_estimate_decode(m, &f);
        return fix(p, s, v, f.usec, f.x, f.y, f.z, MAVLINK_MSG_ID_VISION_POSITION_ESTIMATE);
    }
    case MAVLINK_MSG_ID_VISION_SPEED_ESTIMATE:
        return speed(p, s, v, m);
    case MAVLINK_MSG_ID_PARAM_REQUEST_LIST:
        if (!for_us(p, mavlink_msg_param_request_list_get_target_system(m))) return OC_MAV_RX_IGNORED;
        s->param_next = 0;
        return MAVLINK_MSG_ID_PARAM_REQUEST_LIST;
    case MAVLINK_MSG_ID_PARAM_REQUEST_READ:
        return param_read(p, s, m);
    case MAVLINK_MSG_ID_PARAM_SET:
        return param_set(p, s, v, m);
    default:
        return OC_MAV_RX_IGNORED;
    }
}

int32_t oc_mav_receive(oc_mav_params *p, oc_mav_state *s, uint8_t byte, const oc_mav_vehicle *v)
{
    mavlink_message_t msg;
    mavlink_status_t status;
    int32_t r;
    const uint8_t got = mavlink_frame_char_buffer(&s->rx, &s->rx_status, byte, &msg, &status);
    if (got == MAVLINK_FRAMING_INCOMPLETE) return OC_MAV_RX_NONE;
    if (got != MAVLINK_FRAMING_OK) {
        ++s->rx_bad;
        return OC_MAV_RX_BAD;
    }
    /* a frame of a message the vehicle does not know has no CRC_EXTRA to check: it is not trusted */
    if (!mavlink_get_msg_entry(msg.msgid)) {
        ++s->rx_bad;
        return OC_MAV_RX_BAD;
    }
    ++s->rx_frames;
    r = dispatch(p, s, v, &msg);
    if (r == OC_MAV_RX_REFUSED) ++s->rx_refused;
    if (r == OC_MAV_RX_IGNORED) ++s->rx_ignored;
    return r;
}

/* ---- after each tick ------------------------------------------------------------------------------------------ */
void oc_mav_tick(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v)
{
    const oc_flight_state *fs = v->state;
    const int32_t state = fs->sv.state;
    int k;
    ++s->tick;
    for (k = 0; k < OC_MAV_STREAMS; ++k)
        if (s->wait[k] < 0x7FFFFFF) ++s->wait[k];
    if (state != s->last_state) {
        if (state == OC_STATE_ARMED) {
            event(s, OC_MAV_EV_ARMED, 0);
            for (k = 0; k < 3; ++k) s->home_N[k] = v->sensors->p_N[k];
            s->home_valid = 1;
        } else if (state == OC_STATE_FAILSAFE) {
            event(s, OC_MAV_EV_FAILSAFE, fs->sv.cause);
        } else {
            /* disarmed: on command, or by the landing detector (it was airborne, nothing asked) */
            event(s, v->sensors->arm_command == OC_DISARM_REQUEST ? OC_MAV_EV_DISARMED : OC_MAV_EV_LANDED, 0);
            s->landing = 0;
        }
        s->last_state = state;
        s->wait[OC_MAV_STREAM_HEARTBEAT] = 0x7FFFFFF; /* a change of state is told at once */
    }
    /* the land command: the reference goes down at the failsafe's rate until it is landed_depth below the ground
     * the vehicle took off from, where the landing detector sees a vehicle asked down that does not move */
    if (s->landing && state == OC_STATE_ARMED) {
        const oc_real floor = s->home_N[2] + (oc_real)2.0f * v->params->sv.landed_depth_m;
        const oc_real z = v->ref->p_N[2] + v->params->sv.descent_rate_m_s * v->params->dt_s;
        v->ref->p_N[2] = z < floor ? z : floor;
    }
    if (!s->fix_lost && s->fix_tick >= 0 && fix_age_s(p, s) > p->fix_timeout_s) {
        s->fix_lost = 1;
        event(s, OC_MAV_EV_FIX_LOST, 0);
    } else if (s->fix_lost && fix_age_s(p, s) <= p->fix_timeout_s) {
        s->fix_lost = 0;
    }
    if (s->gcs_tick >= 0) {
        const int lost = (oc_real)(s->tick - s->gcs_tick) / (oc_real)p->tick_hz > p->gcs_timeout_s;
        if (lost && !s->gcs_lost) {
            /* the link's failsafe: a vehicle in the air lands where it is (on the fix, which still comes: motion
             * capture relayed by another computer, or the ground station's fixes without its heartbeat) */
            event(s, OC_MAV_EV_GCS_LOST, 0);
            if (state == OC_STATE_ARMED && !s->landing) {
                land(s, v);
                s->link_failsafe = 1;
            }
        }
        s->gcs_lost = lost;
    }
    if (state != OC_STATE_ARMED) s->link_failsafe = 0;
}

/* ---- the next frame ------------------------------------------------------------------------------------------ */
static uint8_t mav_state(const oc_flight_state *fs, const oc_mav_state *s)
{
    switch (fs->sv.state) {
    case OC_STATE_ARMED:
        return s->link_failsafe ? MAV_STATE_CRITICAL : MAV_STATE_ACTIVE;
    case OC_STATE_FAILSAFE:
        /* the IMU failed: the descent is open loop, the vehicle is in danger; other causes are the link's */
        return fs->sv.cause >= OC_CAUSE_IMU_READ && fs->sv.cause <= OC_CAUSE_IMU_STUCK ? MAV_STATE_EMERGENCY
                                                                                       : MAV_STATE_CRITICAL;
    default:
        return fs->est.initialised ? MAV_STATE_STANDBY : MAV_STATE_CALIBRATING;
    }
}

static uint32_t time_boot_ms(const oc_mav_params *p, const oc_mav_state *s)
{
    return (uint32_t)((int64_t)s->tick * MS_PER_S / p->tick_hz);
}

/* A C string's end, at most n characters on. */
static char *put_text(char *at, const char *end, const char *text)
{
    while (*text && at < end) *at++ = *text++;
    return at;
}

static char *put_int(char *at, const char *end, int32_t x)
{
    char digits[11];
    int n = 0;
    uint32_t u = x < 0 ? (uint32_t)(-(int64_t)x) : (uint32_t)x;
    if (x < 0 && at < end) *at++ = '-';
    do {
        digits[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u && n < (int)sizeof digits);
    while (n && at < end) *at++ = digits[--n];
    return at;
}

static const char *cause_text(int32_t cause)
{
    switch (cause) {
    case OC_CAUSE_IMU_READ:
        return "IMU read failure";
    case OC_CAUSE_IMU_RANGE:
        return "IMU sample out of range";
    case OC_CAUSE_IMU_STUCK:
        return "IMU samples stuck";
    default:
        return "unknown cause";
    }
}

static const char *refusal_text(int32_t why)
{
    switch (why) {
    case OC_ARM_REFUSED_TILT:
        return "not level";
    case OC_ARM_REFUSED_RATE:
        return "turning";
    case OC_ARM_REFUSED_THROTTLE:
        return "throttle not low";
    case OC_MAV_ARM_REFUSED_FAILSAFE:
        return "in failsafe";
    case OC_MAV_ARM_REFUSED_ALIGNING:
        return "attitude estimator aligning";
    case OC_MAV_ARM_REFUSED_IMU:
        return "IMU sample bad";
    default:
        return "no position fix";
    }
}

/* STATUSTEXT of one event: its severity and words. */
static uint8_t event_text(uint8_t code, int32_t value, char text[50])
{
    char *at = text;
    const char *end = text + 50;
    uint8_t severity = MAV_SEVERITY_INFO;
    memset(text, 0, 50);
    switch (code) {
    case OC_MAV_EV_ARMED:
        at = put_text(at, end, "Armed");
        break;
    case OC_MAV_EV_DISARMED:
        at = put_text(at, end, "Disarmed");
        break;
    case OC_MAV_EV_LANDED:
        at = put_text(at, end, "Landed: disarmed");
        break;
    case OC_MAV_EV_FAILSAFE:
        severity = MAV_SEVERITY_CRITICAL;
        at = put_text(at, end, "Failsafe: ");
        at = put_text(at, end, cause_text(value));
        at = put_text(at, end, "; descending");
        break;
    case OC_MAV_EV_ARM_REFUSED:
        severity = MAV_SEVERITY_WARNING;
        at = put_text(at, end, "Arming refused: ");
        at = put_text(at, end, refusal_text(value));
        break;
    case OC_MAV_EV_DISARM_REFUSED:
        severity = MAV_SEVERITY_WARNING;
        at = put_text(at, end, "Disarm refused in flight: land, or force (21196)");
        break;
    case OC_MAV_EV_EMERGENCY_STOP:
        severity = MAV_SEVERITY_EMERGENCY;
        at = put_text(at, end, "Emergency stop: motors off");
        break;
    case OC_MAV_EV_TAKEOFF:
        at = put_text(at, end, "Takeoff to ");
        at = put_int(at, end, value);
        at = put_text(at, end, " cm");
        break;
    case OC_MAV_EV_LANDING:
        at = put_text(at, end, "Landing");
        break;
    case OC_MAV_EV_SETPOINT_REFUSED:
        severity = MAV_SEVERITY_WARNING;
        at = put_text(at, end, value < 0 ? "Setpoint refused: value out of range" : "Setpoint refused: type_mask ");
        if (value >= 0) at = put_int(at, end, value);
        break;
    case OC_MAV_EV_PARAM_REFUSED: {
        const oc_mav_param *d = oc_mav_param_at(value);
        severity = MAV_SEVERITY_WARNING;
        at = put_text(at, end, "PARAM_SET refused: ");
        at = put_text(at, end, d ? d->name : "?");
        if (d) {
            at = put_text(at, end, d->is_int ? " is 0 or 1" : " outside its range");
        }
        break;
    }
    case OC_MAV_EV_FIX_LOST:
        severity = MAV_SEVERITY_CRITICAL;
        at = put_text(at, end, "Position fix lost");
        break;
    case OC_MAV_EV_GCS_LOST:
        severity = MAV_SEVERITY_CRITICAL;
        at = put_text(at, end, "Ground station lost: landing if in the air");
        break;
    default:
        severity = MAV_SEVERITY_WARNING;
        at = put_text(at, end, "Command refused: ");
        at = put_int(at, end, value);
        break;
    }
    (void)at;
    return severity;
}

static void pack_statustext(const oc_mav_params *p, oc_mav_state *s, mavlink_message_t *m)
{
    char text[50];
    const uint8_t severity = event_text(s->event_code[0], s->event_value[0], text);
    int k;
    mavlink_msg_statustext_pack_status(p->system_id, p->component_id, &s->tx_status, m, severity, text, 0, 0);
    --s->events;
    for (k = 0; k < s->events; ++k) {
        s->event_code[k] = s->event_code[k + 1];
        s->event_value[k] = s->event_value[k + 1];
    }
}

static void pack_ack(const oc_mav_params *p, oc_mav_state *s, mavlink_message_t *m)
{
    int k;
    mavlink_msg_command_ack_pack_status(p->system_id, p->component_id, &s->tx_status, m, s->ack_command[0],
                                        s->ack_result[0], 0, 0, s->ack_system[0], s->ack_component[0]);
    --s->acks;
    for (k = 0; k < s->acks; ++k) {
        s->ack_command[k] = s->ack_command[k + 1];
        s->ack_result[k] = s->ack_result[k + 1];
        s->ack_system[k] = s->ack_system[k + 1];
        s->ack_component[k] = s->ack_component[k + 1];
    }
}

static void pack_param(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, int32_t i,
                       mavlink_message_t *m)
{
    char id[16];
    memcpy(id, PARAMS[i].name, sizeof id); /* 16 characters are not terminated, as the message defines */
    mavlink_msg_param_value_pack_status(p->system_id, p->component_id, &s->tx_status, m, id,
                                        oc_mav_param_get(p, v->params, i), MAV_PARAM_TYPE_REAL32, (uint16_t)N_PARAMS,
                                        (uint16_t)i);
}

static void pack_heartbeat(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, mavlink_message_t *m)
{
    const int32_t state = v->state->sv.state;
    uint8_t mode = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | MAV_MODE_FLAG_GUIDED_ENABLED | MAV_MODE_FLAG_STABILIZE_ENABLED;
    if (state != OC_STATE_DISARMED) mode |= MAV_MODE_FLAG_SAFETY_ARMED;
    /* custom_mode: 0 M1 (fans fixed), 1 M2 (fans tilting) */
    mavlink_msg_heartbeat_pack_status(p->system_id, p->component_id, &s->tx_status, m, VEHICLE_TYPE,
                                      MAV_AUTOPILOT_GENERIC, mode, (uint32_t)v->params->fc.mode,
                                      mav_state(v->state, s));
}

static void pack_sys_status(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, mavlink_message_t *m)
{
    const uint32_t present = MAV_SYS_STATUS_SENSOR_3D_GYRO | MAV_SYS_STATUS_SENSOR_3D_ACCEL |
                             MAV_SYS_STATUS_SENSOR_3D_MAG | MAV_SYS_STATUS_SENSOR_VISION_POSITION |
                             MAV_SYS_STATUS_SENSOR_MOTOR_OUTPUTS | MAV_SYS_STATUS_SENSOR_BATTERY;
    const int32_t cause = v->state->sv.cause;
    const int imu_ok = !v->state->tasks_bad && !(cause >= OC_CAUSE_IMU_READ && cause <= OC_CAUSE_IMU_STUCK);
    uint32_t health = MAV_SYS_STATUS_SENSOR_MOTOR_OUTPUTS | MAV_SYS_STATUS_SENSOR_BATTERY;
    const uint32_t all = s->rx_frames + s->rx_bad;
    const uint16_t drop = (uint16_t)(all ? (uint32_t)((uint64_t)s->rx_bad * 10000u / all) : 0u);
    if (imu_ok) health |= MAV_SYS_STATUS_SENSOR_3D_GYRO | MAV_SYS_STATUS_SENSOR_3D_ACCEL;
    if (v->sensors->heading_valid) health |= MAV_SYS_STATUS_SENSOR_3D_MAG;
    if (s->fix_tick >= 0 && !s->fix_lost) health |= MAV_SYS_STATUS_SENSOR_VISION_POSITION;
    mavlink_msg_sys_status_pack_status(
        p->system_id, p->component_id, &s->tx_status, m, present, present, health, v->load_permille,
        (uint16_t)(v->sensors->battery_v * (oc_real)MS_PER_S + (oc_real)0.5f), -1, -1, drop,
        (uint16_t)(s->rx_bad > 0xFFFF ? 0xFFFF : s->rx_bad),
        (uint16_t)(v->state->sv.overruns > 0xFFFF ? 0xFFFF : v->state->sv.overruns), 0, 0, 0, 0, 0, 0);
}

static void pack_attitude(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, mavlink_message_t *m)
{
    const oc_real *q = v->state->est.q, *w = v->state->meas.omega_B;
    const float no_offset[4] = {0.0f, 0.0f, 0.0f, 0.0f}; /* the field unsupported (MAVLink: zeros; 16 bytes saved) */
    mavlink_msg_attitude_quaternion_pack_status(p->system_id, p->component_id, &s->tx_status, m, time_boot_ms(p, s),
                                                (float)q[0], (float)q[1], (float)q[2], (float)q[3], (float)w[0],
                                                (float)w[1], (float)w[2], no_offset);
}

static void pack_euler(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, mavlink_message_t *m)
{
    /* the estimator's own conversion, on a copy (it keeps the yaw it computes in its state) */
    oc_est_state est = v->state->est;
    oc_real e[3], tilt_cos;
    const oc_real *w = v->state->meas.omega_B;
    oc_est_euler(&est, e, &tilt_cos);
    mavlink_msg_attitude_pack_status(p->system_id, p->component_id, &s->tx_status, m, time_boot_ms(p, s), (float)e[0],
                                     (float)e[1], (float)e[2], (float)w[0], (float)w[1], (float)w[2]);
}

static void pack_position(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, mavlink_message_t *m)
{
    const oc_real *x = v->sensors->p_N, *u = v->sensors->v_N;
    mavlink_msg_local_position_ned_pack_status(p->system_id, p->component_id, &s->tx_status, m, time_boot_ms(p, s),
                                               (float)x[0], (float)x[1], (float)x[2], (float)u[0], (float)u[1],
                                               (float)u[2]);
}

static void pack_servos(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, mavlink_message_t *m)
{
    const uint16_t *e = v->out->pwm_us, *f = v->out->servo_us;
    mavlink_msg_servo_output_raw_pack_status(p->system_id, p->component_id, &s->tx_status, m, (uint32_t)v->time_usec, 0,
                                             e[0], e[1], e[2], e[3], e[4], f[0], f[1], f[2], 0, 0, 0, 0, 0, 0, 0, 0);
}

static void pack_extended(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, mavlink_message_t *m)
{
    const oc_flight_state *fs = v->state;
    uint8_t landed = MAV_LANDED_STATE_ON_GROUND;
    if (fs->sv.state != OC_STATE_DISARMED && fs->sv.airborne)
        landed = s->landing || fs->sv.state == OC_STATE_FAILSAFE ? MAV_LANDED_STATE_LANDING : MAV_LANDED_STATE_IN_AIR;
    else if (fs->sv.state == OC_STATE_ARMED && v->ref->p_N[2] < v->sensors->p_N[2]) landed = MAV_LANDED_STATE_TAKEOFF;
    mavlink_msg_extended_sys_state_pack_status(p->system_id, p->component_id, &s->tx_status, m,
                                               MAV_VTOL_STATE_UNDEFINED, landed);
}

static void pack_target(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, mavlink_message_t *m)
{
    const oc_real *r = v->ref->p_N;
    mavlink_msg_position_target_local_ned_pack_status(
        p->system_id, p->component_id, &s->tx_status, m, time_boot_ms(p, s), MAV_FRAME_LOCAL_NED, MASK_IGNORED,
        (float)r[0], (float)r[1], (float)r[2], 0, 0, 0, 0, 0, 0, (float)v->ref->yaw_rad, 0);
}

static void pack_version(const oc_mav_params *p, oc_mav_state *s, mavlink_message_t *m)
{
    const uint64_t caps = MAV_PROTOCOL_CAPABILITY_PARAM_FLOAT | MAV_PROTOCOL_CAPABILITY_COMMAND_INT |
                          MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_LOCAL_NED | MAV_PROTOCOL_CAPABILITY_MAVLINK2;
    const uint8_t none[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const uint8_t uid2[18] = {0};
    mavlink_msg_autopilot_version_pack_status(p->system_id, p->component_id, &s->tx_status, m, caps, 0, 0, 0, 0, none,
                                              none, none, 0, 0, 0, uid2);
}

static void pack_home(const oc_mav_params *p, oc_mav_state *s, mavlink_message_t *m)
{
    const float q[4] = {1.0f, 0.0f, 0.0f, 0.0f};
    mavlink_msg_home_position_pack_status(p->system_id, p->component_id, &s->tx_status, m, 0, 0, 0, (float)s->home_N[0],
                                          (float)s->home_N[1], (float)s->home_N[2], q, 0, 0, 0, 0);
}

typedef void (*stream_pack)(const oc_mav_params *, oc_mav_state *, const oc_mav_vehicle *, mavlink_message_t *);

int32_t oc_mav_transmit(const oc_mav_params *p, oc_mav_state *s, const oc_mav_vehicle *v, uint8_t buf[OC_MAV_FRAME_MAX])
{
    /* in the order they are sent when several are due: answers first, then what a ground station shows */
    static const stream_pack streams[OC_MAV_STREAMS] = {pack_heartbeat, pack_sys_status, pack_attitude, pack_position,
                                                        pack_servos,    pack_extended,   pack_target,   pack_euler};
    mavlink_message_t m;
    int k;
    if (s->acks) pack_ack(p, s, &m);
    else if (s->events) pack_statustext(p, s, &m);
    else if (s->param_want) {
        int32_t i = 0;
        while (!(s->param_want & ((uint32_t)1 << i))) ++i;
        pack_param(p, s, v, i, &m);
        s->param_want &= ~((uint32_t)1 << i);
    } else if (s->want_version) {
        pack_version(p, s, &m);
        s->want_version = 0;
    } else if (s->want_home) {
        pack_home(p, s, &m);
        s->want_home = 0;
    } else {
        for (k = 0; k < OC_MAV_STREAMS; ++k)
            if (s->period[k] > 0 && s->wait[k] >= s->period[k]) break;
        if (k < OC_MAV_STREAMS) {
            streams[k](p, s, v, &m);
            s->wait[k] = 0;
        } else if (s->param_next >= 0) {
            pack_param(p, s, v, s->param_next, &m);
            if (++s->param_next >= N_PARAMS) s->param_next = -1;
        } else {
            return 0;
        }
    }
    ++s->tx_frames;
    return (int32_t)mavlink_msg_to_send_buffer(buf, &m);
}

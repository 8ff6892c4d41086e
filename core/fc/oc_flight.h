/*
 * The whole control step as the vehicle runs it, one call per attitude-loop tick:
 *   supervisor (the IMU sample's plausibility, arming, oc_supervisor.h)  ->  estimator update (gyro,
 *   accelerometer, heading)  ->  position loop every position_every ticks (position and velocity
 *   measurements, reference)  ->  attitude law  ->  allocation  ->  motor commands;
 *   disarmed: the stop pulse; failsafe: no torque, a controlled descent, disarmed on touchdown.
 * The simulator calls the same function in its IMU mode, and the firmware images call it from their
 * fixed-rate loops (firmware/).
 */
#ifndef OC_FLIGHT_H
#define OC_FLIGHT_H

#include <stdint.h>
#include "oc_estimator.h"
#include "oc_fc.h"
#include "oc_motor.h"
#include "oc_supervisor.h"

typedef struct {
    oc_fc_params fc;
    oc_est_params est;
    oc_motor_params motor;
    oc_supervisor_params sv;
    oc_real dt_s;           /* attitude-loop period */
    int32_t position_every; /* attitude ticks per position-loop update */
} oc_flight_params;

typedef struct {
    oc_fc_cache fc;
} oc_flight_cache;

/* The frame task's stages (oc_flight_state.frame_stage): none under way, then what runs at the next task tick. */
#define OC_FRAME_IDLE 0
#define OC_FRAME_REDUCE 1
#define OC_FRAME_DIRECTIONS 2
#define OC_FRAME_COMMIT 3

typedef struct {
    oc_fc_state fc;
    oc_est_state est;
    oc_fc_measurement meas;
    uint16_t servo_us[3]; /* the tilt servos' pulses */
    int32_t tick;
    int32_t correction_wait;  /* ticks since the estimator's last correction */
    int32_t frame_wait;       /* M2: ticks since the last frame task began */
    int32_t frame_stage;      /* the frame task's next stage (OC_FRAME_*) */
    oc_tilt_frame_work frame; /* what its stages hand on */
    oc_real correction_dt_s;  /* the time they cover (overruns included) */
    oc_real us_per_speed[5];  /* the battery's factors of the motor commands (oc_motor_us_per_speed; a task) */
    int32_t tasks, tasks_bad; /* the last control step left time for the tasks; its IMU sample was bad */
    oc_supervisor_state sv;
} oc_flight_state;

typedef struct {
    oc_real gyro_B[3];  /* rad/s */
    oc_real accel_B[3]; /* specific force, m/s^2 */
    oc_real heading_rad;
    int32_t heading_valid;
    oc_real p_N[3]; /* position and velocity (motion capture, GPS) */
    oc_real v_N[3];
    oc_real battery_v;
    int32_t periods;     /* attitude periods since the previous step: 1, or more after an overrun (the
                            estimator then integrates the gyro over all of them) */
    int32_t imu_valid;   /* 1: the board read gyro and accelerometer; 0: the read failed */
    int32_t arm_command; /* OC_ARM_NONE, OC_ARM_REQUEST, OC_DISARM_REQUEST (from the pilot or the link) */
    oc_real throttle;    /* the pilot's throttle, 0..1 (arming needs it low; autonomous boards give 0) */
} oc_flight_sensors;

typedef struct {
    uint16_t pwm_us[5];   /* ESC pulses */
    uint16_t servo_us[3]; /* tilt servo pulses */
    oc_real rotor_speed_rad_s[5];
    oc_real fan_angle_rad[3];
    int32_t saturation;
    int32_t flight_state; /* OC_STATE_* after this step */
    int32_t cause;        /* OC_CAUSE_* of the last failsafe */
} oc_flight_output;

int oc_flight_init(const oc_flight_params *p, oc_flight_cache *c);
/* Before a flight: disarmed (the board at power-up), or armed (armed = 1: a simulation that starts in the air, and
 * the replay of one). */
void oc_flight_reset(const oc_flight_params *p, oc_flight_state *s, int armed);
/* One tick: oc_flight_control, which computes the commands, then oc_flight_tasks, which runs what can wait for a
 * tick with time once the commands are out (M2's fan angles once a servo frame, the estimator's correction, the
 * reference heading's sine and cosine).
 * A board writes the commands between the two; the simulator and the benches call oc_flight_step. */
void oc_flight_step(const oc_flight_params *p, const oc_flight_cache *c, oc_flight_state *s,
                    const oc_flight_sensors *in, const oc_fc_reference *ref, oc_flight_output *out);
void oc_flight_control(const oc_flight_params *p, const oc_flight_cache *c, oc_flight_state *s,
                       const oc_flight_sensors *in, const oc_fc_reference *ref, oc_flight_output *out);
/* The tasks after the commands of the control step before it, with the same sensors and reference. */
void oc_flight_tasks(const oc_flight_params *p, const oc_flight_cache *c, oc_flight_state *s,
                     const oc_flight_sensors *in, const oc_fc_reference *ref);

#endif

/*
 * The closed-loop simulator: the plant of core/model stepped by RK4 at dt, the flight control of core/fc
 * run every attitude_every (attitude loop and allocation) and position_every (position loop) physics steps
 * on measurements corrupted by white Gaussian noise from a seeded generator, as in the paper's section V.
 *
 * Runs go in blocks of up to OC_LANES vehicles flown in lockstep (oc_block): the plant of all of them is one
 * structure-of-arrays RK4 step (oc_lanes.h), the flight code and sensors run per vehicle. A single run is a
 * block with one lane in use; a batch is many blocks. Lanes never mix, so a run's bytes do not depend on
 * its lane, its block's other runs or the thread that flew the block.
 *
 * Order within a physics step k (t = k dt): position update if due, attitude update if due (both read the
 * state at t), then one RK4 step with the rotor commands held. Sample r (a log row when a log is kept, and
 * an input to the metrics always) is the state at t = r log_every dt, taken before the step.
 */
#ifndef OC_BLOCK_H
#define OC_BLOCK_H

#include <stdint.h>
#include "oc_actuators.h"
#include "oc_disturbance.h"
#include "oc_flight.h"
#include "oc_imu.h"
#include "oc_lanes.h"
#include "oc_power.h"
#include "oc_metrics.h"
#include "oc_state.h"
#include "oc_rng.h"
#include "oc_vehicle.h"
#include "oc_wind.h"
#include "oc_wrench.h"

/*
 * External control (Python controllers, stepping, Gymnasium): instead of the flight code's laws, an attitude tick
 * hands what the scenario's sensors give (oc_observation) to a controller and applies its commands through the
 * same actuator models. OC_CONTROL_CALLBACK calls cfg.controller at the tick; OC_CONTROL_COMMANDS takes the run's
 * st.command, set by the caller between calls of oc_block_advance, which then stops with the next tick's
 * observation taken (oc_block_sense), so that the caller sees it before it chooses the command.
 */
#define OC_CONTROL_FLIGHT_CODE 0
#define OC_CONTROL_CALLBACK 1
#define OC_CONTROL_COMMANDS 2
/* What st.command holds in OC_CONTROL_COMMANDS (and what a callback writes): */
#define OC_COMMAND_ROTORS 0   /* five rotor speeds (rad/s), three fan angles (rad) */
#define OC_COMMAND_CONTROLS 1 /* U1 (N), U2, U3 (N), U4 (N m) through the flight code's M1 allocation */
/* five ESC pulse widths, three servo pulse widths (us): a flight computer's outputs, through the ESC and servo
 * models (omnicopter.sitl: the APM2 image under simavr); M1 keeps the fans at the scenario's angle, as the flight
 * code's own M1 runs do */
#define OC_COMMAND_PULSES 2

/* What the sensors give at an attitude tick. Paper sensors: the noisy position fix, Euler angles and rates of
 * section V (q from those angles); IMU: the fix, the flight code's estimator (q, bias-corrected rates) and the raw
 * samples. OC_OBS_N doubles, in this order. */
typedef struct {
    double t_s;
    double p_N[3], v_N[3]; /* the latest position fix */
    double q_wxyz[4];
    double omega_B[3];
    double euler_rad[3];
    double gyro_B[3], accel_B[3], heading_rad; /* IMU mode: this tick's raw samples; paper: 0 */
    double battery_v;
} oc_observation;
#define OC_OBS_N 25

/* A controller: writes cmd (OC_COMMAND_*, 8 doubles); returns 0 to go on, anything else stops the run. */
typedef int (*oc_controller_fn)(void *user, const oc_observation *obs, double cmd[8]);

/* Reference rows (OC_REF_NCOL, oc_metrics.h): one per position update. */

/* Injected IMU faults (IMU mode): the flight code's supervisor should catch each. */
#define OC_IMU_FAULT_NONE 0
#define OC_IMU_FAULT_READ 1  /* the board's read fails (sensors.imu_valid = 0) */
#define OC_IMU_FAULT_STUCK 2 /* the samples freeze at their last values */
#define OC_IMU_FAULT_RANGE 3 /* the gyro's x axis reads beyond its full scale */

/* The turbulence's random stream: the run's seed with these bits flipped ("WIND"), through splitmix64 like the
 * noise, so that wind does not shift the sensor noise's draws. */
#define OC_WIND_STREAM 0x57494E44

/* Log columns. */
#define OC_LOG_T 0
#define OC_LOG_POS 1
#define OC_LOG_VEL 4
#define OC_LOG_EULER 7
#define OC_LOG_RATE 10
#define OC_LOG_REF_POS 13
#define OC_LOG_REF_VEL 16
#define OC_LOG_REF_YAW 19
#define OC_LOG_EULER_DES 20
#define OC_LOG_U 23
#define OC_LOG_U_ACHIEVED 27
#define OC_LOG_ROTOR 31
#define OC_LOG_ROTOR_CMD 36
#define OC_LOG_FAN 41
#define OC_LOG_SAT 44
#define OC_LOG_QUAT 45
#define OC_LOG_EULER_USED 49 /* the attitude the controller used: measured (paper) or estimated (IMU) */
#define OC_LOG_BATTERY_V 52
#define OC_LOG_PWM 53
#define OC_LOG_FAN_CMD 58       /* fan angles the flight code commanded (M1: the fixed angle) */
#define OC_LOG_SERVO 61         /* tilt servo pulses */
#define OC_LOG_F_LAT 64         /* M2: lateral body force asked of the fans (x, y) */
#define OC_LOG_LATERAL_SCALE 66 /* M2: the share of it the allocation gave */
#define OC_LOG_BATTERY_A 67
#define OC_LOG_WIND 68           /* air velocity at the vehicle, NED (m/s; 0 without wind) */
#define OC_LOG_AERO_F 71         /* aerodynamic force, body axes (N; 0 without wind) */
#define OC_LOG_FLIGHT_STATE 74   /* the supervisor's OC_STATE_* (the paper's sensors: always armed) */
#define OC_LOG_FAILSAFE_CAUSE 75 /* OC_CAUSE_* of the last failsafe */
#define OC_LOG_NCOL 76

/* Where the attitude loop's attitude comes from. */
#define OC_SENSORS_PAPER 0 /* true Euler angles and rates plus white noise (section V) */
#define OC_SENSORS_IMU 1   /* gyro + accelerometer + heading -> oc_estimator, as on the vehicle */
/* What drives the rotors. */
#define OC_ACTUATORS_LAG 0   /* speed commands, first-order motor lags */
#define OC_ACTUATORS_IDEAL 1 /* speed commands reached at once (the paper's simulations) */
#define OC_ACTUATORS_ESC 2   /* pulse widths -> ESC speed from battery voltage, then the lags */

typedef struct {
    double dt_s;
    long n_steps;
    int attitude_every;
    int position_every;
    int log_every;          /* physics steps per sample (log rows and metrics), >= 1 */
    double noise_std_pos_m; /* per sample, each axis */
    double noise_std_vel_m_s;
    double noise_std_att_rad;
    double noise_std_rate_rad_s;
    uint64_t seed;
    double fan_angle_cmd_rad[3];
    long disarm_step;                  /* from this step on the rotors are commanded to 0; < 0: never */
    int actuators;                     /* OC_ACTUATORS_* */
    int sensors;                       /* OC_SENSORS_* */
    const oc_disturbance *disturbance; /* NULL: none */
    const oc_wind_params *wind;        /* NULL: no wind and no aerodynamic drag (the paper's model) */
    int control;                       /* OC_CONTROL_* */
    int command_kind;                  /* OC_COMMAND_*: what an external controller gives */
    oc_controller_fn controller;       /* OC_CONTROL_CALLBACK */
    void *controller_user;
    const double *reference; /* n_reference rows of OC_REF_NCOL */
    long n_reference;
    double flipped_limit_s;  /* OC_FAIL_ATTITUDE: how long the vehicle may stay tilted 90 deg or more without turning
                                back (0: the default OC_FAIL_FLIPPED_S) */
    double stuck_limit_s;    /* OC_FAIL_STUCK: how long saturated or grounded and still (0: OC_FAIL_STUCK_S) */
    double position_limit_m; /* OC_FAIL_POSITION: the tracking error limit (0: max(OC_FAIL_POSITION_MIN_M,
                                OC_FAIL_POSITION_SCALE x the reference's extent)) */
    /* IMU mode: the flight code's supervisor (oc_supervisor.h) */
    int start_disarmed; /* 0: the flight code starts armed, in flight; 1: disarmed until arm_at_s */
    double arm_at_s;    /* start_disarmed: the arm command is sent from then until the vehicle arms */
    int imu_fault;      /* OC_IMU_FAULT_*: what the IMU does from imu_fault_at_s on */
    double imu_fault_at_s;
} oc_run_config;

typedef struct {
    long steps_done;
    long attitude_updates;
    long saturated_updates; /* attitude updates whose allocation saturated */
    int diverged;           /* 1 if a failure check stopped the run */
    int failure;            /* OC_FAIL_*: the first check that fired */
    double failure_t_s;     /* when */
    double failure_value;   /* the checked quantity then (see OC_FAIL_*) */
} oc_run_summary;

/*
 * Failure checks, evaluated per run at every sample (and the ground contact and the state's finiteness at every
 * step); the first that fires stops the run (docs/model.md "Failures"). They fire on divergence, not on a bad
 * moment: a vehicle upside down, saturated or far off while it turns back, brakes or closes in flies on.
 */
#define OC_FAIL_NONE 0
#define OC_FAIL_NON_FINITE 1 /* the state is not finite, or |z| >= 1e6 m; value: z (m) */
/* the tracking error beyond max(20 m, 5 x the reference's extent) for OC_FAIL_POSITION_S on end and at its worst since
 * it went beyond (the largest yet, growing the fastest yet: not braking), or beyond OC_FAIL_POSITION_FAR times that
 * limit; value: error (m) */
#define OC_FAIL_POSITION 2
/* tilted 90 deg or more (body z at or below the horizon) for flipped_limit_s on end (1 s by default), saturated or
 * not, and at the largest tilt since (within OC_FAIL_TILT_BACK_DEG: not turning back upright); value: tilt (deg) */
#define OC_FAIL_ATTITUDE 3
/* in ground contact moving down faster than 2 m/s (every step), or, at a sample of a run without wind, descending
 * so fast that even full thrust straight up would meet the ground at OC_FAIL_FALL_M_S or more; value: the downward
 * speed at contact (m/s), measured or that bound */
#define OC_FAIL_GROUND_STRIKE 4
/* 0.5 m or more off, and saturated (thrust or attitude) or on the ground while moving slower than OC_FAIL_STILL_M_S
 * relative to the reference and no closer to it than at the start for stuck_limit_s on end (2 s by default), or
 * saturated or on the ground most of the time whatever it does (the share of the samples, averaged exponentially
 * over OC_FAIL_STUCK_MEMORY x stuck_limit_s, at OC_FAIL_STUCK_SHARE or more: by default 9.2 s saturated on end);
 * value: error (m) */
#define OC_FAIL_STUCK 5
#define OC_FAIL_CONTROLLER 6 /* an external controller asked to stop (or failed); value: what it returned */
/* motor lags or ideal actuators (speed commands, which the pack's voltage does not limit): the pack cannot give the
 * power the rotors draw, near its full discharge (oc_power.h; with ESCs the rotors slow with its voltage instead);
 * value: the terminal voltage (V) */
#define OC_FAIL_BATTERY 7
#define OC_FAIL_POSITION_MIN_M 20.0
#define OC_FAIL_POSITION_SCALE 5.0
#define OC_FAIL_POSITION_S 1.0    /* how long beyond the limit before the error's trend is judged */
#define OC_FAIL_POSITION_FAR 10.0 /* beyond this many times the limit: at once */
#define OC_FAIL_STRIKE_M_S 2.0
/* the predicted contact speed that makes a strike certain: twice the strike speed, so that the gear's damping
 * (which acts from the first millimetre) cannot bring it under 2 m/s within the step of contact */
#define OC_FAIL_FALL_M_S 4.0
#define OC_FAIL_STUCK_S 2.0
#define OC_FAIL_STUCK_ERROR_M 0.5
#define OC_FAIL_STILL_M_S 1.0    /* stuck: slower than this relative to the reference */
#define OC_FAIL_STUCK_MEMORY 2.0 /* stuck: the share of samples saturated is averaged over this times stuck_s */
#define OC_FAIL_STUCK_SHARE 0.9  /* and may not reach this */
#define OC_FAIL_FLIPPED_S 1.0
#define OC_FAIL_TILT_BACK_DEG 1.0 /* attitude: turning back is more than this under the largest tilt */
#define OC_FAIL_CLOSER_M 0.01    /* position: turned back is this under the largest error; stuck: closer, the start's */
#define OC_FAIL_BRAKING_M_S 0.01 /* position: braking is the error growing this much slower than the fastest yet */

/* One attitude tick of the flight code in IMU mode: what it was given and what it commanded. */
typedef struct {
    oc_flight_sensors sensors;
    oc_fc_reference ref;
    oc_flight_output out;
} oc_flight_record;

/* Everything a run carries from one step to the next, so that it can be advanced in pieces. */
typedef struct {
    oc_rng rng;
    oc_fc_state fc;
    oc_fc_measurement meas;
    oc_fc_reference ref;
    oc_actuator_cmd cmd;
    oc_axes_cache axes; /* IMU mode: rotor axes for the scalar derivative (the lanes keep their own) */
    long k;             /* physics steps done */
    long ref_index;
    long ref_row; /* reference row in use */
    oc_run_summary summary;
    oc_metrics_acc metrics;
    oc_flight_state flight; /* IMU mode: estimator and the flight code's own state */
    oc_imu_state imu;
    double battery_v;      /* battery terminal voltage (the block's lanes integrate the charge) */
    double battery_a;      /* and its current */
    int battery_limited;   /* and whether the pack could not give the power the rotors drew (oc_power.h) */
    double fail_error_m;   /* OC_FAIL_POSITION's limit for this run */
    double fail_flipped_s; /* OC_FAIL_ATTITUDE's and OC_FAIL_STUCK's time limits for this run */
    double fail_stuck_s;
    double fail_up_m_s2;    /* OC_FAIL_GROUND_STRIKE: the most upward acceleration the vehicle can have */
    int fail_fall;          /* and whether a fall is judged by it (not with wind: its drag would add) */
    double saturated_share; /* saturated (thrust or attitude) or on the ground: the samples' share, averaged */
    long still_since;       /* the sample since which that and slower than OC_FAIL_STILL_M_S; -1: not */
    double still_error_m;   /* the tracking error then */
    long flipped_since;     /* the sample since which the vehicle is tilted 90 deg or more; -1: not */
    double flipped_cos;     /* the largest tilt since, as its cosine (R33) */
    long far_since;         /* the sample since which the tracking error is beyond fail_error_m; -1: not */
    double far_error_m;     /* the largest error since */
    double far_rate_m_s;    /* and the fastest rate of its growth since */
    uint16_t pwm_us[5];
    uint16_t servo_us[3];
    oc_real U_achieved[4];    /* E Omega^2 of the commanded speeds (reporting) */
    oc_flight_record *record; /* IMU mode: the first record_capacity ticks are kept here (NULL: none) */
    long record_capacity;
    long record_count;
    int final_sampled; /* the sample at t = n_steps dt has been taken */
    oc_rng wind_rng;   /* the turbulence's own stream (seeded from seed): wind does not shift the sensor noise */
    oc_wind_state wind;
    double wind_N[3];   /* the wind over the current step */
    double aero_f_B[3]; /* the drag at the last sample (reporting) */
    oc_observation obs; /* external control: the last tick's observation */
    double command[8];  /* OC_CONTROL_COMMANDS: what the next ticks apply */
    long sensed_step;   /* the step whose observation obs holds (-1: none) */
    long k0;            /* the block's step at which this run started (a lane reset mid-flight: oc_block_reset_lane) */
    int rotation_law;   /* the flight code's law works on the rotation (its Euler angles are the log's, from R) */
    int armed_once;     /* start_disarmed: the vehicle has armed (the arm command stops) */
    int flight_state;   /* OC_STATE_* and OC_CAUSE_* of the last flight step (the paper's sensors: armed) */
    int failsafe_cause;
    oc_flight_sensors stuck; /* OC_IMU_FAULT_STUCK: the samples it froze at */
} oc_run_state;

/* A block of runs flown together. Lanes [0, n_lanes) are runs; the rest repeat lane 0 (never reported). */
typedef struct {
    int n_lanes;
    oc_run_config cfg[OC_LANES];
    oc_disturbance disturbance[OC_LANES]; /* each run's own copy (batches shift its phases) */
    oc_wind_params wind[OC_LANES];        /* and of its wind (batches scale it) */
    const oc_vehicle_params *vp[OC_LANES];
    const oc_vehicle_cache *vc[OC_LANES];
    const oc_flight_params *fp[OC_LANES];
    const oc_flight_cache *fcache[OC_LANES];
    oc_run_state st[OC_LANES];
    double x0[OC_LANES][OC_NX_PLANT];    /* initial states; a diverged lane is put back there, frozen */
    double x_end[OC_LANES][OC_NX_PLANT]; /* a diverged lane's last state */
    oc_lanes_params lanes;
    oc_lanes_work work;
    oc_lanes_inputs in;
    oc_lanes_battery battery;
    oc_lanes_disturbance disturbances;
    double x[OC_NX_PLANT][OC_LANES]; /* the plant states, structure of arrays */
    double euler[3][OC_LANES];       /* the attitude tick's true Euler angles (the paper's sensor), rad */
    long wind_k;                     /* the step whose wind in.wind holds (-1: none yet) */
} oc_block;

void oc_block_init(oc_block *b);

/*
 * Adds a run starting from plant state x0 (rotor commands start at its rotor speeds); returns its lane, or -1
 * when the block is full or cfg's timing (dt, steps, loop rates, logging, sensors, actuators, disarm step)
 * differs from lane 0's (or one has wind and the other not), or -2 when an argument is unusable (a NULL pointer;
 * dt_s not > 0, n_steps < 0, a loop period under one step, no reference row, OC_CONTROL_CALLBACK without one). cfg is
 * copied, its disturbance and wind too; the vehicle, flight parameters and cfg's reference must outlive the block's
 * use. To keep a lane's flight records, set b->st[lane].record and record_capacity after this call.
 */
int oc_block_add(oc_block *b, const oc_vehicle_params *vp, const oc_vehicle_cache *vc, const oc_flight_params *fp,
                 const oc_flight_cache *fcache, const oc_run_config *cfg, const double x0[OC_NX_PLANT]);

/*
 * Advances every run by up to n_steps physics steps (never past the configured n_steps), appending log rows
 * to log[lane] (OC_LOG_NCOL doubles each; log or log[lane] NULL: none) and adding the rows written to
 * rows[lane] (NULL: not counted). The row at t = n_steps dt is written when a run ends on a logging step; a
 * full run writes n_steps / log_every + 1 rows, a diverged one stops where it diverged.
 */
void oc_block_advance(oc_block *b, long n_steps, double *const *log, long *rows);

/* External control by commands: takes the observation of the tick at the block's current step for every run
 * that has one due (position fix included), so that the caller can read st.obs before setting st.command. */
void oc_block_sense(oc_block *b);

/* Starts lane's run again from x0 with this seed at the block's current step (Gymnasium's autoreset): its
 * state, estimator, metrics and failure checks anew; the block's clock goes on (the periodic disturbance's phase
 * with it), the wind's gusts count from the new start. Then senses it (OC_CONTROL_COMMANDS). Returns 0, or -1
 * (nothing done) when lane is not one of the block's runs [0, n_lanes) or x0 is NULL. */
int oc_block_reset_lane(oc_block *b, int lane, const double x0[OC_NX_PLANT], uint64_t seed);

/* Many blocks of OC_CONTROL_COMMANDS runs stepped together (stepping, vector environments): command[i * 8 ..] to
 * run i (blocks[i / OC_LANES].st[i % OC_LANES]), then n_steps physics steps each and a sense; OpenMP threads share
 * the blocks (n_threads <= 0: all). Returns 0, or -1 (nothing done) when n_blocks, n_runs or n_steps is negative,
 * n_runs exceeds n_blocks * OC_LANES, or command is NULL. */
int oc_blocks_step(oc_block *blocks, long n_blocks, long n_runs, const double *command, long n_steps, int n_threads);
/* Their observations (n_runs x OC_OBS_N), plant states (n_runs x OC_NX_PLANT, NULL: not wanted) and failure codes
 * (OC_FAIL_*, NULL: not wanted). Returns 0, or -1 (nothing written) when n_runs is negative, obs is NULL or a run
 * i is past its block's runs. */
int oc_blocks_observe(const oc_block *blocks, long n_runs, double *obs, double *x, int *failure);

/* Moves the run in lane a of src into lane c of dst, which must be at the same step with the same timing (two
 * blocks of one batch): it goes on there with the same numbers (tests/test_batch.py); lane a is left out of src's
 * runs from then on (counted as diverged, never to be reported), lane c's run in dst is overwritten. */
void oc_block_move_lane(oc_block *dst, int c, oc_block *src, int a);

/* The plant state of a lane (for a diverged run, the state at which it diverged); -1 (nothing written) when lane is
 * not one of the block's runs or x is NULL, else 0. */
int oc_block_state(const oc_block *b, int lane, double x[OC_NX_PLANT]);

/* The run's metrics so far (complete once st->k == cfg->n_steps or the run diverged). */
void oc_block_metrics(const oc_run_config *cfg, const oc_run_state *st, oc_run_metrics *out);

#endif

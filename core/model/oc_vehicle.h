/*
 * Vehicle parameters and the cache derived from them (double precision, plant side).
 *
 * Rotor numbering follows the paper (Long, Lyttle, Cappelleri, DETC2012-70486):
 *   0, 1: central coaxial rotors (paper's 1 and 2), on the body z axis;
 *   2, 3, 4: ducted fans (paper's 3, 4, 5) at azimuths fan_azimuth_rad, tilt angles alpha, beta, gamma.
 * See docs/conventions.md for frames and signs.
 */
#ifndef OC_VEHICLE_H
#define OC_VEHICLE_H

#define OC_N_ROTORS 5
#define OC_N_FANS 3
#define OC_N_CENTRAL 2

typedef struct {
    double mass_kg;
    double inertia_kg_m2[3]; /* principal moments Ixx, Iyy, Izz about body axes */
    double gravity_m_s2;
    double arm_length_m;           /* distance of each fan's thrust line from the body z axis */
    double fan_azimuth_rad[3];     /* fan position angle from body x towards body y */
    double thrust_coeff_n_s2[5];   /* thrust = k * Omega^2, N/(rad/s)^2 */
    double moment_coeff_nm_s2[5];  /* reaction torque = k * Omega^2, N m/(rad/s)^2 */
    double rotor_inertia_kg_m2[5]; /* spin-axis inertia of each rotor (gyroscopic terms) */
    double rotor_spin[5];          /* +1: rotor spins about +thrust axis, -1: about -thrust axis */
    int fan_reaction_torque;       /* 0: fans' reaction torques ignored, as in the paper's eq. (2) */
    double rotor_speed_min_rad_s[5];
    double rotor_speed_max_rad_s[5];
    double motor_time_constant_s[5]; /* first-order lag of rotor speed */
    double servo_time_constant_s;    /* first-order lag of fan tilt angle */
    double servo_rate_max_rad_s;     /* tilt-rate saturation */
    double fan_angle_min_rad;
    double fan_angle_max_rad;
    double servo_pwm_min_us;           /* tilt servo pulse width at fan_angle_min_rad */
    double servo_pwm_max_us;           /* and at fan_angle_max_rad */
    double gear_stiffness_n_m;         /* landing gear: normal spring */
    double gear_damping_n_s_m;         /* landing gear: normal damper */
    double gear_friction_coeff;        /* Coulomb friction coefficient, regularised */
    double gear_tilt_stiffness_nm_rad; /* levelling torque of the legs, per rad of tilt */
    double gear_tilt_damping_nm_s_rad; /* rotational damping while in contact */
    /* Power: ESCs (Omega = k_v V u, u from the pulse width) and the battery */
    double esc_speed_per_volt_rad_s_v[5];
    double esc_pwm_min_us;
    double esc_pwm_max_us;
    double battery_cells;
    double battery_cell_full_v;
    double battery_cell_empty_v;
    double battery_capacity_c;     /* coulombs (mAh x 3.6) */
    double battery_resistance_ohm; /* internal resistance of the pack */
    double drive_efficiency;       /* shaft power / electrical power */
    /* IMU (MPU-6000 class): white noise densities, residual biases, bias random walks */
    double imu_gyro_noise_rad_s_rthz;
    double imu_gyro_bias_rad_s[3];
    double imu_gyro_bias_walk_rad_s_rts;
    double imu_accel_noise_m_s2_rthz;
    double imu_accel_bias_m_s2[3];
    double imu_accel_bias_walk_m_s2_rts;
    double imu_heading_noise_rad; /* magnetometer heading, per sample */
    /* Aerodynamics (oc_aero.h), acting only when a run has wind (the paper's model has none) */
    double air_density_kg_m3;
    double drag_area_m2[3];  /* drag coefficient x reference area, per body axis */
    double rotor_drag_kg[5]; /* H-force per (m/s) of in-plane airspeed per (rad/s) of rotor speed */
} oc_vehicle_params;

typedef struct {
    double inv_mass;
    double inv_inertia[3];
    double inv_motor_time_constant[5];
    double inv_servo_time_constant;
    double rotor_pos_B_m[5][3];
    double fan_inward_B[3][3]; /* unit vector from each fan towards the body z axis */
    double reaction_coeff[5];  /* moment coefficient actually applied (0 where disabled) */
    double half_rho_cda[3];    /* rho CdA / 2 per body axis */
} oc_vehicle_cache;

/* Returns 0, or -1 when a parameter makes the cache undefined (non-positive mass, inertia or time constant). */
int oc_vehicle_cache_init(const oc_vehicle_params *p, oc_vehicle_cache *c);

#endif

/* Host unit tests of core/model against hand-computed values. */
#include "oc_aero.h"
#include "oc_lanes.h"
#include "oc_rigid_body.h"
#include "oc_rotation.h"
#include "oc_plant.h"
#include "oc_power.h"
#include "oc_state.h"
#include "oc_test.h"
#include "oc_vehicle.h"
#include "oc_wind.h"
#include "oc_wrench.h"

static const double PI = 3.14159265358979323846;

static void make_vehicle(oc_vehicle_params *p, oc_vehicle_cache *c)
{
    int i;
    static const double spin[5] = {1, -1, 1, 1, 1};
    p->mass_kg = 1.0;
    p->inertia_kg_m2[0] = 0.08;
    p->inertia_kg_m2[1] = 0.1;
    p->inertia_kg_m2[2] = 0.15;
    p->gravity_m_s2 = 9.81;
    p->arm_length_m = 0.2;
    p->fan_azimuth_rad[0] = PI;
    p->fan_azimuth_rad[1] = PI / 3.0;
    p->fan_azimuth_rad[2] = -PI / 3.0;
    for (i = 0; i < 5; ++i) {
        p->thrust_coeff_n_s2[i] = i < 2 ? 2e-5 : 6e-8;
        p->moment_coeff_nm_s2[i] = i < 2 ? 5e-7 : 3e-10;
        p->rotor_inertia_kg_m2[i] = i < 2 ? 1e-4 : 0.0;
        p->rotor_spin[i] = spin[i];
        p->rotor_speed_min_rad_s[i] = 0.0;
        p->rotor_speed_max_rad_s[i] = i < 2 ? 800.0 : 3000.0;
        p->motor_time_constant_s[i] = 0.05;
    }
    p->fan_reaction_torque = 0;
    p->servo_time_constant_s = 0.05;
    p->servo_rate_max_rad_s = 10.0;
    p->fan_angle_min_rad = 0.5;
    p->fan_angle_max_rad = 2.6;
    p->gear_stiffness_n_m = 1e4;
    p->gear_damping_n_s_m = 200.0;
    p->gear_friction_coeff = 0.5;
    p->gear_tilt_stiffness_nm_rad = 20.0;
    p->gear_tilt_damping_nm_s_rad = 2.0;
    p->battery_cells = 3.0;
    p->battery_cell_full_v = 4.2;
    p->battery_cell_empty_v = 3.3;
    p->battery_capacity_c = 2200.0 * 3.6;
    p->battery_resistance_ohm = 0.02;
    p->drive_efficiency = 0.6;
    p->air_density_kg_m3 = 1.2;
    p->drag_area_m2[0] = 0.05;
    p->drag_area_m2[1] = 0.06;
    p->drag_area_m2[2] = 0.08;
    for (i = 0; i < 5; ++i) p->rotor_drag_kg[i] = i < 2 ? 2e-4 : 1e-5;
    oc_vehicle_cache_init(p, c);
}

/* Only fan 3 (rear) spinning, vertical: thrust up, nose-down pitch torque -l F3 (eq. 2). */
static void test_rear_fan(const oc_vehicle_params *p, const oc_vehicle_cache *c)
{
    const double speeds[5] = {0, 0, 1000, 0, 0};
    const double angles[3] = {PI / 2, PI / 2, PI / 2};
    const double rates[3] = {0, 0, 0};
    double f[3], t[3];
    oc_body_wrench(p, c, speeds, angles, rates, f, t);
    OC_CHECK_NEAR(f[0], 0.0, 1e-15);
    OC_CHECK_NEAR(f[2], -0.06, 1e-15);
    OC_CHECK_NEAR(t[1], -0.2 * 0.06, 1e-15);
    OC_CHECK_NEAR(t[0], 0.0, 1e-15);
}

/* Fan 4 (front right) tilted to 0 rad: all thrust horizontal, pointing at the centre, no torque. */
static void test_tilted_fan(const oc_vehicle_params *p, const oc_vehicle_cache *c)
{
    const double speeds[5] = {0, 0, 0, 1000, 0};
    const double angles[3] = {PI / 2, 0.0, PI / 2};
    const double rates[3] = {0, 0, 0};
    double f[3], t[3];
    oc_body_wrench(p, c, speeds, angles, rates, f, t);
    OC_CHECK_NEAR(f[0], -0.06 * 0.5, 1e-15);
    OC_CHECK_NEAR(f[1], -0.06 * sqrt(3.0) / 2.0, 1e-15);
    OC_CHECK_NEAR(f[2], 0.0, 1e-15);
    OC_CHECK_NEAR(t[0], 0.0, 1e-15);
    OC_CHECK_NEAR(t[1], 0.0, 1e-15);
    OC_CHECK_NEAR(t[2], 0.0, 1e-15);
}

/* Central rotors: yaw torque kM (W1^2 - W2^2) and gyroscopic Jp wy (W1 - W2), Jp wx (W2 - W1). */
static void test_central(const oc_vehicle_params *p, const oc_vehicle_cache *c)
{
    const double speeds[5] = {500, 400, 0, 0, 0};
    const double angles[3] = {PI / 2, PI / 2, PI / 2};
    const double rates[3] = {0.3, -0.2, 0.1};
    double f[3], t[3];
    oc_body_wrench(p, c, speeds, angles, rates, f, t);
    OC_CHECK_NEAR(f[2], -2e-5 * (250000.0 + 160000.0), 1e-12);
    OC_CHECK_NEAR(t[2], 5e-7 * (250000.0 - 160000.0), 1e-12);
    OC_CHECK_NEAR(t[0], 1e-4 * -0.2 * (500.0 - 400.0), 1e-15);
    OC_CHECK_NEAR(t[1], 1e-4 * 0.3 * (400.0 - 500.0), 1e-15);
}

static void test_rotation(void)
{
    double q[4], e[3], R[3][3];
    const double roll = 0.3, pitch = -0.4, yaw = 2.0;
    oc_quat_from_euler(roll, pitch, yaw, q);
    oc_euler_from_quat(q, e);
    OC_CHECK_NEAR(e[0], roll, 1e-14);
    OC_CHECK_NEAR(e[1], pitch, 1e-14);
    OC_CHECK_NEAR(e[2], yaw, 1e-14);
    oc_rotation_from_quat(q, R);
    /* The paper's R_rot, row 3: (-s theta, c theta s phi, c theta c phi). */
    OC_CHECK_NEAR(R[2][0], -sin(pitch), 1e-14);
    OC_CHECK_NEAR(R[2][1], cos(pitch) * sin(roll), 1e-14);
    OC_CHECK_NEAR(R[2][2], cos(pitch) * cos(roll), 1e-14);
    OC_CHECK_NEAR(R[0][0], cos(yaw) * cos(pitch), 1e-14);
}

/* Free fall from rest, rotors off: RK4 integrates the quadratic exactly. */
static void test_free_fall(const oc_vehicle_params *p, const oc_vehicle_cache *c)
{
    double body[13] = {0, 0, -100, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0};
    const double zero5[5] = {0, 0, 0, 0, 0};
    const double angles[3] = {PI / 2, PI / 2, PI / 2};
    double x[OC_NX_PLANT];
    oc_actuator_cmd cmd = {{0, 0, 0, 0, 0}, {PI / 2, PI / 2, PI / 2}};
    oc_plant_inputs in;
    oc_axes_cache axes;
    axes.valid = 0;
    in.params = p;
    in.cache = c;
    in.cmd = &cmd;
    in.disturbance = 0;
    in.axes_cache = &axes;
    in.aero = 0;
    oc_plant_state_init(body, zero5, angles, x);
    oc_plant_run_open_loop(&in, 0.0, 0.001, 2000, x);
    OC_CHECK_NEAR(x[OC_X_POS + 2], -100.0 + 0.5 * 9.81 * 4.0, 1e-9);
    OC_CHECK_NEAR(x[OC_X_VEL + 2], 9.81 * 2.0, 1e-9);
}

/* Lane l's test state: varied attitude, rates, rotor speeds and fan angles; even lanes on the ground (gear
 * compressed, sliding), lanes 3 and 5 with fans away from their commands (moving). */
static void lane_state(int l, double x[OC_NX_PLANT], oc_actuator_cmd *cmd)
{
    const double roll = 0.1 * l - 0.3, pitch = 0.05 * l - 0.2, yaw = 0.7 * l;
    const double body[13] = {0.1 * l,
                             -0.2 * l,
                             (l % 2 == 0) ? 0.004 + 0.001 * l : -1.0 - l,
                             0.3 - 0.1 * l,
                             0.05 * l,
                             (l % 2 == 0) ? -0.02 * l : 0.4,
                             1,
                             0,
                             0,
                             0,
                             0.3 * (l - 4),
                             -0.2 * l,
                             0.1 + 0.05 * l};
    const double rotors[5] = {500.0 + 10 * l, 480.0 - 7 * l, 1800.0 + 20 * l, 1900.0 - 15 * l, 1700.0 + 5 * l};
    double fans[3] = {PI / 2, PI / 2, PI / 2};
    int i;
    if (l == 3 || l == 5) {
        fans[0] = 1.2;
        fans[1] = 1.9;
        fans[2] = 1.4 + 0.1 * l;
    }
    oc_plant_state_init(body, rotors, fans, x);
    oc_quat_from_euler(roll, pitch, yaw, x + OC_X_QUAT);
    for (i = 0; i < 5; ++i) cmd->rotor_speed_rad_s[i] = rotors[i] * (1.0 + 0.01 * (i - 2));
    for (i = 0; i < 3; ++i) cmd->fan_angle_rad[i] = PI / 2;
}

/* Inputs of the scalar plant (oc_plant) for one vehicle without disturbance. */
static void scalar_inputs(const oc_vehicle_params *p, const oc_vehicle_cache *c, const oc_actuator_cmd *cmd,
                          oc_axes_cache *axes, oc_plant_inputs *in)
{
    in->params = p;
    in->cache = c;
    in->cmd = cmd;
    in->disturbance = 0;
    in->axes_cache = axes;
    in->aero = 0;
}

/* The SIMD plant of oc_lanes against the scalar model it re-writes: the same derivative in every lane
 * (1e-12 relative), and the same trajectory over 200 RK4 steps (1e-9 relative). */
static void test_lanes_match_scalar_model(const oc_vehicle_params *p, const oc_vehicle_cache *c, int aero)
{
    static oc_lanes_params lp;
    static oc_lanes_work w;
    static oc_lanes_inputs in;
    static double x[OC_NX_PLANT][OC_LANES], xdot[OC_NX_PLANT][OC_LANES];
    double xs[OC_LANES][OC_NX_PLANT];
    oc_actuator_cmd cmd[OC_LANES];
    oc_axes_cache axes[OC_LANES];
    int l, i, s, step;
    for (l = 0; l < OC_LANES; ++l) {
        lane_state(l, xs[l], &cmd[l]);
        oc_lanes_set_vehicle(&lp, &w, l, p, c);
        for (i = 0; i < OC_NX_PLANT; ++i) x[i][l] = xs[l][i];
        for (i = 0; i < 5; ++i) in.cmd[i][l] = cmd[l].rotor_speed_rad_s[i];
        for (i = 0; i < 3; ++i) in.cmd[5 + i][l] = cmd[l].fan_angle_rad[i];
        for (s = 0; s < 3; ++s)
            for (i = 0; i < 6; ++i) in.dist[s][i][l] = 0.01 * (i + 1) * (l - 3.5);
        /* with aero: a different wind in every lane, from still air (drag of the vehicle's own motion) up */
        for (i = 0; i < 3; ++i) in.wind[i][l] = aero ? 0.8 * (l - 2) * (i == 0 ? 1.0 : (i == 1 ? -0.6 : 0.2)) : 0.0;
        axes[l].valid = 0;
    }
    in.aero = aero;
    oc_lanes_derivative(&lp, &w, &in, 0, (const double(*)[OC_LANES])x, xdot);
    for (l = 0; l < OC_LANES; ++l) {
        double ref[OC_NX_PLANT];
        oc_plant_inputs pin;
        scalar_inputs(p, c, &cmd[l], &axes[l], &pin);
        pin.aero = aero;
        for (i = 0; i < 3; ++i) pin.wind_N[i] = in.wind[i][l];
        oc_actuator_saturate(p, &cmd[l], &pin.saturated_cmd);
        for (i = 0; i < 6; ++i) pin.stage_disturbance[0][i] = in.dist[0][i][l];
        oc_plant_derivative(&pin, 0, 0.0, xs[l], ref);
        for (i = 0; i < OC_NX_PLANT; ++i) OC_CHECK_NEAR(xdot[i][l], ref[i], 1e-12 * (1.0 + fabs(ref[i])));
    }
    /* Trajectories, no disturbance (the scalar step evaluates its own), ground and moving fans included. */
    for (l = 0; l < OC_LANES; ++l)
        for (s = 0; s < 3; ++s)
            for (i = 0; i < 6; ++i) in.dist[s][i][l] = 0.0;
    for (step = 0; step < 200; ++step) oc_lanes_step(&lp, &w, &in, 0.001, x, OC_LANES);
    for (l = 0; l < OC_LANES; ++l) {
        oc_plant_inputs pin;
        scalar_inputs(p, c, &cmd[l], &axes[l], &pin);
        pin.aero = aero;
        for (i = 0; i < 3; ++i) pin.wind_N[i] = in.wind[i][l];
        for (step = 0; step < 200; ++step) oc_plant_step(&pin, 0.001 * step, 0.001, xs[l]);
        for (i = 0; i < OC_NX_PLANT; ++i) OC_CHECK_NEAR(x[i][l], xs[l][i], 1e-9 * (1.0 + fabs(xs[l][i])));
    }
}

/* Drag against hand-computed values (oc_aero.h): rho = 1.2, CdA = (0.05, 0.06, 0.08) m^2, rotor drag 2e-4 kg
 * (central) and 1e-5 kg (fans). */
static void test_aero_by_hand(const oc_vehicle_params *p, const oc_vehicle_cache *c)
{
    const double level[4] = {1, 0, 0, 0}, still[3] = {0, 0, 0}, vertical[3] = {PI / 2, PI / 2, PI / 2};
    double axes[5][3], f[3], tau[3], q_east[4];
    double stopped[5] = {0, 0, 0, 0, 0};
    oc_rotor_axes(c, vertical, axes);
    {
        /* 2 m/s forward, rotors stopped: body drag only, -|v| rho CdA_x / 2 v_x = -2 x 0.03 x 2 */
        const double v[3] = {2, 0, 0};
        oc_aero_wrench(p, c, level, v, still, stopped, (const double(*)[3])axes, f, tau);
        OC_CHECK_NEAR(f[0], -0.12, 1e-15);
        OC_CHECK_NEAR(f[1], 0.0, 1e-15);
        OC_CHECK_NEAR(tau[2], 0.0, 1e-15);
    }
    {
        /* hovering in a 1 m/s wind from the west... blowing towards -E: the vehicle sees 1 m/s along +y (body);
         * central rotor 1 at 500 rad/s adds -2e-4 x 500 x 1 = -0.1 N, the rear fan (-0.2, 0, 0) at 2000 rad/s
         * -1e-5 x 2000 = -0.02 N and the yaw torque r_x f_y = (-0.2)(-0.02) = 0.004 N m */
        const double wind[3] = {0, -1, 0};
        double speeds[5] = {500, 0, 2000, 0, 0};
        oc_aero_wrench(p, c, level, still, wind, speeds, (const double(*)[3])axes, f, tau);
        OC_CHECK_NEAR(f[1], -1.0 * 0.5 * 1.2 * 0.06 * 1.0 - 0.1 - 0.02, 1e-15);
        OC_CHECK_NEAR(f[0], 0.0, 1e-15);
        OC_CHECK_NEAR(f[2], 0.0, 1e-15);
        OC_CHECK_NEAR(tau[2], 0.004, 1e-15);
        OC_CHECK_NEAR(tau[0], 0.0, 1e-15);
        /* a fan's drag lies in its disc: tilted to 45 deg, no part along its axis */
        {
            const double tilt[3] = {PI / 4, PI / 2, PI / 2};
            const double v[3] = {3, 0, -1};
            double axes_t[5][3], only_fan[5] = {0, 0, 2500, 0, 0}, body[3];
            oc_rotor_axes(c, tilt, axes_t);
            oc_aero_wrench(p, c, level, v, still, stopped, (const double(*)[3])axes_t, body, tau);
            oc_aero_wrench(p, c, level, v, still, only_fan, (const double(*)[3])axes_t, f, tau);
            OC_CHECK_NEAR((f[0] - body[0]) * axes_t[2][0] + (f[1] - body[1]) * axes_t[2][1] +
                              (f[2] - body[2]) * axes_t[2][2],
                          0.0, 1e-15);
        }
    }
    {
        /* yawed 90 deg (nose east), moving north: the air comes from its left, -y in body axes */
        const double v[3] = {1, 0, 0};
        oc_quat_from_euler(0.0, 0.0, PI / 2, q_east);
        oc_aero_wrench(p, c, q_east, v, still, stopped, (const double(*)[3])axes, f, tau);
        OC_CHECK_NEAR(f[1], 0.5 * 1.2 * 0.06, 1e-15);
        OC_CHECK_NEAR(f[0], 0.0, 1e-15);
    }
}

/* Gusts: the 1-cosine shapes exactly; the Dryden steps keep the stationary covariance exactly (the filters' states
 * scaled so that it is sigma^2 for u and sigma^2 / 4 I for v and w at every airspeed): P = Phi P Phi^T + Q, with
 * Phi and the Cholesky factor of Q read back from the step itself. */
static void test_wind(void)
{
    static oc_wind_params w;
    oc_wind_state s;
    const double zero[OC_WIND_NORMALS] = {0, 0, 0, 0, 0};
    double g[3];
    int i, k;
    w.mean_N[0] = 3.0;
    w.mean_N[1] = 4.0;
    w.turbulence = OC_TURBULENCE_DRYDEN;
    w.sigma_m_s[0] = 1.0;
    w.sigma_m_s[1] = 0.8;
    w.sigma_m_s[2] = 0.5;
    w.length_m[0] = 60.0;
    w.length_m[1] = 30.0;
    w.length_m[2] = 5.0;
    w.update_every = 1;
    w.n_gusts = 2;
    w.gust[0].start_s = 1.0;
    w.gust[0].duration_s = 2.0;
    w.gust[0].amplitude_N[0] = 2.0;
    w.gust[0].shape = OC_GUST_PULSE;
    w.gust[1].start_s = 1.5;
    w.gust[1].duration_s = 1.0;
    w.gust[1].amplitude_N[1] = -1.0;
    w.gust[1].shape = OC_GUST_STEP;
    oc_wind_gusts(&w, 2.0, g); /* the pulse's peak; the step at its half-way point */
    OC_CHECK_NEAR(g[0], 2.0, 1e-15);
    OC_CHECK_NEAR(g[1], -0.5, 1e-15);
    oc_wind_gusts(&w, 1.5, g);
    OC_CHECK_NEAR(g[0], 1.0, 1e-15);
    OC_CHECK_NEAR(g[1], 0.0, 1e-15);
    oc_wind_gusts(&w, 5.0, g); /* the pulse is over, the step holds */
    OC_CHECK_NEAR(g[0], 0.0, 1e-15);
    OC_CHECK_NEAR(g[1], -1.0, 1e-15);
    /* the u axis along the mean wind's direction */
    oc_wind_reset(&w, &s, zero);
    OC_CHECK_NEAR(s.axis_u[0], 0.6, 1e-15);
    OC_CHECK_NEAR(s.axis_u[1], 0.8, 1e-15);
    for (k = 0; k < 3; ++k) {
        const double h = k == 0 ? 1e-3 : (k == 1 ? 0.05 : 3.0), V = 4.0;
        double phi_v[2][2], phi_u, lv[2][2], lu, P, Q;
        for (i = 0; i < 2; ++i) { /* Phi's columns: the step of a unit state without noise */
            s.u = 1.0;
            s.v[0] = i == 0 ? 1.0 : 0.0;
            s.v[1] = i == 1 ? 1.0 : 0.0;
            oc_wind_turbulence_step(&w, &s, V, h, zero);
            phi_v[0][i] = s.v[0];
            phi_v[1][i] = s.v[1];
            phi_u = s.u;
        }
        for (i = 0; i < 2; ++i) { /* L's columns: the step of a zero state with one unit normal */
            double n[OC_WIND_NORMALS] = {1, 0, 0, 0, 0};
            n[1 + i] = 1.0;
            s.u = s.v[0] = s.v[1] = 0.0;
            oc_wind_turbulence_step(&w, &s, V, h, n);
            lv[0][i] = s.v[0];
            lv[1][i] = s.v[1];
            lu = s.u;
        }
        P = 0.25 * w.sigma_m_s[1] * w.sigma_m_s[1];
        for (i = 0; i < 2; ++i) {
            int j;
            for (j = 0; j < 2; ++j) {
                const double propagated = P * (phi_v[i][0] * phi_v[j][0] + phi_v[i][1] * phi_v[j][1]) +
                                          lv[i][0] * lv[j][0] + lv[i][1] * lv[j][1];
                OC_CHECK_NEAR(propagated, i == j ? P : 0.0, 1e-14);
            }
        }
        Q = w.sigma_m_s[0] * w.sigma_m_s[0];
        OC_CHECK_NEAR(Q * phi_u * phi_u + lu * lu, Q, 1e-14);
        OC_CHECK_NEAR(phi_u, exp(-h * V / w.length_m[0]), 1e-15);
    }
}

/* The lanes' battery (oc_lanes_battery_step) against the scalar oc_battery_step: the same terminal voltage, current,
 * limit and charge in every lane, for different rotor speeds and charge states, over 500 steps (lanes 6 and 7 start in
 * the knee and run the pack flat). */
static void test_lanes_battery_matches_scalar(const oc_vehicle_params *p, const oc_vehicle_cache *c)
{
    static oc_lanes_params lp;
    static oc_lanes_work w;
    static oc_lanes_battery b;
    static double x[OC_NX_PLANT][OC_LANES];
    oc_battery_state ref[OC_LANES];
    const double dt = 0.01;
    int l, i, step;
    for (l = 0; l < OC_LANES; ++l) {
        oc_lanes_set_vehicle(&lp, &w, l, p, c);
        for (i = 0; i < 5; ++i) x[OC_X_ROTOR + i][l] = (i < 2 ? 300.0 : 1500.0) * (0.5 + 0.1 * l) + 7.0 * i;
        /* lanes 6 and 7 start nearly empty: the knee, the current's limit and the charge's cap are reached */
        ref[l].charge_used_c = l == 7   ? 0.999 * p->battery_capacity_c
                               : l == 6 ? 0.97 * p->battery_capacity_c
                                        : 100.0 * l;
        b.charge_used_c[l] = ref[l].charge_used_c;
    }
    for (step = 0; step < 500; ++step) {
        oc_lanes_battery_step(&lp, (const double(*)[OC_LANES])x, dt, &b, OC_LANES);
        for (l = 0; l < OC_LANES; ++l) {
            double v, cur, speeds[5];
            for (i = 0; i < 5; ++i) speeds[i] = x[OC_X_ROTOR + i][l];
            const int limited = oc_battery_step(p, &ref[l], speeds, dt, &v, &cur);
            OC_CHECK_NEAR(b.voltage_v[l], v, 1e-12 * fabs(v));
            OC_CHECK_NEAR(b.current_a[l], cur, 1e-12 * fabs(cur));
            OC_CHECK_NEAR(b.charge_used_c[l], ref[l].charge_used_c, 1e-12 * ref[l].charge_used_c);
            OC_CHECK(b.limited[l] == (double)limited);
            OC_CHECK(b.charge_used_c[l] <= p->battery_capacity_c && b.voltage_v[l] >= 0.0);
            if (l == 7 && step == 499) OC_CHECK(b.charge_used_c[l] > 0.999 * p->battery_capacity_c && v < 0.5);
        }
    }
}

int main(void)
{
    oc_vehicle_params p;
    oc_vehicle_cache c;
    make_vehicle(&p, &c);
    test_rear_fan(&p, &c);
    test_tilted_fan(&p, &c);
    test_central(&p, &c);
    test_rotation();
    test_free_fall(&p, &c);
    test_lanes_match_scalar_model(&p, &c, 0);
    test_lanes_match_scalar_model(&p, &c, 1);
    test_aero_by_hand(&p, &c);
    test_wind();
    test_lanes_battery_matches_scalar(&p, &c);
    return OC_TEST_RESULT();
}

#include "oc_fc.h"
#include "oc_fc_trace.h"
#include <math.h>

oc_real oc_fc_wrap_pi(oc_real a)
{
    while (a >= OC_PI_R) a -= OC_R(2.0) * OC_PI_R;
    while (a < -OC_PI_R) a += OC_R(2.0) * OC_PI_R;
    return a;
}

int oc_fc_init(const oc_fc_params *p, oc_fc_cache *c)
{
    int i;
    if (oc_alloc_init(&p->alloc, &c->alloc) != 0) return -1;
    c->tan_tilt_max = OC_TAN(p->tilt_max_rad);
    c->inv_g = OC_R(1.0) / p->gravity_m_s2;
    for (i = 0; i < 3; ++i) c->pos_ki_dt[i] = p->pos_ki[i] * p->position_dt_s;
    for (i = 0; i < 3; ++i) {
        const oc_real inv_b = OC_R(1.0) / p->b[i], a = p->nl_accel_max[i];
        c->nl_angle_u[i] = p->nl_k_angle[i] * inv_b;
        c->nl_rate_u[i] = p->nl_k_rate[i] * inv_b;
        c->nl_coupling_u[i] = p->inertia_coupling[i] * inv_b;
        c->nl_shape_2a[i] = OC_R(2.0) * a;
        c->nl_shape_lin[i] = OC_R(0.0);
        if (a > OC_R(0.0) && p->nl_k_angle[i] > OC_R(0.0) && p->nl_k_rate[i] > OC_R(0.0)) {
            const oc_real k = p->nl_k_angle[i] / p->nl_k_rate[i];
            c->nl_shape_lin[i] = a / (k * k);
        } else {
            c->nl_shape_2a[i] = OC_R(0.0); /* no shaping */
        }
    }
    if (p->mode == OC_MODE_M2) {
        const int tilt = oc_tilt_init(&p->tilt, &p->alloc, &c->tilt);
        if (tilt != 0) return tilt == -3 ? -3 : -2;
    }
    return 0;
}

void oc_fc_reset(const oc_fc_params *p, oc_fc_state *s)
{
    int i;
    for (i = 0; i < 3; ++i) s->a_des_N[i] = s->euler_des_rad[i] = OC_R(0.0);
    for (i = 0; i < 4; ++i) s->U[i] = OC_R(0.0);
    for (i = 0; i < 5; ++i) s->rotor_speed_rad_s[i] = OC_R(0.0);
    s->saturation = OC_SAT_NONE;
    s->allocation_fitted = 1;
    s->yaw_cache_valid = 0;
    s->heading_held = 0;
    s->tilt_held = 0;
    for (i = 0; i < 3; ++i) s->force_N[i] = OC_R(0.0);
    s->fan_force_N[0] = s->fan_force_N[1] = OC_R(0.0);
    s->f_lat_B[0] = s->f_lat_B[1] = OC_R(0.0);
    s->lateral_scale = OC_R(1.0);
    for (i = 0; i < 3; ++i) s->fan_angle_rad[i] = p->mode == OC_MODE_M2 ? OC_PI_R / OC_R(2.0) : p->fan_angle_rad;
    /* M2: the servos start vertical, and turn at most rate_max per tick from there */
    oc_tilt_state_set(&s->tilt, 0);
    s->tilt.limited = 1;
    for (i = 0; i < 3; ++i) {
        int j;
        for (j = 0; j < 3; ++j) s->R_des[i][j] = i == j ? OC_R(1.0) : OC_R(0.0);
        s->omega_des_B[i] = s->integral_m_s2[i] = OC_R(0.0);
    }
    s->q_des[0] = OC_R(1.0);
    s->q_des[1] = s->q_des[2] = s->q_des[3] = OC_R(0.0);
}

/*
 * Laws on the rotation, M1: the thrust vector T = m (g e3 - a_des) (NED; the rotors push along -b3, so
 * -|T| b3 = m (a_des - g e3)), its horizontal part limited to T_z tan(tilt_max) and T_z kept at a tenth of
 * the weight or more; b3_des = T / |T| with the reference heading gives R_des (oc_nonlinear.h). The attitude
 * tick projects the same T on the body axis it then has: U1 = T . b3 (Lee et al.'s f = -F . R e3).
 * Feed-forward body rates from the reference jerk j (differential flatness, the reference's yaw held):
 * d/dt(|T| b3) = -m j and b3' = q b1 - p b2 give p = m j . b2 / |T|, q = -m j . b1 / |T|, r = 0.
 */
static void rotation_position(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_reference *ref, oc_real cy,
                              oc_real sy, oc_fc_state *s)
{
    oc_real T[3], b3[3], h2, n, lim;
    int i;
    T[0] = -p->mass_kg * s->a_des_N[0];
    T[1] = -p->mass_kg * s->a_des_N[1];
    T[2] = p->mass_kg * (p->gravity_m_s2 - s->a_des_N[2]);
    if (T[2] < OC_R(0.1) * p->mass_kg * p->gravity_m_s2) T[2] = OC_R(0.1) * p->mass_kg * p->gravity_m_s2;
    h2 = T[0] * T[0] + T[1] * T[1];
    lim = T[2] * c->tan_tilt_max;
    if (h2 > lim * lim) {
        const oc_real k = lim / OC_SQRT(h2);
        T[0] *= k;
        T[1] *= k;
        h2 = T[0] * T[0] + T[1] * T[1];
    }
    n = OC_SQRT(h2 + T[2] * T[2]);
    for (i = 0; i < 3; ++i) {
        b3[i] = T[i] / n;
        s->force_N[i] = -T[i];
    }
    oc_nl_rotation_from_axis(b3, cy, sy, s->R_des); /* b3 is never horizontal here: T_z > 0 */
    {
        oc_real jb1 = OC_R(0.0), jb2 = OC_R(0.0);
        const oc_real k = p->mass_kg / n;
        for (i = 0; i < 3; ++i) {
            jb1 += ref->j_N[i] * s->R_des[i][0];
            jb2 += ref->j_N[i] * s->R_des[i][1];
        }
        s->omega_des_B[0] = k * jb2;
        s->omega_des_B[1] = -k * jb1;
        s->omega_des_B[2] = OC_R(0.0);
    }
}

/* Integral action: one update of each axis' integral acceleration, skipped on what saturated last tick. */
static void integrate_position(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_reference *ref,
                               const oc_fc_measurement *m, oc_fc_state *s)
{
    const int held = (s->saturation & (OC_SAT_THRUST | OC_SAT_ATTITUDE)) != 0;
    const int held_lateral = held || (p->mode == OC_MODE_M2 && (s->saturation & OC_SAT_LATERAL));
    int i;
    for (i = 0; i < 3; ++i) {
        if (i < 2 ? held_lateral : held) continue;
        s->integral_m_s2[i] = oc_clamp_r(s->integral_m_s2[i] + c->pos_ki_dt[i] * (ref->p_N[i] - m->p_N[i]),
                                         -p->integral_max_m_s2, p->integral_max_m_s2);
    }
}

/*
 * M2 position loop: the horizontal acceleration a_h is split into the fans' share, a_h capped at
 * lateral_accel_max (direction kept), and the tilt's share, the rest plus what the fans did not give at the
 * last tick ((1 - lateral_scale) of their share); the tilt's share sets the desired roll and pitch (the same
 * small-angle inverse as M1) on top of the commanded attitude. The force demand m (a_des - g e3) goes to the
 * attitude tick, which turns it into body axes with the attitude of that tick.
 */
static void m2_position(const oc_fc_params *p, const oc_fc_cache *c, oc_real a1, oc_real a2, oc_real cy, oc_real sy,
                        oc_fc_state *s)
{
    const oc_real g = p->gravity_m_s2, inv_g = c->inv_g, cap = p->lateral_accel_max_m_s2;
    /* the commanded attitude's own thrust tilt accelerates the vehicle sideways (the small-angle model of the
     * M1 inverse below): the fans hold it back as part of their share */
    const oc_real phc = p->attitude_cmd_rad[0], thc = p->attitude_cmd_rad[1];
    const oc_real c1 = -g * (cy * thc + sy * phc), c2 = -g * (sy * thc - cy * phc);
    oc_real h2, f1, f2, t1, t2;
    a1 -= c1;
    a2 -= c2;
    h2 = a1 * a1 + a2 * a2;
    f1 = a1;
    f2 = a2;
    if (h2 > cap * cap) {
        const oc_real k = cap / OC_SQRT(h2);
        f1 *= k;
        f2 *= k;
    }
    {
        /* what the fans gave at the last tick (lam outside [0, 1] only when rate windows force a lateral force) */
        const oc_real given = oc_clamp_r(s->lateral_scale, OC_R(0.0), OC_R(1.0));
        t1 = a1 - given * f1;
        t2 = a2 - given * f2;
    }
    s->euler_des_rad[0] =
        oc_clamp_r(p->attitude_cmd_rad[0] + (-sy * t1 + cy * t2) * inv_g, -p->tilt_max_rad, p->tilt_max_rad);
    s->euler_des_rad[1] =
        oc_clamp_r(p->attitude_cmd_rad[1] - (cy * t1 + sy * t2) * inv_g, -p->tilt_max_rad, p->tilt_max_rad);
    s->force_N[0] = p->mass_kg * s->a_des_N[0];
    s->force_N[1] = p->mass_kg * s->a_des_N[1];
    s->force_N[2] = p->mass_kg * (s->a_des_N[2] - p->gravity_m_s2);
    /* the fans' share low-passed at the servos' pace: they cannot follow a faster demand (the paper's 10 cm
     * position noise would otherwise keep them at their rate limit); what is filtered out goes nowhere */
    s->fan_force_N[0] += p->lateral_filter_gain * (p->mass_kg * f1 - s->fan_force_N[0]);
    s->fan_force_N[1] += p->lateral_filter_gain * (p->mass_kg * f2 - s->fan_force_N[1]);
}

/* The reference yaw seldom changes: its sine and cosine are kept (trigonometry is dear on the AVR). */
int oc_fc_heading_update(oc_real yaw_rad, oc_fc_state *s)
{
    if (s->yaw_cache_valid && s->yaw_ref_cached == yaw_rad) return 0;
    s->yaw_ref_cached = yaw_rad;
    s->cos_yaw_ref = OC_COS(yaw_rad);
    s->sin_yaw_ref = OC_SIN(yaw_rad);
    s->yaw_cache_valid = 1;
    return 1;
}

void oc_fc_position_update(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_reference *ref,
                           const oc_fc_measurement *m, oc_fc_state *s)
{
    const oc_real g = p->gravity_m_s2;
    /* the flight loop's held heading (oc_fc_state.heading_held), else the reference's */
    const oc_real yaw = s->heading_held && s->yaw_cache_valid ? s->yaw_ref_cached : ref->yaw_rad;
    oc_real a1, a2, thrust, cy, sy;
    int i;
    oc_fc_heading_update(yaw, s);
    cy = s->cos_yaw_ref;
    sy = s->sin_yaw_ref;
    for (i = 0; i < 3; ++i)
        s->a_des_N[i] =
            ref->a_N[i] + p->pos_kd[i] * (ref->v_N[i] - m->v_N[i]) + p->pos_kp[i] * (ref->p_N[i] - m->p_N[i]);
    if (p->integral) {
        integrate_position(p, c, ref, m, s);
        for (i = 0; i < 3; ++i) s->a_des_N[i] += s->integral_m_s2[i];
    }
    a1 = s->a_des_N[0];
    a2 = s->a_des_N[1];
    s->euler_des_rad[2] = yaw;
    if (p->mode == OC_MODE_M2) {
        m2_position(p, c, a1, a2, cy, sy, s);
        if (OC_LAW_ON_ROTATION(p->law)) {
            /* the held attitude plus the tilt's share, as a rotation; no feed-forward rates in M2 */
            oc_nl_rotation_from_euler(s->euler_des_rad[0], s->euler_des_rad[1], cy, sy, s->R_des);
            if (p->law == OC_LAW_QUATERNION) oc_nl_quat_from_rotation((const oc_real(*)[3])s->R_des, s->q_des);
        }
        return;
    }
    if (OC_LAW_ON_ROTATION(p->law)) {
        rotation_position(p, c, ref, cy, sy, s);
        if (p->law == OC_LAW_QUATERNION) oc_nl_quat_from_rotation((const oc_real(*)[3])s->R_des, s->q_des);
        return;
    }
    /* Small-angle inverse of eps1'' = -g (cos psi theta + sin psi phi), eps2'' = -g (sin psi theta - cos psi phi)
     * (M2 sets its own angles, the laws on the rotation a rotation). */
    {
        const oc_real inv_g = c->inv_g;
        s->euler_des_rad[0] = oc_clamp_r((-sy * a1 + cy * a2) * inv_g, -p->tilt_max_rad, p->tilt_max_rad);
        s->euler_des_rad[1] = oc_clamp_r(-(cy * a1 + sy * a2) * inv_g, -p->tilt_max_rad, p->tilt_max_rad);
    }
    /* eps3'' = g - U1 cos(phi) cos(theta) / m  (NED: positive a_des,z is downwards). */
    thrust = p->mass_kg * (g - s->a_des_N[2]);
    if (p->tilt_compensation) {
        oc_real tilt = m->tilt_cos;
        if (tilt < OC_R(0.5)) tilt = OC_R(0.5);
        thrust /= tilt;
    }
    s->U[0] = thrust > OC_R(0.0) ? thrust : OC_R(0.0);
}

void oc_fc_attitude_law(const oc_fc_params *p, const oc_real euler_des[3], const oc_real euler[3],
                        const oc_real omega_B[3], oc_real U234[3])
{
    oc_real err[3];
    int i;
    for (i = 0; i < 3; ++i) err[i] = euler[i] - euler_des[i];
    err[2] = oc_fc_wrap_pi(err[2]);
    switch (p->law) {
    case OC_LAW_LYAPUNOV:
        for (i = 0; i < 3; ++i) U234[i] = (-p->lyap_k_angle[i] * err[i] - p->lyap_k_rate[i] * omega_B[i]) / p->b[i];
        break;
    case OC_LAW_LQR: {
        /* The LQR state uses Euler-angle rates, from the body rates by the exact kinematics of section III. */
        const oc_real sr = OC_SIN(euler[0]), cr = OC_COS(euler[0]);
        const oc_real cp = OC_COS(euler[1]), tp = OC_TAN(euler[1]);
        const oc_real a = sr * omega_B[1] + cr * omega_B[2];
        oc_real x[6];
        int j;
        x[0] = err[0];
        x[1] = omega_B[0] + a * tp;
        x[2] = err[1];
        x[3] = cr * omega_B[1] - sr * omega_B[2];
        x[4] = err[2];
        x[5] = a / cp;
        for (i = 0; i < 3; ++i) {
            oc_real u = OC_R(0.0);
            for (j = 0; j < 6; ++j) u -= p->lqr_K[i][j] * x[j];
            U234[i] = u;
        }
        break;
    }
    default: /* OC_LAW_PD */
        for (i = 0; i < 3; ++i) U234[i] = -p->pd_kp[i] * err[i] - p->pd_kd[i] * omega_B[i];
        break;
    }
}

void oc_fc_rotation_law(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_state *s, const oc_fc_measurement *m,
                        oc_real U234[3])
{
    const oc_real *w = m->omega_B;
    oc_real e[3], ew[3], ww[3];
    int i;
    if (p->law == OC_LAW_GEOMETRIC) {
        /* e_W = W - E^T W_d with E = R_d^T R: the desired rates carried into the body axes */
        oc_real E[3][3];
        oc_nl_so3_error((const oc_real(*)[3])s->R_des, (const oc_real(*)[3])m->rot, e, E);
        for (i = 0; i < 3; ++i)
            ew[i] = w[i] - (E[0][i] * s->omega_des_B[0] + E[1][i] * s->omega_des_B[1] + E[2][i] * s->omega_des_B[2]);
    } else {
        /* the rate error in the desired axes (exact at zero attitude error, where the flight stacks take it) */
        oc_nl_quat_error(s->q_des, m->q, e);
        for (i = 0; i < 3; ++i) ew[i] = w[i] - s->omega_des_B[i];
    }
    for (i = 0; i < 3; ++i) {
        /* Bounded angular acceleration a (nl_accel_max > 0): the angle term becomes a rate demand shaped so
         * that the vehicle can stop at the target decelerating at a, w_d = -sgn(e) sqrt(2 a (|e| - a / 2k^2))
         * (k = k_angle / k_rate), linear -k e within |e| <= a / k^2 where it is exactly the law above (the
         * square-root controller of ArduPilot's attitude loop); without it a vehicle of little torque (the
         * fans: about 2 rad/s^2 here) spins through the target from a large upset. */
        const oc_real lin = c->nl_shape_lin[i], ae = OC_FABS(e[i]);
        if (c->nl_shape_2a[i] > OC_R(0.0) && ae > lin) {
            const oc_real wd = OC_SQRT(c->nl_shape_2a[i] * (ae - OC_R(0.5) * lin));
            /* k_rate (e_W - w_d) replaces k_angle e + k_rate e_W */
            ew[i] -= e[i] < OC_R(0.0) ? wd : -wd;
            e[i] = OC_R(0.0);
        }
    }
    ww[0] = w[1] * w[2];
    ww[1] = w[0] * w[2];
    ww[2] = w[0] * w[1];
    /* U = (-k_angle e - k_rate e_W + J^-1 (W x J W)) / b, the divisions folded into the cache */
    for (i = 0; i < 3; ++i) U234[i] = -c->nl_angle_u[i] * e[i] - c->nl_rate_u[i] * ew[i] + c->nl_coupling_u[i] * ww[i];
    /* Tilt before heading: the yaw torque comes from the central rotors' speed difference, whose thrust pushes an
     * upset vehicle further down; it fades with the tilt, cos(tilt) = R33, to nothing at and beyond 90 deg. */
    U234[2] *= oc_clamp_r(m->rot[2][2], OC_R(0.0), OC_R(1.0));
}

/* U1 of the laws on the rotation (M1 and M2): the force demand's part along the body's thrust axis. */
static oc_real thrust_on_body_axis(const oc_fc_measurement *m, const oc_fc_state *s)
{
    const oc_real Fz_B = m->rot[0][2] * s->force_N[0] + m->rot[1][2] * s->force_N[1] + m->rot[2][2] * s->force_N[2];
    return Fz_B < OC_R(0.0) ? -Fz_B : OC_R(0.0);
}

/* M2 attitude tick, with the attitude of this tick: the thrust U1 is the body z part of the whole force demand
 * (R^T F_N, as M1's tilt compensation), the fans' lateral force the body x, y part of their share (R^T F_fan);
 * the tilt supplies the rest. Then the tilt allocation of the whole wrench, or, in the flight step (tilt_held), the
 * speeds at the angles of the last servo frame (the frame task gives the fans their lateral force). */
static void m2_attitude(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_measurement *m, oc_fc_state *s)
{
    oc_tilt_result r;
    int i;
    s->U[0] = thrust_on_body_axis(m, s);
    for (i = 0; i < 2; ++i) s->f_lat_B[i] = m->rot[0][i] * s->fan_force_N[0] + m->rot[1][i] * s->fan_force_N[1];
    if (s->tilt_held) {
        s->allocation_fitted = oc_tilt_speeds(&p->alloc, &c->alloc, &s->tilt, s->U,
                                              !(s->saturation & (OC_SAT_THRUST | OC_SAT_ATTITUDE)), &r);
    } else {
        oc_tilt_solve(&p->tilt, &c->tilt, &p->alloc, &c->alloc, &s->tilt, s->U, s->f_lat_B, &r);
        s->allocation_fitted = !(r.saturation & (OC_SAT_THRUST | OC_SAT_ATTITUDE));
    }
    for (i = 0; i < 5; ++i) s->rotor_speed_rad_s[i] = r.rotor_speed_rad_s[i];
    for (i = 0; i < 3; ++i) s->fan_angle_rad[i] = r.fan_angle_rad[i];
    s->lateral_scale = r.lateral_scale;
    s->saturation = r.saturation;
}

void oc_fc_attitude_update(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_measurement *m, oc_fc_state *s)
{
    oc_alloc_result r;
    int i;
    OC_FC_PART(OC_PART_LAW);
    if (OC_LAW_ON_ROTATION(p->law)) {
        oc_fc_rotation_law(p, c, s, m, s->U + 1);
        if (p->mode == OC_MODE_M1) s->U[0] = thrust_on_body_axis(m, s);
    } else {
        oc_fc_attitude_law(p, s->euler_des_rad, m->euler_rad, m->omega_B, s->U + 1);
    }
    OC_FC_PART(OC_PART_ALLOCATION);
    if (p->mode == OC_MODE_M2) {
        m2_attitude(p, c, m, s);
        return;
    }
    /* after a tick saturated in thrust or attitude, straight to the allocation's bounds (the next is likely
     * saturated too: oc_alloc_solve_normalised_try) */
    s->allocation_fitted =
        oc_alloc_solve_try(&p->alloc, &c->alloc, s->U, !(s->saturation & (OC_SAT_THRUST | OC_SAT_ATTITUDE)), &r);
    for (i = 0; i < 5; ++i) s->rotor_speed_rad_s[i] = r.rotor_speed_rad_s[i];
    s->saturation = r.saturation;
}

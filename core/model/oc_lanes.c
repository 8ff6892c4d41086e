#include "oc_lanes.h"
#include "oc_simd.h"
#include "oc_ground.h"
#include "oc_power.h"
#include <math.h>
#include <string.h>

#define L OC_LANES

static void scatter_axes(oc_lanes_work *w, int l)
{
    const oc_axes_cache *m = &w->axes[l];
    int i, k;
    for (k = 0; k < 6; ++k)
        for (i = 0; i < 5; ++i) w->E[k][i][l] = m->E[k][i];
    for (i = 0; i < 5; ++i)
        for (k = 0; k < 3; ++k) {
            w->h[i][k][l] = 0.0;
            w->axis[i][k][l] = m->axis_B[i][k];
        }
    for (i = 0; i < m->n_h; ++i)
        for (k = 0; k < 3; ++k) w->h[m->h_rotor[i]][k][l] = m->h_coeff[i][k];
    for (k = 0; k < 3; ++k) w->fan_angle[k][l] = m->fan_angle_rad[k];
}

void oc_lanes_set_vehicle(oc_lanes_params *lp, oc_lanes_work *w, int l, const oc_vehicle_params *p,
                          const oc_vehicle_cache *c)
{
    int i;
    lp->inv_mass[l] = c->inv_mass;
    lp->gravity[l] = p->gravity_m_s2;
    lp->inertia_diff[0][l] = p->inertia_kg_m2[2] - p->inertia_kg_m2[1];
    lp->inertia_diff[1][l] = p->inertia_kg_m2[0] - p->inertia_kg_m2[2];
    lp->inertia_diff[2][l] = p->inertia_kg_m2[1] - p->inertia_kg_m2[0];
    for (i = 0; i < 3; ++i) lp->inv_inertia[i][l] = c->inv_inertia[i];
    for (i = 0; i < 5; ++i) lp->inv_motor_tau[i][l] = c->inv_motor_time_constant[i];
    lp->inv_servo_tau[l] = c->inv_servo_time_constant;
    lp->servo_rate_max[l] = p->servo_rate_max_rad_s;
    lp->gear_k[l] = p->gear_stiffness_n_m;
    lp->gear_c[l] = p->gear_damping_n_s_m;
    lp->gear_mu[l] = p->gear_friction_coeff;
    lp->gear_tilt_k[l] = p->gear_tilt_stiffness_nm_rad;
    lp->gear_tilt_c[l] = p->gear_tilt_damping_nm_s_rad;
    lp->inv_weight[l] = 1.0 / (p->mass_kg * p->gravity_m_s2);
    for (i = 0; i < 5; ++i) lp->moment_coeff[i][l] = p->moment_coeff_nm_s2[i];
    lp->battery_cells[l] = p->battery_cells;
    lp->cell_full_v[l] = p->battery_cell_full_v;
    lp->cell_empty_v[l] = p->battery_cell_empty_v;
    lp->battery_capacity_c[l] = p->battery_capacity_c;
    lp->battery_resistance_ohm[l] = p->battery_resistance_ohm;
    lp->drive_efficiency[l] = p->drive_efficiency;
    for (i = 0; i < 3; ++i) lp->half_rho_cda[i][l] = c->half_rho_cda[i];
    for (i = 0; i < 5; ++i) {
        int k;
        lp->rotor_drag[i][l] = p->rotor_drag_kg[i];
        for (k = 0; k < 3; ++k) lp->rotor_pos[i][k][l] = c->rotor_pos_B_m[i][k];
    }
    w->vehicle[l] = p;
    w->cache[l] = c;
    w->axes[l].valid = 0;
    {
        const double zero[3] = {0.0, 0.0, 0.0};
        oc_axes_cache_update(p, c, zero, &w->axes[l]);
    }
    scatter_axes(w, l);
}

/* Whether any lane's fans will move over the next step: they stay exactly where they are (zero rate at every
 * RK4 stage) when each angle equals its saturated command and its cached angle. */
OC_INLINE int fans_moving(const oc_lanes_work *w, const oc_lanes_inputs *in, const double x[OC_NX_PLANT][L],
                          const int n)
{
    int l, i, moving = 0;
    for (i = 0; i < 3; ++i)
        for (l = 0; l < n; ++l) moving |= x[OC_X_FAN + i][l] != in->cmd[5 + i][l];
    /* (the cached angles in lanes: read from each lane's oc_axes_cache they would take 8 % of the plant's time) */
    for (i = 0; i < 3; ++i)
        for (l = 0; l < n; ++l) moving |= x[OC_X_FAN + i][l] != w->fan_angle[i][l];
    return moving;
}

/* Brings each lane's effectiveness up to date with its fan angles (a no-op while the fans stay put). */
static void update_geometry(oc_lanes_work *w, const double x[OC_NX_PLANT][L], int n)
{
    int l;
    for (l = 0; l < n; ++l) {
        oc_axes_cache *m = &w->axes[l];
        const double a0 = x[OC_X_FAN][l], a1 = x[OC_X_FAN + 1][l], a2 = x[OC_X_FAN + 2][l];
        if (m->fan_angle_rad[0] == a0 && m->fan_angle_rad[1] == a1 && m->fan_angle_rad[2] == a2) continue;
        {
            const double a[3] = {a0, a1, a2};
            oc_axes_cache_update(w->vehicle[l], w->cache[l], a, m);
        }
        scatter_axes(w, l);
    }
}

/* The rotors' wrench E Omega^2 (rows 0-5) and angular momentum sum s_i J_i d_i Omega_i (rows 6-8) at the lanes'
 * rotor speeds, into w->rotor: apart from the rest of the derivative so that a step whose rotors are settled
 * computes it once for its four stages (the same speeds and geometry give the same bits). */
OC_INLINE void rotor_wrench(oc_lanes_work *restrict w, const double (*restrict x)[L], const int n)
{
    int l;
    for (l = 0; l < n; ++l) {
        /* Written out over the five rotors: inner loops would keep GCC -O2 from vectorising the lane loop. */
        const double o0 = x[OC_X_ROTOR][l], o1 = x[OC_X_ROTOR + 1][l], o2 = x[OC_X_ROTOR + 2][l],
                     o3 = x[OC_X_ROTOR + 3][l], o4 = x[OC_X_ROTOR + 4][l];
        const double s0 = o0 * o0, s1 = o1 * o1, s2 = o2 * o2, s3 = o3 * o3, s4 = o4 * o4;
#define OC_WRENCH_ROW(k)                                                                                               \
    fma(w->E[k][4][l], s4, fma(w->E[k][3][l], s3, fma(w->E[k][2][l], s2, fma(w->E[k][1][l], s1, w->E[k][0][l] * s0))))
        w->rotor[0][l] = OC_WRENCH_ROW(0);
        w->rotor[1][l] = OC_WRENCH_ROW(1);
        w->rotor[2][l] = OC_WRENCH_ROW(2);
        w->rotor[3][l] = OC_WRENCH_ROW(3);
        w->rotor[4][l] = OC_WRENCH_ROW(4);
        w->rotor[5][l] = OC_WRENCH_ROW(5);
#undef OC_WRENCH_ROW
#define OC_MOMENTUM(k)                                                                                                 \
    fma(w->h[4][k][l], o4, fma(w->h[3][k][l], o3, fma(w->h[2][k][l], o2, fma(w->h[1][k][l], o1, w->h[0][k][l] * o0))))
        w->rotor[6][l] = OC_MOMENTUM(0);
        w->rotor[7][l] = OC_MOMENTUM(1);
        w->rotor[8][l] = OC_MOMENTUM(2);
#undef OC_MOMENTUM
    }
}

/* The per-lane physics, straight-line over lanes (the compiler vectorises the l loop), with the rotors' wrench of
 * rotor_wrench. */
OC_INLINE void derivative_kernel(const oc_lanes_params *restrict lp, const oc_lanes_work *restrict w,
                                 const oc_lanes_inputs *restrict in, int stage, const int n, const int aero,
                                 const int ground, const double (*restrict x)[L], double (*restrict xdot)[L])
{
    const double(*d)[L] = in->dist[stage];
    int l;
    for (l = 0; l < n; ++l) {
        const double qw = x[OC_X_QUAT][l], qx = x[OC_X_QUAT + 1][l], qy = x[OC_X_QUAT + 2][l], qz = x[OC_X_QUAT + 3][l];
        const double wx = x[OC_X_RATE][l], wy = x[OC_X_RATE + 1][l], wz = x[OC_X_RATE + 2][l];
        const double vx = x[OC_X_VEL][l], vy = x[OC_X_VEL + 1][l], vz = x[OC_X_VEL + 2][l];
        const double z = x[OC_X_POS + 2][l];
        const double o0 = x[OC_X_ROTOR][l], o1 = x[OC_X_ROTOR + 1][l], o2 = x[OC_X_ROTOR + 2][l],
                     o3 = x[OC_X_ROTOR + 3][l], o4 = x[OC_X_ROTOR + 4][l]; /* (for the drag) */
        const double hx = w->rotor[6][l], hy = w->rotor[7][l], hz = w->rotor[8][l];
        double fB0, fB1, fB2, tB0, tB1, tB2, fN0, fN1, fN2;
        double normal, contact, scale, load, g0, g1, g2;
        /* -omega x h: what spinning rotors on a turning body exert. */
        fB0 = w->rotor[0][l];
        fB1 = w->rotor[1][l];
        fB2 = w->rotor[2][l];
        tB0 = w->rotor[3][l] - fma(wy, hz, -(wz * hy));
        tB1 = w->rotor[4][l] - fma(wz, hx, -(wx * hz));
        tB2 = w->rotor[5][l] - fma(wx, hy, -(wy * hx));
        if (aero) {
            /* Drag (oc_aero.c): airspeed in body axes, R^T (v - w) = a - qw t + u x t with t = 2 u x a. */
            const double ax = vx - in->wind[0][l], ay = vy - in->wind[1][l], az = vz - in->wind[2][l];
            const double tx = 2.0 * (qy * az - qz * ay), ty = 2.0 * (qz * ax - qx * az), tz = 2.0 * (qx * ay - qy * ax);
            const double b0 = ax - qw * tx + (qy * tz - qz * ty);
            const double b1 = ay - qw * ty + (qz * tx - qx * tz);
            const double b2 = az - qw * tz + (qx * ty - qy * tx);
            const double speed = sqrt(b0 * b0 + b1 * b1 + b2 * b2);
            double f0 = -speed * lp->half_rho_cda[0][l] * b0, f1 = -speed * lp->half_rho_cda[1][l] * b1,
                   f2 = -speed * lp->half_rho_cda[2][l] * b2, m0 = 0.0, m1 = 0.0, m2 = 0.0;
            /* rotor i's H-force at its position (written out over the rotors, as above) */
#define OC_ROTOR_DRAG(i, o)                                                                                            \
    {                                                                                                                  \
        const double d0 = w->axis[i][0][l], d1 = w->axis[i][1][l], d2 = w->axis[i][2][l];                              \
        const double along = b0 * d0 + b1 * d1 + b2 * d2, k_i = -lp->rotor_drag[i][l] * (o);                           \
        const double e0 = k_i * (b0 - along * d0), e1 = k_i * (b1 - along * d1), e2 = k_i * (b2 - along * d2);         \
        const double r0 = lp->rotor_pos[i][0][l], r1 = lp->rotor_pos[i][1][l], r2 = lp->rotor_pos[i][2][l];            \
        f0 += e0;                                                                                                      \
        f1 += e1;                                                                                                      \
        f2 += e2;                                                                                                      \
        m0 += r1 * e2 - r2 * e1;                                                                                       \
        m1 += r2 * e0 - r0 * e2;                                                                                       \
        m2 += r0 * e1 - r1 * e0;                                                                                       \
    }
            OC_ROTOR_DRAG(0, o0)
            OC_ROTOR_DRAG(1, o1)
            OC_ROTOR_DRAG(2, o2)
            OC_ROTOR_DRAG(3, o3)
            OC_ROTOR_DRAG(4, o4)
#undef OC_ROTOR_DRAG
            fB0 += f0;
            fB1 += f1;
            fB2 += f2;
            tB0 += m0;
            tB1 += m1;
            tB2 += m2;
        }

        /* Ground contact (oc_ground.c), as a select: contact is the normal force, 0 off the ground. */
        normal = fma(lp->gear_k[l], z, lp->gear_c[l] * vz);
        contact = ((z > 0.0) & (normal > 0.0)) ? normal : 0.0;
        /* (ground 0: no lane touches it, contact is +0 in all and so is this, without the root and the division) */
        scale = ground ? lp->gear_mu[l] * contact /
                             sqrt(fma(vx, vx, fma(vy, vy, OC_GROUND_FRICTION_REG_M_S * OC_GROUND_FRICTION_REG_M_S)))
                       : 0.0;
        load = contact * lp->inv_weight[l];
        load = load > 1.0 ? 1.0 : load;
        /* R^T e3: NED down in the body frame, the third row of R(q). */
        {
            const double dx = 2.0 * (qx * qz - qw * qy), dy = 2.0 * (qy * qz + qw * qx);
            g0 = load * (-lp->gear_tilt_k[l] * dy - lp->gear_tilt_c[l] * wx);
            g1 = load * (lp->gear_tilt_k[l] * dx - lp->gear_tilt_c[l] * wy);
            g2 = load * (-lp->gear_tilt_c[l] * wz);
        }

        /* f_N = R(q) f_B: v + 2 w (u x v) + 2 u x (u x v). */
        {
            const double tx = 2.0 * fma(qy, fB2, -(qz * fB1));
            const double ty = 2.0 * fma(qz, fB0, -(qx * fB2));
            const double tz = 2.0 * fma(qx, fB1, -(qy * fB0));
            fN0 = fma(qw, tx, fB0) + fma(qy, tz, -(qz * ty));
            fN1 = fma(qw, ty, fB1) + fma(qz, tx, -(qx * tz));
            fN2 = fma(qw, tz, fB2) + fma(qx, ty, -(qy * tx));
        }
        xdot[OC_X_POS][l] = vx;
        xdot[OC_X_POS + 1][l] = vy;
        xdot[OC_X_POS + 2][l] = vz;
        xdot[OC_X_VEL][l] = (fN0 + fma(-scale, vx, d[0][l])) * lp->inv_mass[l];
        xdot[OC_X_VEL + 1][l] = (fN1 + fma(-scale, vy, d[1][l])) * lp->inv_mass[l];
        xdot[OC_X_VEL + 2][l] = fma(fN2 + (-contact + d[2][l]), lp->inv_mass[l], lp->gravity[l]);

        xdot[OC_X_QUAT][l] = 0.5 * fma(-qz, wz, fma(-qy, wy, -(qx * wx)));
        xdot[OC_X_QUAT + 1][l] = 0.5 * fma(-qz, wy, fma(qy, wz, qw * wx));
        xdot[OC_X_QUAT + 2][l] = 0.5 * fma(-qx, wz, fma(qz, wx, qw * wy));
        xdot[OC_X_QUAT + 3][l] = 0.5 * fma(-qy, wx, fma(qx, wy, qw * wz));

        xdot[OC_X_RATE][l] = fma(-lp->inertia_diff[0][l] * wy, wz, tB0 + (g0 + d[3][l])) * lp->inv_inertia[0][l];
        xdot[OC_X_RATE + 1][l] = fma(-lp->inertia_diff[1][l] * wz, wx, tB1 + (g1 + d[4][l])) * lp->inv_inertia[1][l];
        xdot[OC_X_RATE + 2][l] = fma(-lp->inertia_diff[2][l] * wx, wy, tB2 + (g2 + d[5][l])) * lp->inv_inertia[2][l];
    }
}

/* Whether some lane touches the ground at state x: the kernel's own test, ahead of it. */
OC_INLINE int any_contact(const oc_lanes_params *restrict lp, const double (*restrict x)[L], const int n)
{
    int l, any = 0;
    for (l = 0; l < n; ++l) {
        const double z = x[OC_X_POS + 2][l], normal = fma(lp->gear_k[l], z, lp->gear_c[l] * x[OC_X_VEL + 2][l]);
        any |= (z > 0.0) & (normal > 0.0);
    }
    return any;
}

/* The derivative with the ground's friction only where some lane touches it: airborne, the friction's square root
 * and division (a tenth of the plant's time) are skipped, and its zero is exactly the one they give. */
OC_INLINE void derivative_lanes(const oc_lanes_params *restrict lp, const oc_lanes_work *restrict w,
                                const oc_lanes_inputs *restrict in, int stage, const int n, const int aero,
                                const double (*restrict x)[L], double (*restrict xdot)[L])
{
    if (any_contact(lp, x, n)) derivative_kernel(lp, w, in, stage, n, aero, 1, x, xdot);
    else derivative_kernel(lp, w, in, stage, n, aero, 0, x, xdot);
}

/* The actuators' rates: first-order rotor lags and rate-limited fan servos toward the held commands. */
OC_INLINE void actuator_rates(const oc_lanes_params *restrict lp, const oc_lanes_inputs *restrict in, const int n,
                              const double (*restrict x)[L], double (*restrict xdot)[L])
{
    int l;
    for (l = 0; l < n; ++l) {
        const double o0 = x[OC_X_ROTOR][l], o1 = x[OC_X_ROTOR + 1][l], o2 = x[OC_X_ROTOR + 2][l],
                     o3 = x[OC_X_ROTOR + 3][l], o4 = x[OC_X_ROTOR + 4][l];
        xdot[OC_X_ROTOR][l] = (in->cmd[0][l] - o0) * lp->inv_motor_tau[0][l];
        xdot[OC_X_ROTOR + 1][l] = (in->cmd[1][l] - o1) * lp->inv_motor_tau[1][l];
        xdot[OC_X_ROTOR + 2][l] = (in->cmd[2][l] - o2) * lp->inv_motor_tau[2][l];
        xdot[OC_X_ROTOR + 3][l] = (in->cmd[3][l] - o3) * lp->inv_motor_tau[3][l];
        xdot[OC_X_ROTOR + 4][l] = (in->cmd[4][l] - o4) * lp->inv_motor_tau[4][l];
        {
            const double rmax = lp->servo_rate_max[l], inv_tau = lp->inv_servo_tau[l];
            double r0 = (in->cmd[5][l] - x[OC_X_FAN][l]) * inv_tau;
            double r1 = (in->cmd[6][l] - x[OC_X_FAN + 1][l]) * inv_tau;
            double r2 = (in->cmd[7][l] - x[OC_X_FAN + 2][l]) * inv_tau;
            r0 = r0 < -rmax ? -rmax : (r0 > rmax ? rmax : r0);
            r1 = r1 < -rmax ? -rmax : (r1 > rmax ? rmax : r1);
            r2 = r2 < -rmax ? -rmax : (r2 > rmax ? rmax : r2);
            xdot[OC_X_FAN][l] = r0;
            xdot[OC_X_FAN + 1][l] = r1;
            xdot[OC_X_FAN + 2][l] = r2;
        }
    }
}

void oc_lanes_derivative(const oc_lanes_params *lp, oc_lanes_work *w, const oc_lanes_inputs *in, int stage,
                         const double x[OC_NX_PLANT][OC_LANES], double xdot[OC_NX_PLANT][OC_LANES])
{
    update_geometry(w, x, L);
    rotor_wrench(w, x, L);
    if (in->aero) derivative_lanes(lp, w, in, stage, L, 1, x, xdot);
    else derivative_lanes(lp, w, in, stage, L, 0, x, xdot);
    actuator_rates(lp, in, L, x, xdot);
}

/* Whether every lane's rotors and fans sit exactly at their held commands: their rates are then exactly zero at
 * every RK4 stage, and the step leaves them where they are (ideal actuators between attitude ticks, always). */
OC_INLINE int actuators_settled(const oc_lanes_inputs *in, const double x[OC_NX_PLANT][L], const int n)
{
    int l, i, off = 0;
    for (i = 0; i < OC_LANE_NCMD; ++i)
        for (l = 0; l < n; ++l) off |= x[OC_X_ROTOR + i][l] != in->cmd[i][l];
    return !off;
}

/* xs = x + h k, over the first nx states and every lane. */
OC_INLINE void stage_state(const double (*restrict x)[L], const double (*restrict k)[L], double h,
                           double (*restrict xs)[L], int nx, const int n)
{
    int i, l;
    for (i = 0; i < nx; ++i)
        for (l = 0; l < n; ++l) xs[i][l] = fma(h, k[i][l], x[i][l]);
}

OC_INLINE void step_lanes(const oc_lanes_params *restrict lp, oc_lanes_work *restrict w,
                          const oc_lanes_inputs *restrict in, double dt, double x[restrict OC_NX_PLANT][OC_LANES],
                          const int n, const int aero)
{
    const double h2 = 0.5 * dt, h6 = dt / 6.0;
    double(*k1)[L] = w->k[0], (*k2)[L] = w->k[1], (*k3)[L] = w->k[2], (*k4)[L] = w->k[3];
    double(*xs)[L] = w->xs;
    const int moving = fans_moving(w, in, (const double(*)[L])x, n);
    /* Settled actuators (ideal ones between attitude ticks, the common case) stay out of the stages and the
     * combination: their rows of xs are x's, and x + h 0 is x; the geometry and the rotors' wrench are then those of
     * the step's start at every stage. Otherwise every state moves, as written. */
    const int settled = actuators_settled(in, (const double(*)[L])x, n);
    const int nx = settled ? OC_NX_BODY : OC_NX_PLANT;
    int i, l;
    if (settled)
        for (i = OC_NX_BODY; i < OC_NX_PLANT; ++i)
            for (l = 0; l < n; ++l) xs[i][l] = x[i][l];
    if (moving) update_geometry(w, (const double(*)[L])x, n);
    rotor_wrench(w, (const double(*)[L])x, n); /* settled: the wrench of all four stages */
    derivative_lanes(lp, w, in, 0, n, aero, (const double(*)[L])x, k1);
    if (!settled) actuator_rates(lp, in, n, (const double(*)[L])x, k1);
    stage_state((const double(*)[L])x, (const double(*)[L])k1, h2, xs, nx, n);
    if (!settled) {
        if (moving) update_geometry(w, (const double(*)[L])xs, n);
        rotor_wrench(w, (const double(*)[L])xs, n);
    }
    derivative_lanes(lp, w, in, 1, n, aero, (const double(*)[L])xs, k2);
    if (!settled) actuator_rates(lp, in, n, (const double(*)[L])xs, k2);
    stage_state((const double(*)[L])x, (const double(*)[L])k2, h2, xs, nx, n);
    if (!settled) {
        if (moving) update_geometry(w, (const double(*)[L])xs, n);
        rotor_wrench(w, (const double(*)[L])xs, n);
    }
    derivative_lanes(lp, w, in, 1, n, aero, (const double(*)[L])xs, k3);
    if (!settled) actuator_rates(lp, in, n, (const double(*)[L])xs, k3);
    stage_state((const double(*)[L])x, (const double(*)[L])k3, dt, xs, nx, n);
    if (!settled) {
        if (moving) update_geometry(w, (const double(*)[L])xs, n);
        rotor_wrench(w, (const double(*)[L])xs, n);
    }
    derivative_lanes(lp, w, in, 2, n, aero, (const double(*)[L])xs, k4);
    if (!settled) actuator_rates(lp, in, n, (const double(*)[L])xs, k4);
    for (i = 0; i < nx; ++i)
        for (l = 0; l < n; ++l) x[i][l] = fma(h6, k1[i][l] + 2.0 * (k2[i][l] + k3[i][l]) + k4[i][l], x[i][l]);
    for (l = 0; l < n; ++l) {
        const double q0 = x[OC_X_QUAT][l], q1 = x[OC_X_QUAT + 1][l], q2 = x[OC_X_QUAT + 2][l], q3 = x[OC_X_QUAT + 3][l];
        const double inv = 1.0 / sqrt(fma(q3, q3, fma(q2, q2, fma(q1, q1, q0 * q0))));
        x[OC_X_QUAT][l] = q0 * inv;
        x[OC_X_QUAT + 1][l] = q1 * inv;
        x[OC_X_QUAT + 2][l] = q2 * inv;
        x[OC_X_QUAT + 3][l] = q3 * inv;
    }
}

OC_SIMD_CLONES
void oc_lanes_step(const oc_lanes_params *restrict lp, oc_lanes_work *restrict w, const oc_lanes_inputs *restrict in,
                   double dt, double x[restrict OC_NX_PLANT][OC_LANES], int n)
{
    /* aero a constant in each instance: without wind the drag's code is not there at all */
    if (n == 1) {
        if (in->aero) step_lanes(lp, w, in, dt, x, 1, 1);
        else step_lanes(lp, w, in, dt, x, 1, 0);
    } else {
        if (in->aero) step_lanes(lp, w, in, dt, x, L, 1);
        else step_lanes(lp, w, in, dt, x, L, 0);
    }
}

OC_INLINE int64_t flagged_lanes(const double x[restrict OC_NX_PLANT][OC_LANES], double strike_m_s,
                                int64_t flags[restrict OC_LANES], const int n)
{
    int64_t any = 0; /* 64-bit flags: one integer width beside the doubles, so that the loop vectorises */
    int l;
    for (l = 0; l < n; ++l) {
        const double z = x[OC_X_POS + 2][l];
        const int64_t bad = !(fabs(z) < 1e6) | (x[OC_X_QUAT][l] != x[OC_X_QUAT][l]);
        const int64_t strike = (z > 0.0) & (x[OC_X_VEL + 2][l] > strike_m_s);
        flags[l] = bad * OC_LANE_NOT_FINITE | strike * OC_LANE_STRIKE;
        any |= flags[l];
    }
    return any;
}

OC_SIMD_CLONES
int oc_lanes_flagged(const double x[restrict OC_NX_PLANT][OC_LANES], double strike_m_s,
                     int64_t flags[restrict OC_LANES], int n)
{
    return (n == 1 ? flagged_lanes(x, strike_m_s, flags, 1) : flagged_lanes(x, strike_m_s, flags, L)) != 0;
}

OC_INLINE void battery_lanes(const oc_lanes_params *restrict lp, const double x[restrict OC_NX_PLANT][OC_LANES],
                             double dt, oc_lanes_battery *restrict b, const int n)
{
    int l;
    for (l = 0; l < n; ++l) {
        const double o0 = x[OC_X_ROTOR][l], o1 = x[OC_X_ROTOR + 1][l], o2 = x[OC_X_ROTOR + 2][l],
                     o3 = x[OC_X_ROTOR + 3][l], o4 = x[OC_X_ROTOR + 4][l];
        /* shaft power: sum of kM Omega^3 (written out, so that the lane loop vectorises) */
        const double power = lp->moment_coeff[0][l] * o0 * o0 * o0 + lp->moment_coeff[1][l] * o1 * o1 * o1 +
                             lp->moment_coeff[2][l] * o2 * o2 * o2 + lp->moment_coeff[3][l] * o3 * o3 * o3 +
                             lp->moment_coeff[4][l] * o4 * o4 * o4;
        double frac = b->charge_used_c[l] / lp->battery_capacity_c[l], v_oc, cur, most, left, used, u;
        frac = frac > 1.0 ? 1.0 : frac;
        v_oc = lp->battery_cells[l] * (lp->cell_full_v[l] - (lp->cell_full_v[l] - lp->cell_empty_v[l]) * frac);
        /* the knee over the last OC_BATTERY_TAIL (a select: the lane loop stays branch-free) */
        u = (frac - (1.0 - OC_BATTERY_TAIL)) / OC_BATTERY_TAIL;
        v_oc = frac > 1.0 - OC_BATTERY_TAIL ? v_oc * (1.0 - u * u) : v_oc;
        v_oc = v_oc < 0.0 ? 0.0 : v_oc;
        cur = power / (lp->drive_efficiency[l] * (v_oc > 0.0 ? v_oc : 1.0));
        most = v_oc > 0.0 ? v_oc / (2.0 * lp->battery_resistance_ohm[l]) : 0.0;
        left = (lp->battery_capacity_c[l] - b->charge_used_c[l]) / dt; /* what the charge left gives over dt */
        most = most > left ? left : most;
        b->limited[l] = cur > most ? 1.0 : 0.0;
        cur = cur > most ? most : cur;
        b->voltage_v[l] = v_oc - lp->battery_resistance_ohm[l] * cur;
        b->current_a[l] = cur;
        used = b->charge_used_c[l] + cur * dt;
        b->charge_used_c[l] = used > lp->battery_capacity_c[l] ? lp->battery_capacity_c[l] : used;
    }
}

OC_SIMD_CLONES
void oc_lanes_battery_step(const oc_lanes_params *restrict lp, const double x[restrict OC_NX_PLANT][OC_LANES],
                           double dt, oc_lanes_battery *restrict b, int n)
{
    if (n == 1) battery_lanes(lp, x, dt, b, 1);
    else battery_lanes(lp, x, dt, b, L);
}

static void disturbance_plan(oc_lanes_disturbance *ld);

void oc_lanes_disturbance_set(oc_lanes_disturbance *ld, int l, const oc_disturbance *d)
{
    int j;
    for (j = 0; j < 12; ++j) {
        const double a = d ? d->amplitude[j / 2][j % 2] : 0.0;
        ld->amp[j][l] = a;
        ld->omega[j][l] = a != 0.0 ? d->omega_rad_s[j / 2][j % 2] : 0.0;
        ld->phase[j][l] = a != 0.0 ? d->phase_rad[j / 2][j % 2] : 0.0;
        ld->sin_now[j][l] = 0.0;
        ld->cos_now[j][l] = 1.0;
        ld->cos_half[j][l] = 1.0;
        ld->sin_half[j][l] = 0.0;
    }
    disturbance_plan(ld);
    ld->h = 0.0;
    ld->next_step = -1;
}

/* The terms' sharing and the plan of the sums, from every lane's terms. */
static void disturbance_plan(oc_lanes_disturbance *ld)
{
    int j;
    for (j = 0; j < 12; ++j) {
        int m;
        ld->active[j] = 0;
        for (m = 0; m < L; ++m) ld->active[j] |= ld->amp[j][m] != 0.0;
    }
    /* A term takes its sine from an earlier one with the same frequency and phase in every lane it acts in. */
    for (j = 0; j < 12; ++j) {
        int k, m;
        ld->source[j] = j;
        if (!ld->active[j]) continue;
        for (k = 0; k < j; ++k) {
            int same = ld->active[k] && ld->source[k] == k;
            for (m = 0; m < L && same; ++m)
                if (ld->amp[j][m] != 0.0 && (ld->omega[k][m] != ld->omega[j][m] || ld->phase[k][m] != ld->phase[j][m]))
                    same = 0;
            if (same) {
                ld->source[j] = k;
                break;
            }
        }
    }
    /* The plan: each distinct sine once; a channel whose two terms read the same sines with the same amplitudes as
     * an earlier computed one's, in every lane, copies its sums (the paper's three force channels are one, and its
     * three torque channels). */
    ld->n_sines = ld->n_sums = ld->n_copies = ld->reads_zero = 0;
    for (j = 0; j < 12; ++j)
        if (ld->active[j] && ld->source[j] == j) ld->sine[ld->n_sines++] = j;
    for (j = 0; j < 6; ++j) {
        int q, m, t, row[2], from = -1;
        for (t = 0; t < 2; ++t) row[t] = ld->active[2 * j + t] ? ld->source[2 * j + t] : 12;
        for (q = 0; q < ld->n_sums && from < 0; ++q) {
            int same = 1;
            for (t = 0; t < 2 && same; ++t) {
                same = ld->sum_sine[q][t] == row[t];
                for (m = 0; m < L && same; ++m) same = ld->amp[2 * j + t][m] == ld->amp[ld->sum_term[q][t]][m];
            }
            if (same) from = ld->sum_channel[q];
        }
        if (from >= 0) {
            ld->copy_to[ld->n_copies] = j;
            ld->copy_from[ld->n_copies++] = from;
        } else {
            ld->sum_channel[ld->n_sums] = j;
            for (t = 0; t < 2; ++t) {
                ld->sum_sine[ld->n_sums][t] = row[t];
                ld->sum_term[ld->n_sums][t] = 2 * j + t;
            }
            ++ld->n_sums;
            ld->reads_zero |= row[0] == 12 || row[1] == 12;
        }
    }
}

void oc_lanes_disturbance_move(oc_lanes_disturbance *dst, int c, const oc_lanes_disturbance *src, int a)
{
    int j, m;
    /* dst's terms that took their sines from others hold them themselves first: the new plan may compute them */
    for (j = 0; j < 12; ++j)
        if (dst->active[j] && dst->source[j] != j)
            for (m = 0; m < L; ++m) {
                dst->sin_now[j][m] = dst->sin_now[dst->source[j]][m];
                dst->cos_now[j][m] = dst->cos_now[dst->source[j]][m];
            }
    for (j = 0; j < 12; ++j) {
        /* a term whose sine src took from another's carries that one's (the same w and phi: the same values) */
        const int from = src->active[j] ? src->source[j] : j;
        dst->amp[j][c] = src->amp[j][a];
        dst->omega[j][c] = src->omega[j][a];
        dst->phase[j][c] = src->phase[j][a];
        dst->cos_half[j][c] = src->cos_half[j][a];
        dst->sin_half[j][c] = src->sin_half[j][a];
        dst->sin_now[j][c] = src->sin_now[from][a];
        dst->cos_now[j][c] = src->cos_now[from][a];
    }
    disturbance_plan(dst);
}

OC_INLINE void disturbance_lanes(oc_lanes_disturbance *restrict ld, long k, double h,
                                 double dist[restrict 3][6][OC_LANES], const int n)
{
    double sv[13][3][L];
    int j, l, s, q;
    if (ld->h != h) {
        for (j = 0; j < 12; ++j)
            for (l = 0; l < n; ++l) {
                ld->cos_half[j][l] = cos(0.5 * h * ld->omega[j][l]);
                ld->sin_half[j][l] = sin(0.5 * h * ld->omega[j][l]);
            }
        ld->h = h;
        ld->next_step = -1;
    }
    if (k != ld->next_step || k % OC_LANES_REANCHOR == 0) {
        const double t = (double)k * h;
        for (q = 0; q < ld->n_sines; ++q)
            for (j = ld->sine[q], l = 0; l < n; ++l) {
                const double a = ld->omega[j][l] * t + ld->phase[j][l];
                ld->sin_now[j][l] = sin(a);
                ld->cos_now[j][l] = cos(a);
            }
    }
    /* Each distinct sine once (the paper's six channels share two), then the channels' sums. */
    for (q = 0; q < ld->n_sines; ++q)
        for (j = ld->sine[q], l = 0; l < n; ++l) {
            const double s0 = ld->sin_now[j][l], c0 = ld->cos_now[j][l];
            const double chh = ld->cos_half[j][l], shh = ld->sin_half[j][l];
            const double s1 = s0 * chh + c0 * shh, c1 = c0 * chh - s0 * shh;
            const double s2 = s1 * chh + c1 * shh, c2 = c1 * chh - s1 * shh;
            sv[j][0][l] = s0;
            sv[j][1][l] = s1;
            sv[j][2][l] = s2;
            ld->sin_now[j][l] = s2;
            ld->cos_now[j][l] = c2;
        }
    /* Row 12 is zero: an inactive term (zero amplitude in every lane) reads it, so no branch is needed. Stage 0's
     * sums are computed again rather than copied from the last step's stage 2 (the same products of the same
     * sines, so the same bits): the copy, a 384-byte string move, took longer than the four products on AMD Zen. */
    if (ld->reads_zero)
        for (s = 0; s < 3; ++s)
            for (l = 0; l < n; ++l) sv[12][s][l] = 0.0;
    for (s = 0; s < 3; ++s) {
        for (q = 0; q < ld->n_sums; ++q) {
            const int c = ld->sum_channel[q], r0 = ld->sum_sine[q][0], r1 = ld->sum_sine[q][1];
            const double *a0 = ld->amp[ld->sum_term[q][0]], *a1 = ld->amp[ld->sum_term[q][1]];
            for (l = 0; l < n; ++l) dist[s][c][l] = a0[l] * sv[r0][s][l] + a1[l] * sv[r1][s][l];
        }
        for (q = 0; q < ld->n_copies; ++q) /* the used lanes only: one lane's is one move, not 64 bytes' */
            memcpy(dist[s][ld->copy_to[q]], dist[s][ld->copy_from[q]], (size_t)n * sizeof dist[s][0][0]);
    }
    ld->next_step = k + 1;
}

OC_SIMD_CLONES
void oc_lanes_disturbance_step(oc_lanes_disturbance *restrict ld, long k, double h,
                               double dist[restrict 3][6][OC_LANES], int n)
{
    if (n == 1) disturbance_lanes(ld, k, h, dist, 1);
    else disturbance_lanes(ld, k, h, dist, L);
}

/*
 * The ZYX Euler angles of the lanes' attitudes, for the paper's attitude sensor (true angles plus noise): the
 * arguments of oc_euler_from_quat, with atan2 and asin as polynomials (scripts/euler_poly.py fits them; each
 * within 1.2e-16 relative of the exact function on its interval) instead of libm's scalar calls, which would take 9 %
 * of a batch's time. Written with plain operations (the compiler contracts none), so that every kernel version, the
 * scalar entry and one lane or eight give the same bits. Measured against libm (tests/test_lanes.py): within
 * 4.5e-16 rad.
 */
#define OC_PI 3.14159265358979323846
#define OC_TAN_PI_8 0.41421356237309503 /* sqrt(2) - 1 */
/* largest relative error 1.13e-16 */
static const double OC_ATAN_P[11] = {-0.33333333333333331,  0.19999999999995652,   -0.14285714284691381,
                                     0.11111111017100327,   -0.090909046476956523, 0.076921846993711324,
                                     -0.066645313697958924, 0.058583118104217471,  -0.050862548854066145,
                                     0.03925369630855937,   -0.019202529253615201};
/* largest relative error 1.15e-16 */
static const double OC_ASIN_P[13] = {
    0.16666666666666669,  0.074999999999983399, 0.044642857146535229, 0.030381944125008747, 0.022372173467043642,
    0.017352380709835333, 0.013971387083159613, 0.011477517004931055, 0.010333372156808013, 0.0054131844668463217,
    0.017518834026417254, -0.01503216267393135, 0.028878362798404417};

/* atan(t) for t in [0, 1]: above tan(pi/8), pi/4 + atan((t - 1)/(t + 1)). Both arms are computed (no division in
 * a branch), so that a lane loop is a select. */
OC_INLINE OC_NO_TRAPS double atan_unit(double t)
{
    const int high = t > OC_TAN_PI_8;
    const double shifted = (t - 1.0) / (t + 1.0);
    const double u = high ? shifted : t, z = u * u;
    const double p = horner(OC_ATAN_P, 11, z);
    const double base = high ? 0.25 * OC_PI : 0.0;
    return base + (u + u * z * p);
}

/* atan2(y, x) by octant: libm's values at the signed zeros and infinities of the axes, NaN for a NaN argument (the
 * one difference: (+-0, -0) gives +-0 where libm gives +-pi). */
OC_INLINE OC_NO_TRAPS double atan2_poly(double y, double x)
{
    const double ay = fabs(y), ax = fabs(x);
    const int swap = ay > ax;
    const double num = swap ? ax : ay, den = swap ? ay : ax;
    /* every arm computed before its select (and & for and): an arm with arithmetic in it, or &&, is a branch that
     * keeps the AVX2 and baseline kernels scalar */
    const double a0 = atan_unit(num / (den > 0.0 ? den : 1.0)), a1c = 0.5 * OC_PI - a0;
    const double a1 = swap ? a1c : a0, a2c = OC_PI - a1;
    const double a2 = x < 0.0 ? a2c : a1, nan = x + y;
    return copysign(((x == x) & (y == y)) ? a2 : nan, y);
}

/* asin(s) for s in [-1, 1]: above 1/2, pi/2 - 2 asin(sqrt((1 - |s|)/2)). */
OC_INLINE OC_NO_TRAPS double asin_poly(double s)
{
    const double as = fabs(s);
    const int high = as > 0.5;
    const double zh = 0.5 * (1.0 - as), root = sqrt(zh);
    const double u = high ? root : as, z = high ? zh : as * as;
    const double p = horner(OC_ASIN_P, 13, z);
    const double r = u + u * z * p;
    const double reflected = 0.5 * OC_PI - 2.0 * r;
    return copysign(high ? reflected : r, s);
}

OC_INLINE OC_NO_TRAPS void euler_of_quat(double w, double x, double y, double z, double *roll, double *pitch,
                                         double *yaw)
{
    double s = 2.0 * (w * y - x * z);
    s = s > 1.0 ? 1.0 : s;
    s = s < -1.0 ? -1.0 : s;
    *roll = atan2_poly(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
    *pitch = asin_poly(s);
    *yaw = atan2_poly(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

OC_INLINE OC_NO_TRAPS void euler_lanes(const double x[restrict OC_NX_PLANT][OC_LANES], double e[restrict 3][OC_LANES],
                                       const int n)
{
    int l;
    for (l = 0; l < n; ++l)
        euler_of_quat(x[OC_X_QUAT][l], x[OC_X_QUAT + 1][l], x[OC_X_QUAT + 2][l], x[OC_X_QUAT + 3][l], &e[0][l],
                      &e[1][l], &e[2][l]);
}

OC_SIMD_CLONES OC_NO_TRAPS void oc_lanes_euler(const double x[restrict OC_NX_PLANT][OC_LANES],
                                               double e[restrict 3][OC_LANES], int n)
{
    if (n == 1) euler_lanes(x, e, 1);
    else euler_lanes(x, e, L);
}

OC_NO_TRAPS void oc_euler_of_quat_poly(const double q[4], double euler_rad[3])
{
    euler_of_quat(q[0], q[1], q[2], q[3], &euler_rad[0], &euler_rad[1], &euler_rad[2]);
}

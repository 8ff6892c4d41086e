#include "oc_vehicle.h"
#include <math.h>

int oc_vehicle_cache_init(const oc_vehicle_params *p, oc_vehicle_cache *c)
{
    int i;
    if (!(p->mass_kg > 0.0) || !(p->servo_time_constant_s > 0.0)) return -1;
    c->inv_mass = 1.0 / p->mass_kg;
    c->inv_servo_time_constant = 1.0 / p->servo_time_constant_s;
    for (i = 0; i < OC_N_ROTORS; ++i) {
        if (!(p->motor_time_constant_s[i] > 0.0)) return -1;
        c->inv_motor_time_constant[i] = 1.0 / p->motor_time_constant_s[i];
    }
    for (i = 0; i < 3; ++i) {
        if (!(p->inertia_kg_m2[i] > 0.0)) return -1;
        c->inv_inertia[i] = 1.0 / p->inertia_kg_m2[i];
    }
    for (i = 0; i < OC_N_CENTRAL; ++i) {
        c->rotor_pos_B_m[i][0] = 0.0;
        c->rotor_pos_B_m[i][1] = 0.0;
        c->rotor_pos_B_m[i][2] = 0.0;
        c->reaction_coeff[i] = p->moment_coeff_nm_s2[i];
    }
    for (i = 0; i < OC_N_FANS; ++i) {
        const double ca = cos(p->fan_azimuth_rad[i]);
        const double sa = sin(p->fan_azimuth_rad[i]);
        double *r = c->rotor_pos_B_m[OC_N_CENTRAL + i];
        r[0] = p->arm_length_m * ca;
        r[1] = p->arm_length_m * sa;
        r[2] = 0.0;
        c->fan_inward_B[i][0] = -ca;
        c->fan_inward_B[i][1] = -sa;
        c->fan_inward_B[i][2] = 0.0;
        c->reaction_coeff[OC_N_CENTRAL + i] = p->fan_reaction_torque ? p->moment_coeff_nm_s2[OC_N_CENTRAL + i] : 0.0;
    }
    for (i = 0; i < 3; ++i) c->half_rho_cda[i] = 0.5 * p->air_density_kg_m3 * p->drag_area_m2[i];
    return 0;
}

/*
 * Ground plane z_N = 0 (NED, so the air is z < 0) met by a compliant landing gear at the centre of mass.
 * While the gear is compressed (z > 0) it pushes with N = max(0, k z + c z'), drags horizontally with
 * regularised Coulomb friction mu N, levels the body with a torque proportional to the tilt and damps
 * rotation; the last two scale with the load fraction min(1, N / (m g)). Stiffness and damping are chosen
 * so that the contact mode stays well inside RK4's stability region at 1 kHz (see docs/model.md).
 * Lanes twin: the same contact for every lane at once: oc_lanes.c (as a select, no branch).
 */
#ifndef OC_GROUND_H
#define OC_GROUND_H

#include "oc_vehicle.h"

/* Sliding speed below which friction is made proportional to speed, avoiding a discontinuity at rest (m/s);
 * the lanes' contact (oc_lanes.c) uses the same constant. */
#define OC_GROUND_FRICTION_REG_M_S 0.01

/* Contact force (NED, N) and torque (body, N m); both zero in the air. */
void oc_ground_contact(const oc_vehicle_params *p, const double x[13], double f_N[3], double tau_B[3]);

#endif

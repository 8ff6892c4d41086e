/* State layouts shared by the model, the simulator and the Python package. */
#ifndef OC_STATE_H
#define OC_STATE_H

/* Rigid body: [p_N (3), v_N (3), q (4: w, x, y, z, body -> NED), omega_B (3)] */
#define OC_X_POS 0
#define OC_X_VEL 3
#define OC_X_QUAT 6
#define OC_X_RATE 10
#define OC_NX_BODY 13
/* Simulator state: rigid body, then rotor speeds (rad/s, 5), then fan tilt angles (rad, 3). */
#define OC_X_ROTOR 13
#define OC_X_FAN 18
#define OC_NX_PLANT 21

#endif

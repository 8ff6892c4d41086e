"""A controller of your own, in Python, flying the Omnicopter in the C core's closed loop.

    python examples/python_controller.py

The controller below is the paper's cascade with one change: the attitude error is taken on the quaternion
(q_err = q_des^-1 q, error 2 sign(w_err) v_err) instead of Euler-angle differences, the form most flight stacks use.
Its position loop and gains are the paper's (the design's PD gains, read from the flight controller the scenario
would fly), and its U1..U4 go to the rotors through the flight code's own allocation (in C). It is called at the
attitude-loop rate with what the scenario's sensors give (the paper's noisy measurements here) and flies the same
plant, actuators, noise and disturbances as the built-in laws; the result is an ordinary SimResult.
"""

from __future__ import annotations

import numpy as np

import omnicopter as oc
from omnicopter import model


def quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


class QuaternionPD:
    """Position PD -> desired tilt and thrust (the paper's small-angle inverse); quaternion-error PD -> U2..U4."""

    def __init__(self, vehicle, scenario):
        self.v = oc.load_vehicle(vehicle)
        self.sc = oc.load_scenario(scenario)
        self.fc = self.sc.flight_controller(self.v, "pd")  # the paper's gains and the C allocation
        self.g = self.fc.gains
        self.reference = self.sc.reference()

    def reset(self):
        pass

    def __call__(self, t, s):
        m, grav = self.v.mass_kg, self.v.gravity_m_s2
        ref = self.reference.sample(np.array([t])).rows()[0]  # p, v, a (NED), yaw
        a_des = ref[6:9] + np.array(self.g.pos_kd) * (ref[3:6] - s.v_N) + np.array(self.g.pos_kp) * (ref[0:3] - s.p_N)
        yaw = ref[9]
        cy, sy = np.cos(yaw), np.sin(yaw)
        tilt = self.g.tilt_max_rad
        roll_des = np.clip((-sy * a_des[0] + cy * a_des[1]) / grav, -tilt, tilt)
        pitch_des = np.clip(-(cy * a_des[0] + sy * a_des[1]) / grav, -tilt, tilt)
        q_des = model.euler_to_quat(roll_des, pitch_des, yaw)
        q_err = quat_mul(q_des * np.array([1, -1, -1, -1]), s.q_wxyz)
        e = 2.0 * np.sign(q_err[0] or 1.0) * q_err[1:]
        U234 = -np.array(self.g.pd_kp) * e - np.array(self.g.pd_kd) * s.omega_B
        U1 = m * (grav - a_des[2]) / max(0.5, np.cos(s.euler_rad[0]) * np.cos(s.euler_rad[1]))
        return self.fc.allocate([max(U1, 0.0), *U234]).rotor_speeds_rad_s.astype(float)


def main() -> None:
    controller = QuaternionPD("stevens2012", "point-to-point")
    ours = oc.simulate("stevens2012", "point-to-point", controller=controller, seed=1)
    builtin = oc.simulate("stevens2012", "point-to-point", "pd", seed=1)
    for name, r in (("quaternion PD (Python)", ours), ("paper's PD (built in)", builtin)):
        m = r.metrics
        print(
            f"{name:24s} RMS error {m['rms_tracking_error_m']:.3f} m, final {m['final_error_m']:.3f} m, "
            f"peak roll {m['peak_roll_deg']:.2f} deg"
        )
    ours.save("results/python_controller")


if __name__ == "__main__":
    main()

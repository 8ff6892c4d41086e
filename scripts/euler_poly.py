"""Prints the polynomial coefficients of the sensor model's atan and asin (core/model/oc_lanes.c, OC_ATAN_P and
OC_ASIN_P) and of its tilt factor's sine and cosine (core/sim/oc_sensor_lanes.c, OC_SIN_P and OC_COS_P):
least-squares fits in 50-digit arithmetic on 400 Chebyshev nodes, rounded to double.

    python scripts/euler_poly.py

atan(u) = u + u z P(z), z = u^2, for |u| <= tan(pi/8) (the kernel maps [tan(pi/8), 1] there by
atan(t) = pi/4 + atan((t - 1)/(t + 1))): 11 coefficients. asin(u) = u + u z Q(z), z = u^2, for |u| <= 1/2 (the
kernel maps (1/2, 1] there by asin(x) = pi/2 - 2 asin(sqrt((1 - x)/2))): 13 coefficients. Printed with each fit's
largest relative error on the interval (Horner in double, against mpmath), which is within one unit in the last
place; tests/test_lanes.py holds the kernel's angles to libm's. sin(r) = r + r z S(z) and cos(r) = 1 + z C(z),
z = r^2, for |r| <= pi/4 (the kernel reduces by the nearest multiple of pi/2): 7 coefficients each;
tests/test_sensor_lanes.py holds the cosine to libm's.
"""

import mpmath as mp

mp.mp.dps = 50
NODES = 400


def fit(g, z_max: float, n: int) -> list[float]:
    """Least-squares P of degree n - 1 to g on Chebyshev nodes of [0, z_max], coefficients rounded to double."""
    nodes = [z_max * (1 - mp.cos(mp.pi * (k + 0.5) / NODES)) / 2 for k in range(NODES)]
    a = mp.matrix([[z**j for j in range(n)] for z in nodes])
    b = mp.matrix([g(z) for z in nodes])
    c = mp.lu_solve(a.T * a, a.T * b)
    return [float(c[j]) for j in range(n)]


def tail(f, first: mp.mpf):
    """(f(u) - u) / (u z) as a function of z = u^2 (its limit at 0 is f's cubic Taylor coefficient)."""
    return lambda z: first if z == 0 else (f(mp.sqrt(z)) - mp.sqrt(z)) / (mp.sqrt(z) * z)


def largest_error(f, c: list[float], u_max: float) -> float:
    worst = 0.0
    for k in range(1, 3001):
        u = u_max * k / 3000
        z = u * u
        p = 0.0
        for a in reversed(c):
            p = p * z + a
        exact = f(mp.mpf(u))
        worst = max(worst, float(abs((mp.mpf(u + u * z * p) - exact) / exact)))
    return worst


def largest_cos_error(c: list[float], u_max: float) -> float:
    worst = 0.0
    for k in range(3001):
        u = u_max * k / 3000
        z = u * u
        p = 0.0
        for a in reversed(c):
            p = p * z + a
        exact = mp.cos(mp.mpf(u))
        worst = max(worst, float(abs((mp.mpf(1.0 + z * p) - exact) / exact)))
    return worst


def main() -> None:
    t8 = float(mp.sqrt(2) - 1)
    for name, f, first, u_max, n in (
        ("OC_ATAN_P", mp.atan, mp.mpf(-1) / 3, t8, 11),
        ("OC_ASIN_P", mp.asin, mp.mpf(1) / 6, 0.5, 13),
    ):
        c = fit(tail(f, first), u_max * u_max * (1 + 1e-9), n)
        print(f"/* largest relative error {largest_error(f, c, u_max):.2e} */")
        print(f"static const double {name}[{n}] = {{" + ", ".join(f"{x:.17g}" for x in c) + "};")
    quarter = float(mp.pi / 4)
    c = fit(tail(mp.sin, mp.mpf(-1) / 6), quarter * quarter * (1 + 1e-9), 7)
    print(f"/* largest relative error {largest_error(mp.sin, c, quarter):.2e} */")
    print("static const double OC_SIN_P[7] = {" + ", ".join(f"{x:.17g}" for x in c) + "};")
    c = fit(lambda z: mp.mpf(-1) / 2 if z == 0 else (mp.cos(mp.sqrt(z)) - 1) / z, quarter * quarter * (1 + 1e-9), 7)
    print(f"/* largest relative error {largest_cos_error(c, quarter):.2e} */")
    print("static const double OC_COS_P[7] = {" + ", ".join(f"{x:.17g}" for x in c) + "};")


if __name__ == "__main__":
    main()

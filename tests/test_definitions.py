"""Tests that pin what the numbers mean: every metric recomputed from the log by its documented definition, the
generator against the published xoshiro256** and SplitMix64 definitions, attitude scaling ending at a rotor's
limit, and the SIMD lanes' derivative against the scalar physics from pytest."""

import math

import numpy as np
import pytest
from omnicopter._core import ffi, lib

import omnicopter as oc
from omnicopter import controllers, model
from omnicopter.simulate import METRIC_NAMES

MASK = (1 << 64) - 1


def _rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & MASK


def _splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & MASK
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return state, z ^ (z >> 31)


def _xoshiro256ss(s):
    """One step of xoshiro256** (Blackman and Vigna's reference definition), on a list of four words."""
    result = (_rotl((s[1] * 5) & MASK, 7) * 9) & MASK
    t = (s[1] << 17) & MASK
    s[2] ^= s[0]
    s[3] ^= s[1]
    s[1] ^= s[2]
    s[0] ^= s[3]
    s[2] ^= t
    s[3] = _rotl(s[3], 45)
    return result


def test_generator_is_xoshiro256starstar_seeded_by_splitmix64():
    # published known answers: SplitMix64 from 0 starts 0xE220A8397B1DCDAF; xoshiro256** from (1, 2, 3, 4)
    # starts 11520, 0 (rotl(2 * 5, 7) * 9 = 11520)
    assert _splitmix64(0)[1] == 0xE220A8397B1DCDAF
    s = [1, 2, 3, 4]
    assert [_xoshiro256ss(s), _xoshiro256ss(s)] == [11520, 0]
    for seed in (0, 1, 2012, 2**64 - 1):
        r = ffi.new("oc_rng *")
        lib.oc_rng_seed(r, seed)
        state, words = seed, []
        for _ in range(4):
            state, w = _splitmix64(state)
            words.append(w)
        assert list(r.s) == words
        assert [lib.oc_rng_next(r) for _ in range(1000)] == [_xoshiro256ss(words) for _ in range(1000)]


@pytest.fixture(scope="module", params=[True, False], ids=["noise (never settles)", "no noise (settles)"])
def run(request):
    # the log at the attitude rate, so that every attitude update is a row (saturation time is counted per update)
    sc = oc.load_scenario("point-to-point").replace(rates={"log_hz": 250.0}, actuators={"model": "lag"})
    return oc.simulate("stevens2012", sc, seed=7, noise=request.param)


def test_every_metric_is_its_definition_recomputed_from_the_log(run):
    d, m = run.data, run.metrics
    dt = 1.0 / 250.0
    p = run.position()
    err = np.linalg.norm(p - run.reference(), axis=1)
    assert m["final_error_m"] == pytest.approx(err[-1], rel=1e-12)
    assert m["rms_tracking_error_m"] == pytest.approx(math.sqrt(np.mean(err**2)), rel=1e-12)
    assert m["max_tracking_error_m"] == pytest.approx(err.max(), rel=1e-12)
    assert m["peak_roll_deg"] == pytest.approx(np.degrees(np.abs(d["roll"]).max()), rel=1e-12)
    assert m["peak_pitch_deg"] == pytest.approx(np.degrees(np.abs(d["pitch"]).max()), rel=1e-12)
    assert m["thrust_impulse_n_s"] == pytest.approx(d["U1"].astype(float).sum() * dt, rel=1e-12)
    for k, unit in (("U2", "n"), ("U3", "n"), ("U4", "nm")):
        assert m[f"rms_{k}_{unit}"] == pytest.approx(math.sqrt(np.mean(d[k].astype(float) ** 2)), rel=1e-12)
    assert m["mean_power_w"] == pytest.approx(np.mean(d["battery_v"] * d["battery_a"]), rel=1e-12)
    # the last row is the end state, after the last attitude update
    assert m["saturation_time_s"] == pytest.approx(np.mean(d["saturation"][:-1] != 0) * 20.0, rel=1e-12)
    # settling: the first sample after which the distance to the final point stays within max(5 % of the move,
    # 1 cm); overshoot: the largest excursion past it along the move, in percent of the move
    target, start = run.reference()[-1], p[0]
    move = np.linalg.norm(target - start)
    band = max(0.05 * move, 0.01)
    assert m["settling_band_m"] == pytest.approx(band, rel=1e-12)
    outside = np.flatnonzero(np.linalg.norm(p - target, axis=1) > band)
    expected = 0.0 if outside.size == 0 else (outside[-1] + 1) * dt
    if outside.size and outside[-1] + 1 >= len(p):
        assert math.isnan(m["settling_time_s"])
    else:
        assert m["settling_time_s"] == pytest.approx(expected, rel=1e-12) and expected > 1.0
    along = (p - target) @ ((target - start) / move)
    assert m["overshoot_percent"] == pytest.approx(100 * max(0.0, along.max()) / move, rel=1e-12)


def test_attitude_scaling_leaves_a_rotor_exactly_at_its_limit():
    fc = controllers.FlightController.create("stevens2012")
    v = fc.vehicle
    lo, hi = np.array(v.rotor_speed_min_rad_s), np.array(v.rotor_speed_max_rad_s)
    weight = v.mass_kg * v.gravity_m_s2
    rng = np.random.default_rng(5)
    scaled = 0
    for _ in range(300):
        U = [weight * rng.uniform(0.3, 1.7), *rng.normal(0, 3.0, 2), rng.normal(0, 0.3)]
        r = fc.allocate(U)
        if not r.saturation & controllers.SAT_ATTITUDE:
            continue
        scaled += 1
        w = (r.rotor_speeds_rad_s.astype(float) / hi) ** 2
        margin = np.minimum(w - (lo / hi) ** 2, 1.0 - w)
        # the largest share any thrust lets through (tests/test_nonlinear.py checks it against an LP): some rotor
        # is at a limit, to float rounding (and to the 8-bit ESC-free speeds' own rounding)
        assert margin.min() <= 2e-6, (U, r)
        assert margin.min() >= -2e-6, (U, r)  # and every rotor within its limits
        # and the attitude direction kept
        got = r.U_achieved[1:].astype(float)
        assert got @ np.array(U[1:]) > 0 and np.linalg.norm(np.cross(got, U[1:])) <= 1e-3 * np.linalg.norm(U[1:]) ** 2
    assert scaled > 30


def test_the_lanes_derivative_is_the_scalar_physics():
    """oc_lanes (every closed-loop run steps there) against the scalar plant's derivative, eight lanes of random
    states, rotor speeds, fan angles and disturbances, ground contact included (the C test does the same)."""
    v = oc.load_vehicle("stevens2012")
    L = lib.OC_LANES
    lp, work, inp = ffi.new("oc_lanes_params *"), ffi.new("oc_lanes_work *"), ffi.new("oc_lanes_inputs *")
    x = np.zeros((lib.OC_NX_PLANT, L))
    rng = np.random.default_rng(11)
    states = []
    for lane in range(L):
        lib.oc_lanes_set_vehicle(lp, work, lane, v.c_params, v.c_cache)
        body = model.body_state(
            (rng.normal(0, 1), rng.normal(0, 1), rng.uniform(-1.0, 0.002)),
            rng.normal(0, 1, 3),
            rng.normal(0, 0.4, 3),
            rng.normal(0, 1, 3),
        )
        speeds = rng.uniform(0.2, 1.0, 5) * np.array(v.rotor_speed_max_rad_s)
        fans = rng.uniform(math.radians(40), math.radians(140), 3)
        d1, d2 = rng.normal(0, 0.1, 3), rng.normal(0, 0.01, 3)
        x[:13, lane], x[13:18, lane], x[18:21, lane] = body, speeds, fans
        for i in range(5):
            inp.cmd[i][lane] = speeds[i]
        for i in range(3):
            inp.cmd[5 + i][lane] = fans[i]
            inp.dist[0][i][lane], inp.dist[0][3 + i][lane] = d1[i], d2[i]
        states.append((body, speeds, fans, d1, d2))
    xdot = np.zeros_like(x)
    lib.oc_lanes_derivative(
        lp,
        work,
        inp,
        0,
        ffi.cast(f"double (*)[{L}]", ffi.from_buffer("double[]", x)),
        ffi.cast(f"double (*)[{L}]", ffi.from_buffer("double[]", xdot)),
    )
    for lane, (body, speeds, fans, d1, d2) in enumerate(states):
        ref = model.state_derivative(v, body, speeds, fans, d1, d2)
        np.testing.assert_allclose(xdot[:13, lane], ref, rtol=1e-12, atol=1e-12)
        # actuators at their commands: no change
        np.testing.assert_allclose(xdot[13:, lane], 0.0, atol=1e-12)


# ---- the metrics' accumulator (core/sim/oc_metrics.c) against their definitions, on made-up runs ---------------
# oc_metrics.h: final, RMS and largest tracking error; peak roll and pitch; thrust impulse (sum U1 dt); RMS of U2..U4;
# mean power; when the battery first fell below its empty voltage; for a reference that ends at a fixed point
# (constant over its second half) the settling time (the first sample after which the distance to the final point
# stays within max(5 % of the move, 1 cm)) and the overshoot past it along the move in percent of the move, else NaN.
DT = 0.01


def _reference(rows):
    ref = np.zeros((len(rows), lib.OC_REF_NCOL))
    ref[:, :3] = rows
    return ref


def _c_metrics(reference, start, p, ref, q=None, U=None, volts=None, amps=None, empty_v=0.0, sat=0.0, duration=1.0):
    n = len(p)
    q = np.tile([1.0, 0.0, 0.0, 0.0], (n, 1)) if q is None else q
    U = np.zeros((n, 4)) if U is None else U
    volts = np.ones(n) if volts is None else volts
    amps = np.zeros(n) if amps is None else amps
    m, out = ffi.new("oc_metrics_acc *"), ffi.new("oc_run_metrics *")
    reference = np.ascontiguousarray(reference, dtype=float)
    lib.oc_metrics_begin(m, ffi.from_buffer("double[]", reference), len(reference), list(start), DT, empty_v)
    for k in range(n):
        lib.oc_metrics_sample(m, list(p[k]), list(ref[k]), list(q[k]), [float(u) for u in U[k]], volts[k], amps[k])
    lib.oc_metrics_finish(m, sat, duration, n + 7, 1, out)
    # what the run hands over is reported as it is
    assert (out.steps_done, out.diverged) == (n + 7, 1)
    return {name: getattr(out, name) for name in METRIC_NAMES} | {"samples": out.samples}


def _settling_by_definition(p, start, target, dt=DT):
    move = np.linalg.norm(target - start)
    band = max(0.05 * move, 0.01)
    outside = np.flatnonzero(np.linalg.norm(p - target, axis=1) > band)
    if outside.size == 0:
        return 0.0, band
    if outside[-1] == len(p) - 1:
        return math.nan, band
    return (outside[-1] + 1) * dt, band


def _same(a, b, rel=1e-12):
    return (math.isnan(a) and math.isnan(b)) or a == pytest.approx(b, rel=rel, abs=1e-15)


def _approach(start, target, n, overshoot=0.2, tau=0.3, omega=6.0):
    t = np.arange(n)[:, None] * DT
    return target + (start - target) * np.exp(-t / tau) * np.cos(omega * t) * (1 + overshoot)


@pytest.mark.parametrize(
    "case", ["settles", "never settles", "settles at the last sample", "never outside", "band floor", "moving end"]
)
def test_settling_overshoot_and_band_by_their_definitions(case):
    start, target = np.array([0.0, 0.0, 0.0]), np.array([0.6, -0.3, -0.8])
    n = 300
    rows = np.vstack([np.linspace(start, target, 50), np.tile(target, (150, 1))])
    p = _approach(start, target, n)
    if case == "never settles":  # the last sample outside the band: NaN, whatever came before
        p[-1] = target + np.array([0.0, 0.0, 0.3])
    elif case == "settles at the last sample":  # the last but one outside: settled at the last sample's time
        p[-2] = target + np.array([0.0, 0.0, 0.3])
    elif case == "never outside":
        p = np.tile(target + 0.001, (n, 1))
    elif case == "band floor":  # a 10 cm move: 5 % is 5 mm, the band is the 1 cm floor
        target = start + np.array([0.1, 0.0, 0.0])
        rows = np.tile(target, (200, 1))
        p = _approach(start, target, n)
    elif case == "moving end":  # the reference moves in its second half: no settling, overshoot or band
        rows = np.vstack([rows[:100], np.linspace(target, target + 1.0, 100)])
    m = _c_metrics(_reference(rows), start, p, np.tile(rows[-1], (n, 1)))
    if case == "moving end":
        assert math.isnan(m["settling_time_s"]) and math.isnan(m["overshoot_percent"])
        assert math.isnan(m["settling_band_m"])
        return
    expected, band = _settling_by_definition(p, start, target)
    assert m["settling_band_m"] == pytest.approx(band, rel=1e-15)
    assert _same(m["settling_time_s"], expected), (m["settling_time_s"], expected)
    move = np.linalg.norm(target - start)
    along = (p - target) @ ((target - start) / move)
    assert m["overshoot_percent"] == pytest.approx(100 * max(0.0, along.max()) / move, rel=1e-12)
    if case == "never settles":
        assert math.isnan(m["settling_time_s"])
    elif case == "settles at the last sample":
        assert m["settling_time_s"] == pytest.approx((n - 1) * DT, rel=1e-12)
    elif case == "never outside":
        assert m["settling_time_s"] == 0.0 and m["overshoot_percent"] == 0.0  # short of the target along the move
    elif case == "band floor":
        assert band == 0.01
    else:
        assert 0.2 < expected < 2.0 and m["overshoot_percent"] > 10


def test_the_settling_band_at_and_either_side_of_its_edge():
    """Within the band means a distance of at most the band: exactly at it is inside, the next double out is not."""
    start, target = np.array([0.1, 0.0, 0.0]), np.zeros(3)  # 10 cm: the 1 cm band
    at = np.array([0.01, 0.0, 0.0])
    beyond = np.array([np.nextafter(0.01, 1.0), 0.0, 0.0])
    for last, settled in ((at, True), (beyond, False)):
        p = np.array([start, start, last])
        m = _c_metrics(_reference([target] * 4), start, p, np.zeros((3, 3)))
        assert m["settling_band_m"] == 0.01
        assert (m["settling_time_s"] == pytest.approx(2 * DT)) if settled else math.isnan(m["settling_time_s"])
    # the 5 % share against the 1 cm floor: equal at a 20 cm move, the share beyond it
    for move, band in ((0.1, 0.01), (0.2, 0.05 * 0.2), (0.3, 0.05 * 0.3)):
        start = np.array([0.0, move, 0.0])
        m = _c_metrics(_reference([np.zeros(3)] * 4), start, np.array([start]), np.zeros((1, 3)))
        assert m["settling_band_m"] == pytest.approx(band, rel=1e-15)


def test_a_reference_ends_fixed_when_its_second_half_is_constant():
    start, target = np.zeros(3), np.array([1.0, 0.0, 0.0])
    p = _approach(start, target, 100)
    for changed_row, fixed in ((99, True), (100, False)):  # 200 rows: the second half is rows 100..199
        rows = np.tile(target, (200, 1))
        rows[changed_row] += 2e-9  # beyond the 1e-9 that counts as the same point
        m = _c_metrics(_reference(rows), start, p, np.tile(target, (100, 1)))
        assert math.isnan(m["settling_time_s"]) != fixed, changed_row


def test_errors_attitude_peaks_controls_power_and_battery_by_their_definitions():
    rng = np.random.default_rng(3)
    n = 400
    start = np.zeros(3)
    rows = rng.normal(0, 1, (60, 3))  # a moving reference: the tracking error is against each sample's row
    ref = rows[rng.integers(0, 60, n)]
    p = ref + rng.normal(0, 0.2, (n, 3))
    q = rng.normal(0, 1, (n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]  # any attitude, upside down included
    U = np.column_stack([rng.uniform(5, 30, n), rng.normal(0, 2, n), rng.normal(1, 3, n), rng.normal(0, 0.1, n)])
    U = U.astype(np.float32)  # the flight code's numbers
    volts = 12.0 - np.linspace(0, 3, n)  # crosses its empty level 10.5 V
    volts[200] = 10.5  # at the empty level: not below it
    amps = rng.uniform(1, 20, n)
    m = _c_metrics(_reference(rows), start, p, ref, q, U, volts, amps, empty_v=10.5, sat=0.37, duration=4.0)
    err = np.linalg.norm(p - ref, axis=1)
    assert m["samples"] == n
    assert m["final_error_m"] == pytest.approx(err[-1], rel=1e-14)
    assert m["rms_tracking_error_m"] == pytest.approx(math.sqrt(np.mean(err**2)), rel=1e-12)
    assert m["max_tracking_error_m"] == pytest.approx(err.max(), rel=1e-14)
    w, x, y, z = q.T
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - x * z), -1, 1))
    assert np.abs(roll).max() > math.radians(170)  # the peak's direction test has to pass 90 deg
    assert m["peak_roll_deg"] == pytest.approx(np.degrees(np.abs(roll).max()), rel=1e-12)
    assert m["peak_pitch_deg"] == pytest.approx(np.degrees(np.abs(pitch).max()), rel=1e-12)
    u = U.astype(float)
    assert m["thrust_impulse_n_s"] == pytest.approx(u[:, 0].sum() * DT, rel=1e-12)
    for k, name in ((1, "rms_U2_n"), (2, "rms_U3_n"), (3, "rms_U4_nm")):
        assert m[name] == pytest.approx(math.sqrt(np.mean(u[:, k] ** 2)), rel=1e-12), name
    # the three RMS differ from one another: each is its own column's
    assert len({round(m[name], 6) for name in ("rms_U2_n", "rms_U3_n", "rms_U4_nm")}) == 3
    assert m["mean_power_w"] == pytest.approx(np.mean(volts * amps), rel=1e-12)
    first = np.flatnonzero(volts < 10.5)[0]
    assert first == 201 and m["battery_empty_s"] == pytest.approx(first * DT, rel=1e-15)
    assert m["saturation_time_s"] == pytest.approx(0.37 * 4.0, rel=1e-15)
    never = _c_metrics(_reference(rows), start, p, ref, volts=np.full(n, 10.5), empty_v=10.5)
    assert math.isnan(never["battery_empty_s"])


def test_a_flight_that_never_settles_has_no_settling_time():
    """Cut off mid-move (the reference's last point reached, the vehicle still on its way): the last sample is outside
    the band, so the run did not settle."""
    sc = oc.load_scenario("point-to-point").replace(duration_s=2.0, noise={"enabled": False})
    r = oc.simulate("stevens2012", sc, seed=1)
    p = r.position()
    target = r.reference()[-1]
    band = r.metrics["settling_band_m"]
    assert np.linalg.norm(p[-1] - target) > band
    assert math.isnan(r.metrics["settling_time_s"])
    longer = oc.simulate("stevens2012", sc.replace(duration_s=8.0), seed=1)
    p = longer.position()
    expected, _ = _settling_by_definition(p, p[0], longer.reference()[-1], dt=1.0 / sc["rates"]["log_hz"])
    assert longer.metrics["settling_time_s"] == pytest.approx(expected, rel=1e-12) and 1.0 < expected < 8.0


def test_peaks_and_the_empty_battery_from_the_first_sample_on():
    """A run that starts at its worst: upside down (roll 179 deg, pitch 60 deg) righting itself, the pack below its
    empty voltage from the first sample. The peaks are the first sample's, the battery empty at t = 0."""
    n = 100
    roll = np.radians(np.linspace(179.0, 0.0, n))
    pitch = np.radians(np.linspace(60.0, 0.0, n))
    q = np.array([model.euler_to_quat(r, p_, 0.0) for r, p_ in zip(roll, pitch, strict=True)])
    p = np.zeros((n, 3))
    volts = np.full(n, 10.0)
    m = _c_metrics(_reference([np.zeros(3)] * 4), np.zeros(3), p, p, q=q, volts=volts, empty_v=10.5)
    assert m["peak_roll_deg"] == pytest.approx(179.0, rel=1e-12)
    assert m["peak_pitch_deg"] == pytest.approx(60.0, rel=1e-12)
    assert m["battery_empty_s"] == 0.0

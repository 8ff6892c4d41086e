"""Wind and drag: the Dryden turbulence against its analytic spectrum, variance and correlation, the gusts' shapes,
the handbook's low-altitude parameters, the drag in the log against a hand computation from the logged state, the
equilibrium a PD loop finds in steady wind, and the promises every run keeps (same seed, same bytes; a batch of
one is the single run; runs without wind unchanged)."""

import math

import numpy as np
import pytest
from command_line import run_cli
from omnicopter._core import ffi, lib
from oracle import paper_torque_B
from scipy import signal

from omnicopter import InputFileError, load_scenario, load_vehicle, simulate
from omnicopter.batch import Perturbation, simulate_batch
from omnicopter.results import COLUMNS
from omnicopter.wind import c_wind_params, low_altitude_turbulence, series

V_M_S = 5.0
SIGMA = (1.0, 0.8, 0.6)
LENGTH = (20.0, 20.0, 5.0)  # T = L / V = 4 s, 4 s, 1 s
RATE_HZ = 100.0
N = 2**20  # 10,486 s: about 2,600 correlation times of u


def _turbulent(**wind):
    return load_scenario("hover").replace(
        wind={
            "turbulence": "dryden",
            "sigma_m_s": list(SIGMA),
            "length_scale_m": list(LENGTH),
            "update_hz": RATE_HZ,
            **wind,
        }
    )


@pytest.fixture(scope="module")
def samples():
    # no mean wind: u is the north axis, v east, w down
    return series(_turbulent(), N, V_M_S, seed=7)


def _psd_continuous(f, sigma, length, second_order):
    """One-sided PSD in (m/s)^2/Hz of the Dryden forms (MIL-F-8785C), from Phi(omega) in rad/s: P(f) = 2 pi Phi."""
    T = length / V_M_S
    w = 2 * np.pi * np.abs(f)
    if second_order:
        phi = sigma**2 * (T / np.pi) * (1 + 3 * (T * w) ** 2) / (1 + (T * w) ** 2) ** 2
    else:
        phi = sigma**2 * (2 * T / np.pi) / (1 + (T * w) ** 2)
    return 2 * np.pi * phi


def _psd_sampled(f, sigma, length, second_order, fs, k_max=4000):
    """The spectrum of the process sampled at fs: the continuous one folded (aliased) into [0, fs/2]."""
    k = np.arange(-k_max, k_max + 1)[:, None]
    return _psd_continuous(f[None, :] + k * fs, sigma, length, second_order).sum(axis=0)


@pytest.mark.parametrize("axis", [0, 1, 2], ids=["u", "v", "w"])
def test_dryden_spectrum_matches_the_analytic_one(samples, axis):
    # Welch over 127 half-overlapping Hann segments of 164 s; octave bands from 0.025 Hz to the Nyquist rate, each
    # band's mean ratio to the analytic spectrum (folded, since the samples are exact at 100 Hz) within 8 %.
    f, p = signal.welch(samples[:, axis], fs=RATE_HZ, nperseg=2**14)
    oracle = _psd_sampled(f, SIGMA[axis], LENGTH[axis], axis > 0, RATE_HZ)
    edges = 0.025 * 2.0 ** np.arange(12)
    checked = 0
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        band = (f >= lo) & (f < hi) & (f < RATE_HZ / 2)
        if band.sum() < 3:
            continue
        ratio = p[band].mean() / oracle[band].mean()
        assert abs(ratio - 1) < 0.08, (lo, hi, ratio)
        checked += 1
    assert checked >= 9
    # and the folding matters where it should: near Nyquist the continuous spectrum alone is lower
    if axis == 0:
        top = (f > 0.4 * RATE_HZ) & (f < 0.5 * RATE_HZ)
        assert p[top].mean() > 1.2 * _psd_continuous(f[top], SIGMA[0], LENGTH[0], False).mean()


def test_dryden_variance_and_correlation_time(samples):
    for axis in range(3):
        var = samples[:, axis].var()
        assert var == pytest.approx(SIGMA[axis] ** 2, rel=0.1), axis

    def autocorrelation(x, lag):
        x = x - x.mean()
        return float(np.dot(x[:-lag], x[lag:]) / np.dot(x, x))

    # u: first order, R(tau) = sigma^2 exp(-tau / T); v, w: R = sigma^2 exp(-tau / T) (1 - tau / (2 T)), zero at 2 T
    for axis, second in ((0, False), (1, True), (2, True)):
        T_samples = int(round(LENGTH[axis] / V_M_S * RATE_HZ))
        expected = math.exp(-1) * (0.5 if second else 1.0)
        assert autocorrelation(samples[:, axis], T_samples) == pytest.approx(expected, abs=0.05), axis
        if second:
            assert abs(autocorrelation(samples[:, axis], 2 * T_samples)) < 0.05


def test_turbulence_runs_along_the_mean_wind():
    # mean wind towards north-east: u (the largest sigma) lies along it, v across; w stays vertical
    sc = _turbulent(mean_m_s=[2.0, 2.0, 0.0], sigma_m_s=[1.5, 0.3, 0.3])
    w = series(sc, 2**17, V_M_S, seed=3) - np.array([2.0, 2.0, 0.0])
    along = (w[:, 0] + w[:, 1]) / math.sqrt(2)
    across = (w[:, 1] - w[:, 0]) / math.sqrt(2)
    assert along.std() > 3 * across.std()


def test_gusts_have_their_shapes_exactly():
    sc = load_scenario("hover").replace(
        wind={
            "mean_m_s": [1.0, 0.0, 0.0],
            "update_hz": 1000.0,
            "gusts": [
                {"start_s": 0.5, "duration_s": 0.4, "amplitude_m_s": [0.0, 2.0, 0.0]},
                {"start_s": 0.6, "duration_s": 0.2, "amplitude_m_s": [0.0, 0.0, -1.0], "shape": "step"},
            ],
        }
    )
    w = series(sc, 1500, V_M_S)
    t = np.arange(1500) / 1000.0
    x1 = np.clip((t - 0.5) / 0.4, 0, 1)
    pulse = np.where((x1 > 0) & (x1 < 1), 1.0 * (1 - np.cos(2 * np.pi * x1)), 0.0)  # 2 m/s x (1 - cos) / 2
    x2 = np.clip((t - 0.6) / 0.2, 0, 1)
    step = -0.5 * (1 - np.cos(np.pi * x2))
    np.testing.assert_allclose(w[:, 0], 1.0, atol=0, rtol=0)
    np.testing.assert_allclose(w[:, 1], pulse, atol=1e-12)
    np.testing.assert_allclose(w[:, 2], step, atol=1e-12)
    assert w[-1, 2] == -1.0  # the step gust holds


def test_low_altitude_parameters():
    # at 1000 ft the handbook's formulas meet the medium/high-altitude values: L_u = L_v = L_w = h, sigma_u = sigma_w
    t = low_altitude_turbulence(304.8, 10.0)
    np.testing.assert_allclose(t.length_scale_m, (304.8, 304.8, 304.8), rtol=1e-12)
    np.testing.assert_allclose(t.sigma_m_s, (1.0, 1.0, 1.0), rtol=1e-12)
    # at 10 ft: L_u = 10 / (0.177 + 0.00823)^1.2 ft, sigma_u = 0.1 W20 / (0.18523)^0.4
    t = low_altitude_turbulence(3.048, 10.0)
    assert t.length_scale_m[0] == pytest.approx(10 / 0.18523**1.2 * 0.3048, rel=1e-12)
    assert t.sigma_m_s[0] == pytest.approx(1.0 / 0.18523**0.4, rel=1e-12)
    assert t.length_scale_m[2] == pytest.approx(3.048)


def _drag_by_hand(v, d):
    """The drag of docs/model.md from a log's state, in numpy: body drag per axis and each rotor's H-force."""
    q = np.column_stack([d["qw"], d["qx"], d["qy"], d["qz"]])
    vel = np.column_stack([d["vx"], d["vy"], d["vz"]])
    wind = np.column_stack([d["wind_n"], d["wind_e"], d["wind_d"]])
    a = vel - wind
    w, x, y, z = q.T
    R = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    ).transpose(2, 0, 1)
    vb = np.einsum("nji,nj->ni", R, a)  # R^T a
    speed = np.linalg.norm(vb, axis=1)
    f = -speed[:, None] * 0.5 * v.aero_air_density_kg_m3 * np.array(v.aero_drag_area_m2) * vb
    omegas = np.column_stack([d[f"omega{i}"] for i in range(1, 6)])
    fans = np.column_stack([d["alpha"], d["beta"], d["gamma"]])
    for i in range(5):
        if i < 2:
            axis = np.tile([0.0, 0.0, -1.0], (len(speed), 1))
            c = v.aero_central_rotor_drag_kg
        else:
            az = math.radians(v.fan_azimuth_deg[i - 2])
            a_i = fans[:, i - 2]
            axis = np.column_stack([-np.cos(a_i) * math.cos(az), -np.cos(a_i) * math.sin(az), -np.sin(a_i)])
            c = v.aero_fan_rotor_drag_kg
        inplane = vb - np.sum(vb * axis, axis=1)[:, None] * axis
        f += -c * omegas[:, i : i + 1] * inplane
    return f


@pytest.mark.parametrize("mode", ["m1", "m2"])
def test_logged_drag_is_the_hand_computed_drag(mode):
    v = load_vehicle("stevens2012")
    r = simulate(v, "gust-translation", mode=mode, seed=4)
    d = r.data
    logged = np.column_stack([d["aero_fx"], d["aero_fy"], d["aero_fz"]])
    np.testing.assert_allclose(logged, _drag_by_hand(v, d), rtol=1e-9, atol=1e-12)
    assert np.abs(logged).max() > 0.3  # the gust and the move make drag worth checking


def test_steady_wind_equilibrium_is_where_the_position_loop_balances_the_drag():
    # No noise, no turbulence: the PD position loop settles where m kp (reference - position) + the drag's
    # horizontal part = 0 (the tilt then carries m kp e of horizontal thrust).
    sc = load_scenario("hover").replace(
        duration_s=30.0, wind={"mean_m_s": [0.0, 3.0, 0.0]}, noise={"enabled": False}, disturbance={"enabled": False}
    )
    r = simulate("stevens2012", sc, seed=0)
    d = r.data
    end = slice(-200, None)
    v = load_vehicle("stevens2012")
    kp = sc.flight_controller(v).gains.pos_kp
    drag_N = _drag_by_hand(v, d)[end]  # body axes; the vehicle is nearly level, yaw 0
    offset_e = float(np.mean(d["y"][end]))
    assert offset_e > 0.05  # blown downwind (east)
    assert np.std(d["y"][end]) < 1e-4  # settled
    assert v.mass_kg * kp[1] * offset_e == pytest.approx(float(np.mean(drag_N[:, 1])), rel=0.05)


def test_same_seed_same_bytes_and_the_wind_stream_is_its_own():
    sc = load_scenario("hover-wind").replace(duration_s=3.0)
    a = simulate("stevens2012", sc, seed=11).data
    b = simulate("stevens2012", sc, seed=11).data
    c = simulate("stevens2012", sc, seed=12).data
    for k in COLUMNS:
        assert np.array_equal(np.asarray(a[k]), np.asarray(b[k])), k
    assert not np.array_equal(np.asarray(a["wind_n"]), np.asarray(c["wind_n"]))
    # The turbulence has its own stream from the seed: a run slower than the frozen-field floor (1 m/s) logs exactly
    # the wind the model alone gives for that seed, whatever the sensor noise and the flight did.
    calm = _turbulent(sigma_m_s=[0.3, 0.3, 0.2]).replace(duration_s=5.0)
    run = simulate("stevens2012", calm, seed=21).data
    assert np.linalg.norm(np.column_stack([run["vx"], run["vy"], run["vz"]]), axis=1).max() < 1.0
    alone = series(calm, len(run["t"]), 1.0, seed=21)
    assert np.array_equal(np.column_stack([run["wind_n"], run["wind_e"], run["wind_d"]]), alone)


def test_batch_of_one_and_a_lane_among_others_are_the_single_run_with_wind():
    sc = load_scenario("hover-wind").replace(duration_s=3.0)
    single = simulate("stevens2012", sc, seed=5)
    log = np.column_stack([single.data[k] for k in COLUMNS])
    batch = simulate_batch("stevens2012", sc, seeds=[9, 5, 9, 9, 5, 9, 9, 9, 5, 9], log_every=1, threads=2)
    for i in (1, 4, 8):
        assert np.array_equal(log, batch.log[i]), i


def test_runs_without_wind_see_no_wind_and_no_drag():
    d = simulate("stevens2012", "point-to-point", seed=1).data
    for k in ("wind_n", "wind_e", "wind_d", "aero_fx", "aero_fy", "aero_fz"):
        assert not np.any(np.asarray(d[k])), k


def test_monte_carlo_varies_the_wind():
    sc = load_scenario("hover").replace(duration_s=10.0, wind={"mean_m_s": [0.0, 3.0, 0.0]}, noise={"enabled": False})
    p = Perturbation({"wind_speed": ("uniform", 0.9)})
    b = simulate_batch("stevens2012", sc, n=40, seed=2, perturb=p)
    f = b.factors["wind_speed"]
    assert f.min() < 0.3 and f.max() > 1.7
    # drag grows with the wind: the final offset downwind follows the factor
    assert np.corrcoef(f, b.final_state[:, 1])[0, 1] > 0.95


@pytest.mark.parametrize(
    "wind, field",
    [
        ({"turbulence": "dryden"}, "wind.sigma_m_s"),
        ({"turbulence": "dryden", "sigma_m_s": [1, 1, 1]}, "wind.length_scale_m"),
        ({"sigma_m_s": [1, 1, 1], "length_scale_m": [1, 1, 1]}, "wind.sigma_m_s"),
        (
            {"turbulence": "dryden", "sigma_m_s": [1, 1, 1], "length_scale_m": [1, 1, 1], "altitude_m": 10.0},
            "wind.altitude_m",
        ),
        ({"update_hz": 300.0}, "wind.update_hz"),
        ({"gusts": [{"start_s": 1.0, "duration_s": 1.0}]}, "wind.gusts[0].amplitude_m_s"),
        ({"gusts": [{"start_s": 1.0, "duration_s": 1.0, "amplitude_m_s": [1, 0, 0], "size": 2}]}, "wind.gusts[0].size"),
        ({"gusts": [{"start_s": 0.0, "duration_s": 1.0, "amplitude_m_s": [1, 0, 0]}] * 33}, "wind.gusts"),
    ],
)
def test_bad_wind_tables_name_the_field(wind, field):
    with pytest.raises(InputFileError) as e:
        load_scenario("hover").replace(wind=wind)
    assert e.value.field == field


def test_a_vehicle_without_drag_is_refused_for_wind(tmp_path):
    v = load_vehicle("stevens2012").replace(
        aero_drag_area_m2=(0.0, 0.0, 0.0), aero_central_rotor_drag_kg=0.0, aero_fan_rotor_drag_kg=0.0
    )
    with pytest.raises(InputFileError) as e:
        simulate(v, "hover-wind")
    assert e.value.field == "aerodynamics"
    res = run_cli("run", "hover-wind", "--out", str(tmp_path / "o"), "--no-plots", "--quiet")
    assert res.returncode == 0, res.stderr


# ---- the wind's sign conventions and the Dryden process at unit level ------------------------------------------
# docs/model.md "Wind and drag": w_N is the air's velocity (NED), the frozen-field airspeed is |v_N - mean| floored
# at 1 m/s, drag opposes the air-relative velocity v_N - w_N; the turbulence starts in its stationary distribution.


def _airspeed(mean, v):
    p = ffi.new("oc_wind_params *")
    p.mean_N = list(mean)
    return lib.oc_wind_airspeed(p, list(v))


@pytest.mark.parametrize("axis", [0, 1, 2], ids=["north", "east", "down"])
def test_frozen_field_airspeed_is_the_speed_relative_to_the_mean_wind(axis):
    e = np.eye(3)[axis]
    # at rest in a 3 m/s wind: 3; moving with the air: the 1 m/s floor; against it: 6; across it: the hypotenuse
    assert _airspeed(3 * e, 0 * e) == 3.0
    assert _airspeed(3 * e, 3 * e) == 1.0
    assert _airspeed(3 * e, -3 * e) == 6.0
    assert _airspeed(3 * e, 3 * e + 4 * np.roll(e, 1)) == 4.0
    # the floor, at and either side of it
    assert _airspeed(3 * e, 2 * e) == 1.0
    assert _airspeed(3 * e, 1.9 * e) == pytest.approx(1.1, rel=1e-15)
    assert _airspeed(3 * e, 2.1 * e) == 1.0
    rng = np.random.default_rng(axis)
    for _ in range(50):
        mean, v = rng.normal(0, 3, 3), rng.normal(0, 3, 3)
        assert _airspeed(mean, v) == pytest.approx(max(np.linalg.norm(v - mean), 1.0), rel=1e-15)


def _wind_rng(seed):
    """The turbulence's own stream: the run's seed with the bits of "WIND" flipped (docs/model.md)."""
    r = ffi.new("oc_rng *")
    lib.oc_rng_seed(r, seed ^ int.from_bytes(b"WIND", "big"))
    return r


def test_a_flight_steps_its_turbulence_at_the_airspeed_relative_to_the_mean_wind():
    """The log's wind, rebuilt from the log's own velocity: at every update the Dryden filters step at the airspeed
    |v_N - mean| (computed here, floored at 1 m/s) from the wind stream's normals. A flight that moves along,
    across and against a wind with all three components, so that v + mean would give other airspeeds."""
    mean = [2.0, -1.5, 0.5]
    sc = load_scenario("hover-wind").replace(
        duration_s=4.0,
        wind={"mean_m_s": mean},
        reference={"interpolation": "min-jerk", "waypoints": [[0.5, 0.0, 0.0, -1.0, 0.0], [3.0, 1.0, 1.0, -2.0, 0.0]]},
        rates={"log_hz": 1000.0},
    )
    seed = 17
    d = simulate("stevens2012", sc, seed=seed).data
    v_N = np.column_stack([d["vx"], d["vy"], d["vz"]])
    logged = np.column_stack([d["wind_n"], d["wind_e"], d["wind_d"]])
    every = int(round(sc["rates"]["physics_hz"] / sc["wind"]["update_hz"]))
    h = every / sc["rates"]["physics_hz"]
    params = c_wind_params(sc)
    state, out = ffi.new("oc_wind_state *"), ffi.new("double[3]")
    rng = _wind_rng(seed)
    lib.oc_wind_reset(params, state, [lib.oc_rng_normal(rng) for _ in range(lib.OC_WIND_NORMALS)])
    rebuilt = np.empty_like(logged)
    for k in range(len(d["t"])):
        if k > 0 and k % every == 0:
            normals = [lib.oc_rng_normal(rng) for _ in range(lib.OC_WIND_NORMALS)]
            a = v_N[k] - mean
            airspeed = max(math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), 1.0)
            lib.oc_wind_turbulence_step(params, state, airspeed, h, normals)
        lib.oc_wind_velocity(params, state, k / sc["rates"]["physics_hz"], out)
        rebuilt[k] = list(out)
    # the flight moved relative to the air: the sign of mean matters at most updates
    a_minus = np.linalg.norm(v_N - mean, axis=1)
    a_plus = np.linalg.norm(v_N + mean, axis=1)
    assert np.mean(np.abs(a_minus - a_plus) > 0.1) > 0.5
    np.testing.assert_allclose(logged, rebuilt, rtol=1e-12, atol=1e-12)


def test_the_wind_is_the_airs_velocity_and_drag_opposes_the_airspeed():
    """NED, the wind is where the air goes: a vehicle at rest in it is pushed along it (f = -k (v - w) with v = 0),
    and a PD loop without integral action settles downwind on every axis (the air rising lifts it)."""
    mean = np.array([2.0, -1.5, -1.0])
    sc = load_scenario("hover").replace(
        duration_s=20.0, wind={"mean_m_s": list(mean)}, noise={"enabled": False}, disturbance={"enabled": False}
    )
    d = simulate("stevens2012", sc, seed=0).data
    logged_wind = np.column_stack([d["wind_n"], d["wind_e"], d["wind_d"]])
    np.testing.assert_array_equal(logged_wind, np.broadcast_to(mean, logged_wind.shape))
    # at t = 0 the vehicle is at rest and level with yaw 0: body axes are NED, the drag is along the wind
    f0 = np.array([d["aero_fx"][0], d["aero_fy"][0], d["aero_fz"][0]])
    assert np.all(np.sign(f0) == np.sign(mean)), f0
    np.testing.assert_allclose(f0, _drag_by_hand(load_vehicle("stevens2012"), {k: d[k][:1] for k in d})[0], rtol=1e-12)
    # settled downwind: the offset from the hover point has the wind's sign on each axis
    offset = np.array([d["x"][-1], d["y"][-1], d["z"][-1] - (-1.0)])
    assert np.all(np.sign(offset) == np.sign(mean)) and np.all(np.abs(offset) > 0.01), offset


def _ensemble(n_seeds, rows):
    """Rows ``rows`` of the turbulence (no mean wind) of seeds 0..n_seeds-1, each its own run's stream."""
    sc = _turbulent()
    out = np.empty((n_seeds, len(rows), 3))
    for s in range(n_seeds):
        out[s] = series(sc, rows[-1] + 1, V_M_S, seed=s)[rows]
    return out


@pytest.fixture(scope="module")
def ensemble():
    # u and v: T = 4 s = 400 samples, w: T = 1 s = 100 samples at 100 Hz
    return _ensemble(20000, [0, 25, 100, 200, 400, 800])


def test_dryden_first_sample_is_in_the_stationary_distribution(ensemble):
    """Across 20,000 seeds the first sample (the reset state) has each axis's variance sigma^2, no mean, and the
    axes uncorrelated; the later samples keep that variance (the run starts in developed turbulence)."""
    n = ensemble.shape[0]
    se = math.sqrt(2.0 / n)  # standard error of a sample variance, relative
    for row in range(ensemble.shape[1]):
        x = ensemble[:, row, :]
        for axis in range(3):
            assert x[:, axis].var() / SIGMA[axis] ** 2 == pytest.approx(1.0, abs=5 * se), (row, axis)
            assert abs(x[:, axis].mean()) < 5 * SIGMA[axis] / math.sqrt(n), (row, axis)
        c = np.corrcoef(x.T)
        assert np.all(np.abs(c[np.triu_indices(3, 1)]) < 5 / math.sqrt(n)), (row, c)


def test_dryden_ensemble_correlation_is_the_mil_f_8785c_form(ensemble):
    """The correlation between the first sample and later ones across seeds: the first-order form's R(tau) /
    sigma^2 = exp(-tau / T) for u, the second-order form's exp(-tau / T) (1 - tau / (2 T)) for v and w, T = L / V."""
    rows = [0, 25, 100, 200, 400, 800]
    n = ensemble.shape[0]
    for j, lag in enumerate(rows[1:], start=1):
        tau = lag / RATE_HZ
        for axis in range(3):
            T = LENGTH[axis] / V_M_S
            expected = math.exp(-tau / T) * (1.0 if axis == 0 else 1.0 - tau / (2 * T))
            got = np.corrcoef(ensemble[:, 0, axis], ensemble[:, j, axis])[0, 1]
            assert got == pytest.approx(expected, abs=5 / math.sqrt(n)), (lag, axis, got, expected)


def _drag_wrench_by_hand(v, q, vel, wind, omegas, fans):
    """docs/model.md's drag for one state: body drag at the centre of mass, each rotor's H-force in its disc at its
    hub (central rotors at the centre of mass, fans at l (cos az, sin az, 0)), tau = sum r_i x f_i. Body axes."""
    R = oracle_rotation(q)
    vb = R.T @ (np.asarray(vel) - np.asarray(wind))
    f = -np.linalg.norm(vb) * 0.5 * v.aero_air_density_kg_m3 * np.array(v.aero_drag_area_m2) * vb
    tau = np.zeros(3)
    for i in range(5):
        if i < 2:
            d, r, c = np.array([0.0, 0.0, -1.0]), np.zeros(3), v.aero_central_rotor_drag_kg
        else:
            az, a = math.radians(v.fan_azimuth_deg[i - 2]), fans[i - 2]
            d = np.array([-math.cos(a) * math.cos(az), -math.cos(a) * math.sin(az), -math.sin(a)])
            r = v.arm_length_m * np.array([math.cos(az), math.sin(az), 0.0])
            c = v.aero_fan_rotor_drag_kg
        fi = -c * omegas[i] * (vb - (vb @ d) * d)
        f += fi
        tau += np.cross(r, fi)
    return f, tau


def oracle_rotation(q):
    w, x, y, z = np.asarray(q) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def test_the_lanes_drag_force_and_torque_are_the_docs_formula():
    """The SIMD lanes (what every flight and batch steps) with the drag on minus the same lanes with it off: the
    change of m v' is R f_drag and of J omega' the drag's torque, each against the docs' formula by hand, for eight
    lanes of random attitudes, velocities, winds, rotor speeds and fan tilts (airborne: no ground contact)."""
    v = load_vehicle("stevens2012")
    L = lib.OC_LANES
    lp, work, inp = ffi.new("oc_lanes_params *"), ffi.new("oc_lanes_work *"), ffi.new("oc_lanes_inputs *")
    x = np.zeros((lib.OC_NX_PLANT, L))
    rng = np.random.default_rng(12)
    cases = []
    for lane in range(L):
        lib.oc_lanes_set_vehicle(lp, work, lane, v.c_params, v.c_cache)
        q = rng.normal(0, 1, 4)
        q /= np.linalg.norm(q)
        pos, vel, rate = np.array([0.0, 0.0, -5.0]), rng.normal(0, 4, 3), rng.normal(0, 1, 3)
        wind = rng.normal(0, 4, 3)
        speeds = rng.uniform(0.2, 1.0, 5) * np.array(v.rotor_speed_max_rad_s)
        fans = rng.uniform(math.radians(20), math.radians(160), 3)
        x[0:3, lane], x[3:6, lane], x[6:10, lane], x[10:13, lane] = pos, vel, q, rate
        x[13:18, lane], x[18:21, lane] = speeds, fans
        for i in range(5):
            inp.cmd[i][lane] = speeds[i]
        for i in range(3):
            inp.cmd[5 + i][lane] = fans[i]
            inp.wind[i][lane] = wind[i]
        cases.append((q, vel, wind, speeds, fans))

    def derivative(aero):
        inp.aero = aero
        xdot = np.zeros_like(x)
        lib.oc_lanes_derivative(
            lp,
            work,
            inp,
            0,
            ffi.cast(f"double (*)[{L}]", ffi.from_buffer("double[]", x)),
            ffi.cast(f"double (*)[{L}]", ffi.from_buffer("double[]", xdot)),
        )
        return xdot

    with_drag, without = derivative(1), derivative(0)
    J = np.array(v.inertia_kg_m2)
    for lane, (q, vel, wind, speeds, fans) in enumerate(cases):
        f, tau = _drag_wrench_by_hand(v, q, vel, wind, speeds, fans)
        force_N = v.mass_kg * (with_drag[3:6, lane] - without[3:6, lane])
        torque_B = J * (with_drag[10:13, lane] - without[10:13, lane])
        np.testing.assert_allclose(force_N, oracle_rotation(q) @ f, rtol=1e-9, atol=1e-12 * np.abs(f).max())
        np.testing.assert_allclose(torque_B, tau, rtol=1e-9, atol=1e-12 * np.abs(tau).max())
        assert np.all(np.abs(tau) > 1e-4), tau  # every component of the torque is there to check
        np.testing.assert_array_equal(with_drag[:3, lane], without[:3, lane])


def test_a_steady_m2_hover_in_wind_balances_the_drags_pitch_torque():
    """M2 in a steady 3 m/s north wind: the fans tilt to hold the vehicle against the drag, and their H-forces (tilted
    discs, off the centre of mass) pitch it. Settled (no noise, no turbulence, rates at 1e-8 rad/s), the rotors'
    torque (eq. 2 from the logged speeds and angles) and the drag's (docs/model.md by hand from the logged state)
    cancel: the flight's outcome depends on the drag's torque as the lanes compute it."""
    v = load_vehicle("stevens2012")
    sc = load_scenario("hover").replace(
        duration_s=30.0, wind={"mean_m_s": [3.0, 0.0, 0.0]}, noise={"enabled": False}, disturbance={"enabled": False}
    )
    d = simulate(v, sc, mode="m2", seed=0).data
    i = len(d["t"]) - 1
    q = [d[k][i] for k in ("qw", "qx", "qy", "qz")]
    vel = [d[k][i] for k in ("vx", "vy", "vz")]
    wind = [d[k][i] for k in ("wind_n", "wind_e", "wind_d")]
    speeds = [d[f"omega{k}"][i] for k in range(1, 6)]
    fans = [d[k][i] for k in ("alpha", "beta", "gamma")]
    rates = [d[k][i] for k in ("p", "q", "r")]
    assert np.abs(rates).max() < 1e-6
    _, tau_drag = _drag_wrench_by_hand(v, q, vel, wind, speeds, fans)
    tau_rotors = paper_torque_B(v, speeds, fans, rates)
    assert abs(tau_drag[1]) > 3e-3  # 4.5 mN m of pitch
    # cancel to 2e-6 of it (the rates still move at 1e-8 rad/s)
    np.testing.assert_allclose(tau_rotors + tau_drag, 0.0, atol=1e-4 * abs(tau_drag[1]))

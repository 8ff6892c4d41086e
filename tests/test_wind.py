"""Wind and drag: the Dryden turbulence against its analytic spectrum, variance and correlation, the gusts' shapes,
the handbook's low-altitude parameters, the drag in the log against a hand computation from the logged state, the
equilibrium a PD loop finds in steady wind, and the promises every run keeps (same seed, same bytes; a batch of
one is the single run; runs without wind unchanged)."""

import math

import numpy as np
import pytest
from command_line import run_cli
from scipy import signal

from omnicopter import InputFileError, load_scenario, load_vehicle, simulate
from omnicopter.batch import Perturbation, simulate_batch
from omnicopter.results import COLUMNS
from omnicopter.wind import low_altitude_turbulence, series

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

"""Logs the ecosystem reads and a replay you can look at: log.mcap read back channel by channel, the replay page
opened in headless Chromium (drawn, no script errors, the pose following the time), the Monte Carlo envelope page,
and the video."""

import json
import os
import shutil
import subprocess
import time

import numpy as np
import pytest
from command_line import run_cli

from omnicopter import model, replay, simulate

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    res = run_cli("run", "gust-translation", "--mode", "m2", "--seed", "3", "--out", str(d), "--no-plots", "--quiet")
    assert res.returncode == 0, res.stderr
    return d


def test_mcap_has_every_channel_and_message(run_dir):
    pytest.importorskip("mcap")
    from mcap.reader import make_reader

    from omnicopter.results import SimResult

    result = SimResult.load(run_dir)
    rows = len(result.t)
    with open(run_dir / "log.mcap", "rb") as fh:
        reader = make_reader(fh)
        summary = reader.get_summary()
        channels = {ch.topic: (summary.schemas[ch.schema_id].name, cid) for cid, ch in summary.channels.items()}
        counts = {t: summary.statistics.channel_message_counts[cid] for t, (_, cid) in channels.items()}
        assert channels["/tf"][0] == "foxglove.FrameTransform"
        assert channels["/vehicle"][0] == "foxglove.SceneUpdate"
        assert {t: n for t, (n, _) in channels.items() if t.startswith("/") and n.startswith("omnicopter.")} == {
            "/reference": "omnicopter.Reference",
            "/state": "omnicopter.State",
            "/controls": "omnicopter.Controls",
            "/rotors": "omnicopter.Rotors",
            "/saturation": "omnicopter.Saturation",
            "/wind": "omnicopter.Wind",
        }
        assert counts["/tf"] == 1 + 4 * rows  # world -> ned once; body and three fans per sample
        assert counts["/vehicle"] == 1
        for topic in ("/reference", "/state", "/controls", "/rotors", "/saturation", "/wind"):
            assert counts[topic] == rows, topic
        k = rows // 2
        t_k = float(result.t[k])
        fans = np.array([result.data[c][k] for c in ("alpha", "beta", "gamma")])
        axes = model.rotor_axes("stevens2012", fans)
        seen = {}
        for _schema, channel, message in reader.iter_messages(topics=["/tf", "/state"]):
            if abs(message.log_time - round(t_k * 1e9)) > 0:
                continue
            m = json.loads(message.data)
            seen[(channel.topic, m.get("child_frame_id"))] = m
    body = seen[("/tf", "base_link")]
    assert body["parent_frame_id"] == "ned"
    assert [body["translation"][a] for a in "xyz"] == pytest.approx([result.data[c][k] for c in ("x", "y", "z")])
    assert [body["rotation"][a] for a in "wxyz"] == pytest.approx([result.data[c][k] for c in ("qw", "qx", "qy", "qz")])
    for i in range(3):
        fan = seen[("/tf", f"fan{i + 3}")]
        q = fan["rotation"]
        R = model.rotation_matrix([q["w"], q["x"], q["y"], q["z"]])
        assert R[:, 2] == pytest.approx(axes[2 + i], abs=1e-9)  # the fan frame's z is its thrust axis
    assert seen[("/state", None)]["x"] == pytest.approx(result.data["x"][k])


def test_export_mcap_rewrites_the_same_bytes(run_dir, tmp_path):
    pytest.importorskip("mcap")
    first = (run_dir / "log.mcap").read_bytes()
    res = run_cli("export", "mcap", str(run_dir), "--quiet")
    assert res.returncode == 0, res.stderr
    assert (run_dir / "log.mcap").read_bytes() == first
    bad = run_cli("export", "mcap", str(tmp_path))
    assert bad.returncode == 2 and "run.json" in bad.stderr and "Traceback" not in bad.stderr


def _chromium(url: str, *extra: str) -> subprocess.CompletedProcess:
    # the browser is not under test: without the sanitizer runtime scripts/test_sanitized.sh preloads into Python
    env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    return subprocess.run(
        [
            CHROMIUM,
            "--headless=new",
            "--no-sandbox",
            "--disable-gpu",
            "--use-gl=swiftshader",
            "--enable-unsafe-swiftshader",
            "--window-size=1400,900",
            "--virtual-time-budget=5000",
            "--enable-logging=stderr",
            "--v=0",
            *extra,
            url,
        ],
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
    )


def _dom_data(html: str) -> dict:
    import re

    body = re.search(r"<body([^>]*)>", html).group(1)
    attrs = dict(re.findall(r'data-([a-z]+)="([^"]*)"', body))
    return {k: v.replace("&quot;", '"') for k, v in attrs.items()}


def test_the_page_is_one_file_with_no_network(run_dir):
    page = replay.write(run_dir).read_text()
    assert "<script src" not in page and "<link" not in page and "import(" not in page
    assert "Three.js Authors" in page and "uPlot" in page  # inlined, not fetched


@pytest.mark.skipif(CHROMIUM is None, reason="needs Debian's chromium (scripts/test.sh installs it as root)")
def test_the_page_draws_in_chromium_and_follows_the_time(run_dir, tmp_path):
    from matplotlib import image

    page = replay.write(run_dir)
    url = page.resolve().as_uri()
    t0 = time.perf_counter()
    shot = tmp_path / "shot.png"
    res = _chromium(url + "?t=2.5", f"--screenshot={shot}")
    load_s = time.perf_counter() - t0
    assert shot.exists(), res.stderr[-2000:]
    pixels = image.imread(shot)[..., :3]
    assert pixels.std() > 0.05  # not blank
    assert np.mean(np.abs(pixels - 1.0).sum(axis=2) > 0.1) > 0.05  # more than a few per cent drawn
    console_errors = [
        line for line in res.stderr.splitlines() if "CONSOLE" in line and ("Uncaught" in line or "Error" in line)
    ]
    assert not console_errors
    poses = {}
    for t in (0.5, 3.5):
        dom = _chromium(f"{url}?t={t}", "--dump-dom").stdout
        data = _dom_data(dom)
        assert data.get("ready") == "1" and data.get("errors") == "0", data
        poses[t] = json.loads(data["pose"])
    from omnicopter.results import SimResult

    result = SimResult.load(run_dir)
    for t, pose in poses.items():
        k = int(np.searchsorted(result.t, t - 1e-9))
        assert pose["t"] == pytest.approx(float(result.t[k]))
        assert pose["p"] == pytest.approx([float(result.data[c][k]) for c in ("x", "y", "z")], abs=1e-5)
    assert np.linalg.norm(np.subtract(poses[3.5]["p"], poses[0.5]["p"])) > 0.2  # the vehicle moved
    assert load_s < 60


@pytest.mark.skipif(CHROMIUM is None, reason="needs Debian's chromium")
def test_the_monte_carlo_page_shows_the_envelope(tmp_path):
    d = tmp_path / "mc"
    res = run_cli("montecarlo", "hover", "-n", "12", "--out", str(d), "--quiet")
    assert res.returncode == 0, res.stderr
    res = run_cli("replay", str(d), "--quiet")
    assert res.returncode == 0, res.stderr
    html = (d / "replay.html").read_text()
    data = json.loads(html.split("const DATA = ", 1)[1].split(";</script>", 1)[0])
    assert data["kind"] == "envelope" and len(data["paths"]) == 12
    dom = _dom_data(_chromium((d / "replay.html").resolve().as_uri() + "?t=5", "--dump-dom").stdout)
    assert dom.get("ready") == "1" and dom.get("errors") == "0", dom


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="needs ffmpeg")
def test_video(run_dir, tmp_path):
    out = tmp_path / "flight.mp4"
    res = run_cli("replay", str(run_dir), "--video", str(out), "--fps", "10", "--quiet")
    assert res.returncode == 0, res.stderr
    head = out.read_bytes()[:12]
    assert head[4:8] == b"ftyp" and out.stat().st_size > 10_000


def test_replay_of_a_folder_that_is_neither():
    r = simulate("stevens2012", "hover", seed=1)
    assert r.metrics["final_error_m"] >= 0
    res = run_cli("replay", "/nonexistent-folder")
    assert res.returncode == 2 and "neither a run folder" in res.stderr

"""`cosim plot --track` (a TestRun's top view, PNG and SVG) and `cosim plot --animate` (the
car moving along the track, GIF): valid files of the stated size, the route and the friction
patches drawn where the system puts them, the frame count duration * fps; bad arguments get
one `error:` line and exit 1."""

from __future__ import annotations

import math
import struct
import xml.etree.ElementTree as ET

import pytest
from PIL import Image

from cosim_helpers import assert_clean_error, check_ok, lab_system, run_cosim

SVG = "{http://www.w3.org/2000/svg}"


@pytest.fixture(scope="module")
def split_mu(tmp_path_factory):
    d = tmp_path_factory.mktemp("track")
    out = d / "split_mu.csv"
    check_ok(run_cosim(["run", lab_system("exp6_split_mu_braking"), "--output", out, "--quiet"]))
    return out


@pytest.fixture(scope="module")
def wet_bend(tmp_path_factory):
    d = tmp_path_factory.mktemp("bend")
    out = d / "wet_bend.csv"
    check_ok(run_cosim(["run", lab_system("exp6_wet_bend"), "--output", out, "--quiet"]))
    return out


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_png_top_view(split_mu, tmp_path):
    out = tmp_path / "top.png"
    proc = check_ok(run_cosim(["plot", split_mu, "--track", "--system",
                               lab_system("exp6_split_mu_braking"), "-o", out]))
    assert "1 patch(es)" in proc.stdout
    w, h = png_size(out)
    assert w == 1000 and 400 < h <= 1060
    img = Image.open(out).convert("RGB")
    assert img.size == (w, h)
    # the picture is not blank: the path's colours (viridis) and the ice patch (light blue)
    colours = {img.getpixel((x, y)) for x in range(0, img.size[0], 4) for y in range(0, img.size[1], 4)}
    assert len(colours) > 50


def test_svg_top_view_has_route_patch_and_path(wet_bend, tmp_path):
    out = tmp_path / "top.svg"
    check_ok(run_cosim(["plot", wet_bend, "--track", "--system", lab_system("exp6_wet_bend"),
                        "-o", out, "--markers", "10", "--title", "wet bend"]))
    root = ET.parse(out).getroot()
    assert root.tag == f"{SVG}svg"
    texts = [(t.text or "").strip() for t in root.iter(f"{SVG}text")]
    joined = " ".join(texts)
    # the legend names the route (the oval: 2 * 300 + 2 pi 100 m), the wet patch, the colour
    assert f"route ({2 * 300 + 2 * math.pi * 100:.0f} m)" in joined, texts
    assert "wet 380..520 m" in joined, texts
    assert "car.Car.v" in joined
    # markers every 10 s: 0 s .. 50 s for a 51.4 s run
    for t in range(0, 51, 10):
        assert f"{t} s" in texts, texts
    assert "wet bend" in texts
    # the driven path: one segment per row (polyline elements)
    lines = list(root.iter(f"{SVG}polyline")) + list(root.iter(f"{SVG}path"))
    assert len(lines) > 1000
    polygons = list(root.iter(f"{SVG}polygon"))
    assert len(polygons) > 100  # the road and the patch as strips


def test_without_system_draws_only_the_path(split_mu, tmp_path):
    out = tmp_path / "path.svg"
    proc = check_ok(run_cosim(["plot", split_mu, "--track", "-o", out, "--color", "car.Car.ax"]))
    assert "no route" in proc.stdout
    root = ET.parse(out).getroot()
    joined = " ".join(t.text or "" for t in root.iter(f"{SVG}text"))
    assert "car.Car.ax" in joined and "route (" not in joined


@pytest.mark.parametrize("fps,duration", [(10, 3.0), (25, 1.0), (7, 1.3)])
def test_gif_animation_frames_and_size(split_mu, tmp_path, fps, duration):
    out = tmp_path / "car.gif"
    proc = check_ok(run_cosim(["plot", split_mu, "--animate", out, "--system",
                               lab_system("exp6_split_mu_braking"), "--fps", fps,
                               "--duration", duration]))
    frames = round(duration * fps)
    assert f"{frames} frames" in proc.stdout
    img = Image.open(out)
    assert img.format == "GIF"
    assert img.size == (640, 480)
    assert img.n_frames == frames
    # GIF delays are in hundredths of a second
    assert img.info["duration"] == pytest.approx(1000 / fps, abs=10)
    # the car moves: the first and last frames differ
    first = img.convert("RGB").tobytes()
    img.seek(frames - 1)
    assert img.convert("RGB").tobytes() != first


@pytest.mark.parametrize("args,message", [
    (["--track", "-o", "{d}/x.jpg"], ".png or .svg"),
    (["--animate", "{d}/x.png"], "must end in .gif"),
    (["--track", "--color", "nope", "-o", "{d}/x.png"], "--color nope"),
    (["--track", "--markers=-1", "-o", "{d}/x.png"], "--markers -1"),
    (["--animate", "{d}/x.gif", "--duration", "0"], "--duration 0"),
    (["--animate", "{d}/x.gif", "--duration", "1000", "--fps", "50"], "frames"),
    (["--animate", "{d}/x.gif", "--view=-3"], "--view -3"),
    (["--track", "--system", "{d}/none.ssp", "-o", "{d}/x.png"], "none.ssp"),
    (["--color", "car.Car.v"], "--track and --animate"),
])
def test_bad_arguments(split_mu, tmp_path, args, message):
    args = [a.replace("{d}", str(tmp_path)) for a in args]
    proc = run_cosim(["plot", split_mu, *args])
    assert proc.returncode == 1, proc.stderr
    assert_clean_error(proc, message)


def test_animation_needs_the_tyre_forces(wet_bend, tmp_path):
    """exp6_wet_bend records Car.Fy* but not Car.Yaw: the error names the column."""
    proc = run_cosim(["plot", wet_bend, "--animate", tmp_path / "x.gif"])
    assert proc.returncode == 1
    assert_clean_error(proc, "Car.Yaw")

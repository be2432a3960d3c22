#!/usr/bin/env python3
"""Benchmarks of the Python package (docs/performance.md, "Python"), in one run:

1. Per-frame overhead of `lightshop` against `lsrender`: the same scene and program (the refocus
   example), the same frame size, timed the same way (`Renderer.draw` and `lsrender --bench`:
   one draw and glFinish per frame, after a warm-up). Target: at most 5 % more per frame.
2. Refocusing the HCI capture: `lightshop` (a 9×9 thin lens whose samples sit on the cameras)
   against a numpy shift-and-add of the same views with bilinear shifts (bench/hci_refocus_numpy.py's
   maths, separable), the same focus; the two results are compared too, and lightshop's time is
   split into the first frame, the draw and the read-back. Target: at least 10× faster.

usage: python_bench.py [--build BUILD] [--frames N] [--rounds R]
(with the package installed, e.g. BUILD/python-venv/bin/python; the HCI part needs ../shared/data)
"""
from __future__ import annotations

import argparse
import os
import pathlib
import re
import statistics
import subprocess
import sys
import time

import numpy as np

from hci_refocus_numpy import shifted  # bench/: the directory of this script

import lightshop as ls

ROOT = pathlib.Path(__file__).resolve().parents[1]


def lsrender_frame_ms(lsrender: str, scene: pathlib.Path, program: pathlib.Path, size: int, frames: int) -> float:
    out = subprocess.run([lsrender, str(scene), str(program), "--size", f"{size}x{size}", "--bench", str(frames)],
                         capture_output=True, text=True, check=True, env=dict(os.environ, MESA_SHADER_CACHE_DISABLE="true"))
    return float(re.search(r"frame_ms median=([0-9.]+)", out.stdout).group(1))


def lightshop_frame_ms(scene: pathlib.Path, program: pathlib.Path, size: int, frames: int) -> float:
    r = ls.Renderer(scene, width=size, height=size)
    r.load_program(program)
    r.draw()  # warm-up, as lsrender --bench does
    ms = []
    for _ in range(frames):
        t0 = time.perf_counter()
        r.draw()
        ms.append((time.perf_counter() - t0) * 1000)
    return statistics.median(ms)


def shift_and_add(views: np.ndarray, d: float) -> np.ndarray:
    """Linear premultiplied views [n, n, h, w, 4] refocused at disparity d (pixels per view step):
    each view shifted by d·(index − centre) with bilinear interpolation, clamped at the edges, and
    averaged. The shift is the same for every pixel of a view, so the interpolation is separable:
    rows are gathered once per view and columns once per row of the result, which is faster than a
    2D gather (shift_and_add_2d) and gives the same numbers."""
    n, _, h, w, _ = views.shape
    centre = (n - 1) / 2.0
    xs = np.arange(w, dtype=np.float32)
    ys = np.arange(h, dtype=np.float32)
    out = np.zeros((h, w, 4), np.float32)
    for row in range(n):
        sy = np.clip(ys - d * (row - centre), 0, h - 1)
        y0 = np.floor(sy).astype(np.intp)
        y1 = np.minimum(y0 + 1, h - 1)
        fy = (sy - y0)[:, None, None]
        for col in range(n):
            sx = np.clip(xs - d * (col - centre), 0, w - 1)
            x0 = np.floor(sx).astype(np.intp)
            x1 = np.minimum(x0 + 1, w - 1)
            fx = (sx - x0)[None, :, None]
            top, bottom = views[row, col][y0], views[row, col][y1]
            out += (top[:, x0] * (1 - fx) + top[:, x1] * fx) * (1 - fy) + (bottom[:, x0] * (1 - fx) + bottom[:, x1] * fx) * fy
    return out / (n * n)


def shift_and_add_2d(views: np.ndarray, d: float) -> np.ndarray:
    """The same as shift_and_add with a 2D gather per view (bench/hci_refocus_numpy.py's `shifted`)."""
    n, _, h, w, _ = views.shape
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    centre = (n - 1) / 2.0
    out = np.zeros((h, w, 4), np.float32)
    for row in range(n):
        for col in range(n):
            out += shifted(views[row, col], xs, ys, d * (col - centre), d * (row - centre))
    return out / (n * n)


def timed(f, rounds: int):
    """Median wall and process-CPU seconds of `rounds` calls (CPU time includes the GL driver's
    threads, which waiting for a core on a loaded machine does not inflate), and the last result."""
    wall, cpu, result = [], [], None
    for _ in range(rounds):
        w0, c0 = time.perf_counter(), time.process_time()
        result = f()
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), statistics.median(cpu), result


# Lens samples exactly on the 9×9 cameras (the lens is as wide as the camera plane).
CAMERA_LENS = """LtColor main(LtVec2 p) {
  LtColor c = LtVec4(0, 0, 0, 0);
  for (LtInt j = 0; j < 9; j += 1)
    for (LtInt i = 0; i < 9; i += 1)
      c += LiSampleLF(0, LiGetRay(0, p, LtVec2(-1.0 + i / 4.0, 1.0 - j / 4.0)));
  return c / 81.0;
}
"""


def hci_refocus(rounds: int) -> None:
    folder = pathlib.Path(os.environ.get("LIGHTSHOP_DATA", ROOT.parent / "shared" / "data")) / "hci-antinous-9x9-512"
    if not folder.exists():
        print(f"hci: skipped ({folder} is absent)")
        return
    t0 = time.perf_counter()
    field = ls.LightField.import_source("hci", folder)
    load_s = time.perf_counter() - t0
    g = field.geometry
    w, h, n = field.width, field.height, field.cols
    pixel = (g.st_max[0] - g.st_min[0]) / w
    baseline = (g.uv_max[0] - g.uv_min[0]) / (n - 1)
    F = g.uv_z - g.st_z
    d = 1.0  # disparity in focus: pixels per view step
    scene = ls.Scene()
    scene.add_camera(position=(0, 0, g.uv_z), lower_left=(g.st_min[0], g.st_min[1], g.st_z),
                     right=(g.st_max[0] - g.st_min[0], 0, 0), up=(0, g.st_max[1] - g.st_min[1], 0),
                     lens_width=g.uv_max[0] - g.uv_min[0], lens_height=g.uv_max[1] - g.uv_min[1],
                     focal_distance=F / (1 + d * pixel / baseline))
    scene.add_lightfield(field, wrap="clamp")
    w0 = time.perf_counter()
    r = ls.Renderer(scene, CAMERA_LENS, width=w, height=h)
    image = r.render()  # the first frame: texture upload, program link, the driver's shader compile
    first_s = time.perf_counter() - w0
    draw_s, draw_cpu, _ = timed(r.draw, rounds)  # the shader alone (one draw, glFinish)
    gpu_s, gpu_cpu, image = timed(r.render, rounds)  # draw + read-back into numpy
    linear = field.linear()
    cpu_s, cpu_cpu, reference = timed(lambda: shift_and_add(linear, d), max(1, rounds // 3))
    check = shift_and_add_2d(linear, d)
    diff = np.abs(image - reference)
    print(f"hci: import {load_s:.2f} s; refocus {w}x{h} from {n}x{n} views at disparity {d}; "
          f"load average {os.getloadavg()[0]:.1f}")
    print(f"hci: lightshop first frame (upload, link, shader compile) {first_s * 1000:.0f} ms; then per image: "
          f"draw {draw_s * 1000:.0f} ms, with read-back {gpu_s * 1000:.0f} ms (read-back {max(0.0, gpu_s - draw_s) * 1000:.0f} ms)")
    print(f"hci: numpy shift-and-add {cpu_s * 1000:.0f} ms (median of {max(1, rounds // 3)}); "
          f"lightshop {cpu_s / gpu_s:.1f}x faster (wall), {cpu_cpu / gpu_cpu:.1f}x less CPU time "
          f"({gpu_cpu * 1000:.0f} ms against {cpu_cpu * 1000:.0f} ms)")
    print(f"hci: same result: max |difference| {diff.max():.4f}, mean {diff.mean():.5f} (linear, 0..1); "
          f"separable and 2D-gather numpy differ by {np.abs(check - reference).max():.2g}")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--build", default=str(ROOT / "build"))
    p.add_argument("--frames", type=int, default=30)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--size", type=int, default=512)
    a = p.parse_args()
    lsrender = os.path.join(a.build, "lsrender-cli", "lsrender")
    example = pathlib.Path(a.build) / "tests" / "runtime" / "examples" / "refocus"
    if not (example / "data" / "cards.lsf").exists():
        example = ROOT / "examples" / "refocus"
    scene, program = example / "scene.toml", example / "refocus.lsl"
    if not (example / "data" / "cards.lsf").exists():
        sys.exit(f"{example}/data/cards.lsf is missing: run examples/make-data.sh first")
    print(f"renderer: {ls.Renderer(width=8, height=8).device}")
    # Alternate the two, several rounds, so that load on the machine falls on both alike.
    cli, py = [], []
    for _ in range(a.rounds):
        cli.append(lsrender_frame_ms(lsrender, scene, program, a.size, a.frames))
        py.append(lightshop_frame_ms(scene, program, a.size, a.frames))
    c, q = statistics.median(cli), statistics.median(py)
    print(f"frame: lsrender {c:.2f} ms, lightshop {q:.2f} ms per {a.size}x{a.size} frame of the refocus example "
          f"(medians of {a.rounds} rounds of {a.frames} frames): overhead {100 * (q / c - 1):+.1f} %")
    hci_refocus(a.rounds)
    return 0


if __name__ == "__main__":
    sys.exit(main())

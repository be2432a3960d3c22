#!/usr/bin/env python3
"""Refocuses the HCI benchmark's "antinous" capture at the depths its ground truth gives, through
`lightshop`, and plots the focal sweep with matplotlib (docs/images/hci-focal-sweep.png).

For four disparities evenly spaced between the 5th and 98th percentiles of gt_disp_lowres.pfm a
thin lens as wide as the camera plane is focused at the depth of that disparity; the panels show
each refocused image with the pixels whose true disparity is within 0.25 of it outlined, and the
ground-truth disparity map. The sharp parts of each image are where the outline says.

usage: hci_focal_sweep.py [DATA_FOLDER] [-o OUT.png]
(needs the package installed and matplotlib: python/requirements-examples.txt)
"""
from __future__ import annotations

import argparse
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lightshop as ls  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]

# The paper's focusing loop (§7.2) with 9×9 lens samples over the whole lens.
PROGRAM = """uniform LtFloat stepSize = 0.222;
LtColor main(LtVec2 p) {
  LtColor c = LtVec4(0, 0, 0, 0);
  LtFloat count = 0;
  for (LtFloat i = -1; i < 1; i += stepSize)
    for (LtFloat j = -1; j < 1; j += stepSize) {
      c += LiSampleLF(antinous, LiGetRay(0, p, LtVec2(i + stepSize / 2, j + stepSize / 2)));
      count += 1;
    }
  return c / count;
}
"""


def read_pfm(path: pathlib.Path) -> np.ndarray:
    """A greyscale PFM as float32 rows top first (the file stores them bottom first)."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"Pf":
            sys.exit(f"{path}: not a greyscale PFM")
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(w * h * 4), dtype="<f4" if scale < 0 else ">f4").reshape(h, w)
    return np.flipud(data).astype(np.float32)


def main() -> int:
    p = argparse.ArgumentParser(description="HCI focal sweep through lightshop")
    p.add_argument("data", nargs="?", default=os.environ.get("LIGHTSHOP_DATA", ROOT.parent / "shared" / "data"))
    p.add_argument("-o", "--output", default=ROOT / "docs" / "images" / "hci-focal-sweep.png")
    a = p.parse_args()
    folder = pathlib.Path(a.data) / "hci-antinous-9x9-512"
    if not (folder / "gt_disp_lowres.pfm").exists():
        sys.exit(f"{folder} is absent (pass the data folder)")

    field = ls.LightField.import_source("hci", folder)
    gt = read_pfm(folder / "gt_disp_lowres.pfm")
    g = field.geometry
    pixel = (g.st_max[0] - g.st_min[0]) / field.width
    baseline = (g.uv_max[0] - g.uv_min[0]) / (field.cols - 1)
    F = g.uv_z - g.st_z
    # A point of disparity d (pixels per view step) is in focus at F / (1 + d · pixel / baseline).
    # Four depths evenly spaced from the far background to the nearest curls.
    disparities = [float(d) for d in np.linspace(np.percentile(gt, 5), np.percentile(gt, 98), 4)]

    scene = ls.Scene()
    scene.add_camera("lens", position=(0, 0, g.uv_z), lower_left=(g.st_min[0], g.st_min[1], g.st_z),
                     right=(g.st_max[0] - g.st_min[0], 0, 0), up=(0, g.st_max[1] - g.st_min[1], 0),
                     lens_width=g.uv_max[0] - g.uv_min[0], lens_height=g.uv_max[1] - g.uv_min[1])
    scene.add_lightfield(field, name="antinous", wrap="clamp")
    r = ls.Renderer(scene, PROGRAM, width=field.width, height=field.height)
    # One frame per depth: only the camera's focal distance changes between them.
    frames = r.render_sequence([{"cameras": {"lens": {"focal_distance": F / (1 + d * pixel / baseline)}}}
                                for d in disparities], dtype="uint8")

    fig, axes = plt.subplots(1, len(disparities) + 1, figsize=(4 * (len(disparities) + 1), 4.4), dpi=80)
    for ax, d, frame in zip(axes, disparities, frames):
        ax.imshow(frame[..., :3])
        ax.contour(np.abs(gt - d) < 0.25, levels=[0.5], colors="#ffdd00", linewidths=0.8)
        ax.set_title(f"focused at disparity {d:+.2f}\n(focal distance {F / (1 + d * pixel / baseline):.2f} m)")
        ax.axis("off")
    im = axes[-1].imshow(gt, cmap="viridis")
    axes[-1].set_title("ground-truth disparity\n(gt_disp_lowres.pfm)")
    axes[-1].axis("off")
    fig.colorbar(im, ax=axes[-1], fraction=0.046, pad=0.04)
    fig.suptitle("HCI \"antinous\" refocused through lightshop: outlined, the pixels whose true disparity is the focus",
                 fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    out = pathlib.Path(a.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The 4D Light Field Benchmark's general metrics on a disparity map, in numpy only.

BadPix(t): the percentage of evaluated pixels with |algo - gt| > t (t = 0.07 by default);
MSE x 100: the mean of (gt - algo)^2 over the evaluated pixels, times 100. Evaluated pixels are
those `boundary` pixels or more from every image edge (the benchmark's boundary_offset, 15 at the
scenes' own resolution) where both maps are finite, as lightfield-analysis/evaluation-toolkit's
toolkit/metrics/general_metrics.py and toolkit/scenes/base_scene.py compute them. PFM files are
read as that toolkit's file_io.read_pfm does (rows bottom-up, values times |scale|).

usage: hci_metrics.py ALGO.pfm GT.pfm [--boundary 15] [--threshold 0.07] [--json]
"""
import argparse
import json
import sys

import numpy as np


def read_pfm(path):
    with open(path, "rb") as f:
        def line():
            s = f.readline()
            while s.startswith(b"#"):
                s = f.readline()
            return s.strip()
        ident = line()
        if ident != b"Pf":
            raise SystemExit(f"{path}: not a one-channel PFM (identifier {ident[:8]!r})")
        width, height = (int(v) for v in line().split())
        scale = float(line())
        data = np.fromfile(f, "<f4" if scale < 0 else ">f4", count=width * height)
        if data.size != width * height:
            raise SystemExit(f"{path}: truncated")
        return np.flipud(data.reshape(height, width)).astype(np.float64) * abs(scale)


def scores(algo, gt, boundary=15, threshold=0.07):
    if algo.shape != gt.shape:
        raise SystemExit(f"sizes differ: {algo.shape} and {gt.shape}")
    mask = np.zeros(gt.shape, dtype=bool)
    h, w = gt.shape
    mask[boundary:h - boundary, boundary:w - boundary] = True
    with np.errstate(invalid="ignore"):
        valid = mask & np.isfinite(algo) & np.isfinite(gt)
        diff = algo - gt
        bad = np.abs(diff) > threshold
    return {
        "badpix": 100.0 * np.sum(bad[valid]) / np.sum(valid),
        "mse100": 100.0 * float(np.mean(np.square(diff[valid]))),
        "pixels": int(np.sum(valid)),
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("algo")
    p.add_argument("gt")
    p.add_argument("--boundary", type=int, default=15)
    p.add_argument("--threshold", type=float, default=0.07)
    p.add_argument("--json", action="store_true")
    a = p.parse_args()
    s = scores(read_pfm(a.algo), read_pfm(a.gt), a.boundary, a.threshold)
    if a.json:
        print(json.dumps(s))
    else:
        print(f"BadPix({a.threshold:g}) {s['badpix']:.2f} %   MSE x 100 {s['mse100']:.3f}   "
              f"({s['pixels']} pixels, {a.boundary} px boundary excluded)")


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Refocuses a packed light field (.lsf, rgba8) by shift-and-add in plain numpy: the reference
point for lsrender's cold start in docs/performance.md (bench/hci_cold_start.sh).

usage: hci_refocus_numpy.py LIGHTFIELD.lsf DISPARITY OUT.npy

Every view is decoded from sRGB to linear, shifted by DISPARITY pixels per view step (bilinear,
toward the centre view) and averaged: the same maths as a thin lens whose samples sit on the
cameras. The result (linear premultiplied RGBA, rows top first) is saved as .npy.
"""
import struct
import sys

import numpy as np


def load_lsf(path):
    with open(path, "rb") as f:
        header = f.read(128)
    if header[:8] != b"\x89LSF\r\n\x1a\n":
        sys.exit(f"{path}: not a .lsf file")
    payload_offset, payload_size, stride = struct.unpack_from("<QQQ", header, 40)
    encoding, width, height, layers, content = struct.unpack_from("<IIIII", header, 64)
    if encoding != 0 or content != 0:
        sys.exit(f"{path}: needs an rgba8 colour light field")
    data = np.memmap(path, dtype=np.uint8, mode="r", offset=payload_offset, shape=(layers, height, width, 4))
    return data


def shifted(img, xs, ys, dx, dy):
    """`img` (rows, columns, channels) sampled at (xs - dx, ys - dy): bilinear, clamped at the edges."""
    h, w = img.shape[:2]
    sx = np.clip(xs - dx, 0, w - 1)
    sy = np.clip(ys - dy, 0, h - 1)
    x0 = np.floor(sx).astype(np.int32)
    y0 = np.floor(sy).astype(np.int32)
    x1 = np.minimum(x0 + 1, w - 1)
    y1 = np.minimum(y0 + 1, h - 1)
    fx = (sx - x0)[..., None]
    fy = (sy - y0)[..., None]
    return (img[y0, x0] * (1 - fx) + img[y0, x1] * fx) * (1 - fy) + (img[y1, x0] * (1 - fx) + img[y1, x1] * fx) * fy


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    views = load_lsf(sys.argv[1])
    d = float(sys.argv[2])
    n = int(round(np.sqrt(views.shape[0])))
    h, w = views.shape[1:3]
    # sRGB decode of the stored (premultiplied-in-linear) bytes; alpha is linear already.
    c = np.arange(256, dtype=np.float64) / 255.0
    lut = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(np.float32)
    out = np.zeros((h, w, 4), np.float32)
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    centre = (n - 1) / 2.0
    for row in range(n):
        for col in range(n):
            v = views[row * n + col]
            img = np.empty((h, w, 4), np.float32)
            img[..., :3] = lut[v[..., :3]]
            img[..., 3] = v[..., 3] * (1.0 / 255.0)
            # A point of disparity d sits at x - d·(col - centre), y - d·(row - centre) in this view.
            out += shifted(img, xs, ys, d * (col - centre), d * (row - centre))
    out /= n * n
    np.save(sys.argv[3], out)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Checks the host example's pushed cube (OUT-pushed.pam, OUT-pushed-plane.pam, OUT-pushed.txt)
against the analytic intersection: for each pixel whose ray meets the cube, the nearer of the
cube and the cards light field's cards (`lsfield synth refocus`: three cards facing z, below),
by intersecting the ray with the cube and with each card. Pixels within two pixels of an edge or
of the intersection line (where the label changes within ±2 pixels) are left out.

- With per-pixel depth (LiDepthWrite), where the cube is nearer the pixel shows the cube (green)
  and where the card is nearer it shows the card: every pixel, both kinds there in numbers.
- At the billboard's one plane (the same frame without LiDepthWrite) some pixels are wrong: the
  layout tests what it should.
usage: check_pushed.py PREFIX
"""
import math
import sys

from check_occlusion import read_pam

# lightfield/src/synth.cpp, "refocus": centre (x, y, z) and half-size (x, y), local coordinates.
MARGIN = 2
CARDS = [((-0.45, 0.35, -0.7), (0.3, 0.3)), ((0.0, 0.0, -1.0), (0.35, 0.35)), ((0.5, -0.4, -1.6), (0.6, 0.5))]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normalize(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


def read_layout(path):
    layout = {}
    with open(path) as f:
        for line in f:
            key, *values = line.split()
            layout[key] = [float(v) for v in values]
    return layout


def main(prefix):
    lay = read_layout(prefix + "-pushed.txt")
    w, h = int(lay["size"][0]), int(lay["size"][1])
    eye, target = lay["eye"], lay["target"]
    tan = math.tan(math.radians(lay["fovy"][0]) / 2)
    aspect = w / h
    f = normalize(sub(target, eye))
    s = normalize(cross(f, [0, 1, 0]))
    u = cross(s, f)
    at, scale = lay["cards"][:3], lay["cards"][3]
    cards = [([at[i] + scale * c[i] for i in range(3)], [scale * e for e in half]) for c, half in CARDS]
    centre, size, angle = lay["cube"][:3], lay["cube"][3], lay["cube"][4]
    # The cube's axes (its model matrix's columns without the size): world = centre + size · R · local.
    axes = [[math.cos(angle), 0, -math.sin(angle)], [0, 1, 0], [math.sin(angle), 0, math.cos(angle)]]

    def ray(x, y):  # window point (x, y), rows from the top
        nx, ny = x / w * 2 - 1, 1 - y / h * 2
        return normalize([f[i] + s[i] * nx * tan * aspect + u[i] * ny * tan for i in range(3)])

    def cube_t(d):
        o = sub(eye, centre)
        t0, t1 = -math.inf, math.inf
        for a in axes:
            oa, da = dot(o, a) / size, dot(d, a) / size
            if abs(da) < 1e-12:
                if abs(oa) > 0.5:
                    return None
                continue
            ta, tb = sorted(((-0.5 - oa) / da, (0.5 - oa) / da))
            t0, t1 = max(t0, ta), min(t1, tb)
        return t0 if t0 <= t1 and t0 > 0 else None

    def card_t(d):
        best = None
        for (c, half) in cards:
            if abs(d[2]) < 1e-12:
                continue
            t = (c[2] - eye[2]) / d[2]
            p = [eye[i] + t * d[i] for i in range(3)]
            if t > 0 and abs(p[0] - c[0]) <= half[0] and abs(p[1] - c[1]) <= half[1]:
                best = t if best is None else min(best, t)
        return best

    def label(x, y):  # "cube", "card" or None (the cube not met)
        d = ray(x, y)
        tc = cube_t(d)
        if tc is None:
            return None
        tl = card_t(d)
        return "card" if tl is not None and tl < tc else "cube"

    # The label at each pixel's centre; a pixel is checked where every label within MARGIN pixels
    # is the same: the light field's own edges are soft over about a texel of its views (2 to 3
    # pixels here), blended from 2 × 2 views.
    centres = [[label(px + 0.5, py + 0.5) for px in range(w)] for py in range(h)]
    expected = {}
    for py in range(MARGIN, h - MARGIN):
        for px in range(MARGIN, w - MARGIN):
            want = centres[py][px]
            if want is None:
                continue
            if all(centres[py + dy][px + dx] == want for dy in range(-MARGIN, MARGIN + 1)
                   for dx in range(-MARGIN, MARGIN + 1)):
                expected[(px, py)] = want

    def wrong(name):
        _, _, px = read_pam(prefix + name)
        bad = []
        for (x, y), want in expected.items():
            r, g, b = px[(y * w + x) * 4:(y * w + x) * 4 + 3]
            shows = "cube" if g > r + 50 and g > b + 50 else "card"
            if shows != want:
                bad.append(f"pixel {x},{y} (from the top): shows the {shows}, the {want} is nearer: {(r, g, b)}")
        return bad

    cube_front = sum(1 for v in expected.values() if v == "cube")
    card_front = sum(1 for v in expected.values() if v == "card")
    per_pixel, plane = wrong("-pushed.pam"), wrong("-pushed-plane.pam")
    print(f"pixels on the cube: {cube_front} where it is nearer, {card_front} where the card is; wrong with "
          f"per-pixel depth {len(per_pixel)}, at the billboard's plane {len(plane)}")
    failures = per_pixel[:20]
    if cube_front < 30 or card_front < 30:
        failures.append(f"only {cube_front} cube-in-front and {card_front} card-in-front pixels: the layout does "
                        "not test what it should")
    if len(plane) < 30:
        failures.append(f"at the billboard's plane only {len(plane)} pixels are wrong: the layout does not need "
                        "per-pixel depth")
    for msg in failures:
        print("FAIL:", msg)
    if per_pixel:
        print(f"{len(per_pixel)} pixels wrong with per-pixel depth")
    if failures:
        return 1
    print("the cube pushed into the card: the intersection where it should be")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

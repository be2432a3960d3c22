#!/usr/bin/env python3
"""Reads the host example's probe frames (PAM, RGBA 8-bit) and checks, pixel by pixel:

- a cube in front of a light field hides it: where the polygons-only frame shows the red cube
  (which stands in front of the statue's plane), the frame with both is that frame exactly;
- a light field hides a cube behind it: where the light field alone is opaque over the green
  cube (behind the flower's plane), the frame with both is the light field's colour, not green;
- the viewport may start anywhere: the same half-size view drawn at the window's origin and a
  quarter in from it are the same pixels, shifted.

Each kind of pixel must be there in numbers, so the checks cannot pass vacuously.
usage: check_occlusion.py PREFIX
"""
import sys


def read_pam(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"ENDHDR\n") + len(b"ENDHDR\n")
    header = dict(line.split(b" ", 1) for line in data[:end].split(b"\n")[1:-2])
    w, h = int(header[b"WIDTH"]), int(header[b"HEIGHT"])
    assert int(header[b"DEPTH"]) == 4, path
    px = data[end:]
    assert len(px) == w * h * 4, path
    return w, h, px


def main(prefix):
    w, h, polygons = read_pam(prefix + "-polygons.pam")
    _, _, lightfields = read_pam(prefix + "-lightfields.pam")
    _, _, both = read_pam(prefix + "-both.pam")
    failures = []
    red_front = green_hidden = lf_drawn = 0
    for i in range(0, w * h * 4, 4):
        pr, pg, pb = polygons[i], polygons[i + 1], polygons[i + 2]
        lr, lg, lb, la = lightfields[i:i + 4]
        br, bg, bb = both[i], both[i + 1], both[i + 2]
        is_red = pr > 120 and pg < 60 and pb < 60
        is_green = pg > 110 and pr < 60 and pb < 70
        if la > 40:
            lf_drawn += 1
        if is_red and la > 40:
            # The light field is drawn here on its own, but the red cube is in front of it.
            red_front += 1
            if (br, bg, bb) != (pr, pg, pb):
                failures.append(f"pixel {(i // 4) % w},{(i // 4) // w}: the red cube in front should hide the light "
                                f"field: {(br, bg, bb)} != {(pr, pg, pb)}")
        if is_green and la >= 250:
            # An opaque light-field pixel over the green cube behind it: the light field's colour.
            green_hidden += 1
            if max(abs(br - lr), abs(bg - lg), abs(bb - lb)) > 3:
                failures.append(f"pixel {(i // 4) % w},{(i // 4) // w}: the light field should hide the green cube "
                                f"behind it: {(br, bg, bb)} != {(lr, lg, lb)}")
    print(f"light-field pixels {lf_drawn}, red cube in front of a light field {red_front}, "
          f"green cube behind an opaque light field {green_hidden}")
    for name, count in [("light-field pixels", lf_drawn), ("red-in-front pixels", red_front),
                        ("green-behind pixels", green_hidden)]:
        if count < 30:
            failures.append(f"only {count} {name}: the layout does not test what it should")

    cw, ch, corner = read_pam(prefix + "-corner.pam")
    _, _, inset = read_pam(prefix + "-inset.pam")
    vw, vh, ox, oy = cw // 2, ch // 2, cw // 4, ch // 4
    # Rows are stored top first; the viewports count from the bottom.
    differ = 0
    for y in range(vh):
        for x in range(vw):
            a = ((ch - 1 - y) * cw + x) * 4
            b = ((ch - 1 - (y + oy)) * cw + (x + ox)) * 4
            if corner[a:a + 4] != inset[b:b + 4]:
                differ += 1
    if differ:
        failures.append(f"{differ} pixels differ between the view at the window's origin and the same view at ({ox}, {oy})")
    if len(failures) > 0:
        for f in failures[:20]:
            print("FAIL:", f)
        print(f"{len(failures)} failures")
        return 1
    print("occlusion both ways and viewport origins: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

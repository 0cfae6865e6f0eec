#!/usr/bin/env python3
"""Writes fonts/GlyphscopeStrokes-VF.ttf: a small TrueType variable font made for the tests.

Capitals, digits and a few signs drawn as strokes: each stroke is its own contour, so strokes
overlap where they join (as the masters of most variable fonts do), and the letter O is a ring
of two quadratic contours. Two axes (fvar, gvar deltas on every point and the phantom points,
no HVAR):
  wght 100..400..900  the strokes' thickness: 30, 100 and 220 units (stem width is linear in the
                      axis on each side of the default: 100 + 70 n below, 100 + 120 n above,
                      n the normalized coordinate)
  wdth  75..100..125  the skeleton's horizontal scale: 0.75, 1, 1.25
Named instances: Thin, Light, Regular, Bold, Black, Condensed, Wide Bold. Lower-case letters map
to the capitals' glyphs.
Every table is built with struct (here and in scripts/sfnt_writer.py, the TrueType pieces it
shares with tests/bad_input/make_fonts.py), so the bytes are exactly what the two files say.
Run from the repository root: python3 scripts/make-variable-font.py
"""
import math
import os
import struct

from sfnt_writer import bounds, cmap_format4, glyf_simple, head_table, hhea_table, loca_table, maxp_table, sfnt

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
UPEM = 1000
CAP = 700
SIDE = 60  # side bearing, units, either side of the inked strokes

# Skeletons: lists of polylines in a box 0..500 wide, 0..700 high (x scales with wdth).
# A polyline of points joins its segments; each segment becomes one contour.
W = 500
MID = 350
GLYPHS = {
    "A": [[(0, 0), (250, CAP), (500, 0)], [(110, 260), (390, 260)]],
    "B": [[(0, 0), (0, CAP), (380, CAP), (460, 610), (460, 440), (380, MID), (0, MID)],
          [(380, MID), (500, 260), (500, 90), (400, 0), (0, 0)]],
    "C": [[(500, 560), (390, CAP), (110, CAP), (0, 560), (0, 140), (110, 0), (390, 0), (500, 140)]],
    "D": [[(0, 0), (0, CAP), (330, CAP), (500, 530), (500, 170), (330, 0), (0, 0)]],
    "E": [[(500, CAP), (0, CAP), (0, 0), (500, 0)], [(0, MID), (400, MID)]],
    "F": [[(500, CAP), (0, CAP), (0, 0)], [(0, MID), (400, MID)]],
    "G": [[(500, 560), (390, CAP), (110, CAP), (0, 560), (0, 140), (110, 0), (390, 0), (500, 140), (500, 320),
           (280, 320)]],
    "H": [[(0, 0), (0, CAP)], [(500, 0), (500, CAP)], [(0, MID), (500, MID)]],
    "I": [[(250, 0), (250, CAP)]],
    "J": [[(500, CAP), (500, 140), (390, 0), (110, 0), (0, 140)]],
    "K": [[(0, 0), (0, CAP)], [(500, CAP), (0, 250)], [(170, 390), (500, 0)]],
    "L": [[(0, CAP), (0, 0), (500, 0)]],
    "M": [[(0, 0), (0, CAP), (250, 300), (500, CAP), (500, 0)]],
    "N": [[(0, 0), (0, CAP), (500, 0), (500, CAP)]],
    "P": [[(0, 0), (0, CAP), (390, CAP), (500, 590), (500, 430), (390, 320), (0, 320)]],
    "Q": [[(330, 160), (520, -60)]],  # with the ring of O
    "R": [[(0, 0), (0, CAP), (390, CAP), (500, 590), (500, 430), (390, 320), (0, 320)], [(240, 320), (500, 0)]],
    "S": [[(500, 560), (390, CAP), (110, CAP), (0, 560), (0, 450), (110, MID), (390, MID), (500, 250), (500, 140),
           (390, 0), (110, 0), (0, 140)]],
    "T": [[(0, CAP), (500, CAP)], [(250, CAP), (250, 0)]],
    "U": [[(0, CAP), (0, 140), (110, 0), (390, 0), (500, 140), (500, CAP)]],
    "V": [[(0, CAP), (250, 0), (500, CAP)]],
    "W": [[(0, CAP), (120, 0), (250, 450), (380, 0), (500, CAP)]],
    "X": [[(0, CAP), (500, 0)], [(500, CAP), (0, 0)]],
    "Y": [[(0, CAP), (250, 330), (500, CAP)], [(250, 330), (250, 0)]],
    "Z": [[(0, CAP), (500, CAP), (0, 0), (500, 0)]],
    "0": [[(110, 0), (0, 140), (0, 560), (110, CAP), (390, CAP), (500, 560), (500, 140), (390, 0), (110, 0)],
          [(60, 120), (440, 580)]],
    "1": [[(120, 540), (300, CAP), (300, 0)], [(80, 0), (500, 0)]],
    "2": [[(0, 560), (110, CAP), (390, CAP), (500, 560), (500, 430), (0, 0), (500, 0)]],
    "3": [[(0, 560), (110, CAP), (390, CAP), (500, 560), (500, 450), (390, MID), (170, MID)],
          [(390, MID), (500, 250), (500, 140), (390, 0), (110, 0), (0, 140)]],
    "4": [[(380, 0), (380, CAP), (0, 210), (500, 210)]],
    "5": [[(500, CAP), (30, CAP), (0, 380), (390, 420), (500, 300), (500, 140), (390, 0), (110, 0), (0, 140)]],
    "6": [[(460, CAP), (150, CAP), (0, 500), (0, 140), (110, 0), (390, 0), (500, 140), (500, 300), (390, 410),
           (110, 410), (0, 300)]],
    "7": [[(0, CAP), (500, CAP), (170, 0)]],
    "8": [[(110, MID), (0, 450), (0, 560), (110, CAP), (390, CAP), (500, 560), (500, 450), (390, MID), (110, MID),
           (0, 250), (0, 140), (110, 0), (390, 0), (500, 140), (500, 250), (390, MID)]],
    "9": [[(40, 0), (350, 0), (500, 200), (500, 560), (390, CAP), (110, CAP), (0, 560), (0, 400), (110, 290),
           (390, 290), (500, 400)]],
    "-": [[(80, MID), (420, MID)]],
    "+": [[(50, MID), (450, MID)], [(250, 150), (250, 550)]],
    ".": [[(250, 0), (250, 60)]],
}
RING = "OQ"  # glyphs drawn as an elliptical ring
ORDER = [".notdef", "space"] + sorted(GLYPHS.keys() | set(RING))

AXES = [("wght", "Weight", 100, 400, 900), ("wdth", "Width", 75, 100, 125)]
INSTANCES = [("Thin", 100, 100), ("Light", 300, 100), ("Regular", 400, 100), ("Bold", 700, 100),
             ("Black", 900, 100), ("Condensed", 400, 75), ("Wide Bold", 700, 125)]


def half_thickness(wght):
    return {100: 15.0, 400: 50.0, 900: 110.0}[wght]


def scale_x(wdth):
    return wdth / 100.0


def stroke(p, q, h, extend_p, extend_q):
    """A segment p-q of half-thickness h as a clockwise quadrilateral (TrueType outer contour);
    an end at a joint is extended by h so the next stroke's end overlaps it (a square join)."""
    dx, dy = q[0] - p[0], q[1] - p[1]
    n = math.hypot(dx, dy)
    ux, uy = dx / n, dy / n
    nx, ny = -uy, ux
    a = (p[0] - ux * h * extend_p, p[1] - uy * h * extend_p)
    b = (q[0] + ux * h * extend_q, q[1] + uy * h * extend_q)
    # Clockwise in y-up space: left side forward, right side back.
    return [(a[0] - nx * h, a[1] - ny * h), (a[0] + nx * h, a[1] + ny * h), (b[0] + nx * h, b[1] + ny * h),
            (b[0] - nx * h, b[1] - ny * h)]


def ring(cx, cy, rx, ry, h):
    """Outer ellipse clockwise and inner counter-clockwise, 8 off-curve points each (TrueType's
    implied on-curve midpoints): quadratic arcs through the ellipse."""
    k = 1.0 / math.cos(math.pi / 8)
    out = []
    for rr, sign in ((1, -1), (-1, 1)):
        ex, ey = rx + rr * h, ry + rr * h
        pts = []
        for i in range(8):
            a = sign * (2 * math.pi * (i + 0.5) / 8)
            pts.append((cx + k * ex * math.cos(a), cy + k * ey * math.sin(a), 0))
        out.append(pts)
    return out


def outline(name, wght, wdth):
    """Contours (lists of (x, y, on_curve)) and the advance at one master."""
    h = half_thickness(wght)
    s = scale_x(wdth)
    x0 = SIDE + h
    contours = []
    polys = GLYPHS.get(name, [])
    # The skeleton's horizontal extent (a ring is the full box); the glyph starts at its left end.
    xs = [x for poly in polys for x, _ in poly] + ([0, W] if name in RING else [])
    left, right = (min(xs), max(xs)) if xs else (0, 0)
    if name in RING:
        contours += ring(x0 + s * W / 2, CAP / 2, s * W / 2, CAP / 2, h)
    for poly in polys:
        pts = [(x0 + s * (x - left), y) for x, y in poly]
        for i in range(len(pts) - 1):
            # Ends that meet another segment of the polyline are extended; free ends are not.
            c = stroke(pts[i], pts[i + 1], h, i > 0, i + 2 < len(pts))
            contours.append([(x, y, 1) for x, y in c])
    if name in ("space",):
        return [], round(s * 260 + 2 * h)
    if name == ".notdef":
        b = [(60, 0, 1), (60, CAP, 1), (440, CAP, 1), (440, 0, 1)]
        i = [(120, 60, 1), (380, 60, 1), (380, CAP - 60, 1), (120, CAP - 60, 1)]
        return [b, i], 500
    return contours, round(2 * SIDE + 2 * h + s * (right - left))


def rounded(contours):
    return [[(int(round(x)), int(round(y)), on) for x, y, on in c] for c in contours]


def name_table(names):
    """names: {nameID: text}; Windows Unicode English records."""
    records = b""
    strings = b""
    for nid in sorted(names):
        data = names[nid].encode("utf-16-be")
        records += struct.pack(">HHHHHH", 3, 1, 0x409, nid, len(data), len(strings))
        strings += data
    return struct.pack(">HHH", 0, len(names), 6 + 12 * len(names)) + records + strings


def fixed(v):
    return struct.pack(">i", int(round(v * 65536)))


def f2dot14(v):
    return struct.pack(">h", int(round(v * 16384)))


def packed_deltas(values):
    out = b""
    for i in range(0, len(values), 64):
        run = values[i:i + 64]
        out += bytes([0x40 | (len(run) - 1)]) + b"".join(struct.pack(">h", v) for v in run)
    return out


def glyph_variations(default, masters):
    """default: (points, advance); masters: [(peak tuple, (points, advance))]. Every point plus
    the four phantom points (origin, advance, and two vertical ones left at zero) gets a delta."""
    pts0, adv0 = default
    tuples = []
    for peak, (pts, adv) in masters:
        dx = [p[0] - q[0] for p, q in zip(pts, pts0)] + [0, adv - adv0, 0, 0]
        dy = [p[1] - q[1] for p, q in zip(pts, pts0)] + [0, 0, 0, 0]
        tuples.append((peak, packed_deltas(dx) + packed_deltas(dy)))
    header = b""
    for peak, data in tuples:
        header += struct.pack(">HH", len(data), 0x8000) + b"".join(f2dot14(v) for v in peak)
    shared_points = b"\x00"  # all points
    count = 0x8000 | len(tuples)
    data_offset = 4 + len(header)
    body = struct.pack(">HH", count, data_offset) + header + shared_points + b"".join(d for _, d in tuples)
    while len(body) % 2:
        body += b"\0"
    return body


def build():
    names = {1: "Glyphscope Strokes", 2: "Regular", 4: "Glyphscope Strokes Regular", 6: "GlyphscopeStrokes-Regular"}
    next_id = 256
    axis_ids = []
    for tag, label, *_ in AXES:
        names[next_id] = label
        axis_ids.append(next_id)
        next_id += 1
    instance_ids = []
    for label, *_ in INSTANCES:
        names[next_id] = label
        instance_ids.append(next_id)
        next_id += 1

    masters = [((-1.0, 0.0), (100, 100)), ((1.0, 0.0), (900, 100)), ((0.0, -1.0), (400, 75)), ((0.0, 1.0), (400, 125))]
    records, variations, metrics = [], [], []
    for name in ORDER:
        cs, adv = outline(name, 400, 100)
        cs = rounded(cs)
        records.append(glyf_simple(cs))
        pts0 = [(x, y) for c in cs for x, y, _ in c]
        xmin = min((p[0] for p in pts0), default=0)
        metrics.append((adv, xmin))
        ms = []
        for peak, (wg, wd) in masters:
            mc, madv = outline(name, wg, wd)
            mc = rounded(mc)
            ms.append((peak, ([(x, y) for c in mc for x, y, _ in c], madv)))
        variations.append(glyph_variations((pts0, adv), ms) if name != ".notdef" else b"")

    allpts = [(x, y) for name in ORDER for c in rounded(outline(name, 900, 125)[0]) for x, y, _ in c]
    allpts += [(x, y) for name in ORDER for c in rounded(outline(name, 100, 75)[0]) for x, y, _ in c]
    xmin, ymin, xmax, ymax = bounds(allpts)
    n = len(ORDER)
    maxpts = max(sum(len(c) for c in outline(g, 400, 100)[0]) for g in ORDER)
    maxcont = max(len(outline(g, 400, 100)[0]) for g in ORDER)
    mapping = {ord(" "): 1}
    for i, g in enumerate(ORDER):
        if len(g) == 1:
            mapping[ord(g)] = i
            if g.isalpha():
                mapping[ord(g.lower())] = i  # lower case drawn as the capitals

    gvar_offsets = [0]
    for v in variations:
        gvar_offsets.append(gvar_offsets[-1] + len(v))
    gvar_header = struct.pack(">HHHHIHHI", 1, 0, len(AXES), 0, 0, n, 1, 20 + 4 * (n + 1))
    gvar = gvar_header + b"".join(struct.pack(">I", o) for o in gvar_offsets) + b"".join(variations)

    fvar = struct.pack(">HHHHHHHH", 1, 0, 16, 2, len(AXES), 20, len(INSTANCES), 4 + 4 * len(AXES))
    for (tag, _, lo, default, hi), nid in zip(AXES, axis_ids):
        fvar += tag.encode() + fixed(lo) + fixed(default) + fixed(hi) + struct.pack(">HH", 0, nid)
    for (label, wg, wd), nid in zip(INSTANCES, instance_ids):
        fvar += struct.pack(">HH", nid, 0) + fixed(wg) + fixed(wd)

    tables = {
        b"head": head_table(UPEM, xmin, ymin, xmax, ymax),
        b"hhea": hhea_table(850, -250, 100, max(a for a, _ in metrics) + 400, xmax, n),
        b"maxp": maxp_table(n, maxpts, maxcont),
        b"cmap": cmap_format4(mapping),
        b"hmtx": b"".join(struct.pack(">Hh", a, lsb) for a, lsb in metrics),
        b"loca": loca_table(records),
        b"glyf": b"".join(records),
        b"name": name_table(names),
        b"post": struct.pack(">IihhIIIII", 0x30000, 0, -100, 50, 0, 0, 0, 0, 0),
        b"fvar": fvar,
        b"gvar": gvar,
    }
    return sfnt(tables)


def main():
    with open(os.path.join(ROOT, "fonts", "GlyphscopeStrokes-VF.ttf"), "wb") as f:
        f.write(build())


if __name__ == "__main__":
    main()

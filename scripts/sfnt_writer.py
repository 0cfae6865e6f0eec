"""The TrueType pieces the repository's hand-made fonts share: simple glyf records and their loca,
a format-4 cmap, the head / hhea / maxp tables and the sfnt file around a table dictionary (directory,
checksums). Every byte is packed with struct, so a font is exactly what its script says.

It writes no file and checks no table; head's checksumAdjustment is left 0. Used by
scripts/make-variable-font.py and tests/bad_input/make_fonts.py (which imports it by path).
"""
import math
import struct


def glyf_simple(contours):
    """contours: list of lists of (x, y, on_curve), integer font units. The glyf record's bytes
    (empty for no contours), padded to 4 bytes: no instructions, int16 deltas, no flag repeats."""
    if not contours:
        return b""
    pts = [p for c in contours for p in c]
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    out = struct.pack(">hhhhh", len(contours), min(xs), min(ys), max(xs), max(ys))
    end = -1
    for c in contours:
        end += len(c)
        out += struct.pack(">H", end)
    out += struct.pack(">H", 0)  # no instructions
    out += bytes(1 if p[2] else 0 for p in pts)  # flags: on-curve bit, int16 deltas
    px = py = 0
    xb = yb = b""
    for x, y, _ in pts:
        xb += struct.pack(">h", x - px)
        yb += struct.pack(">h", y - py)
        px, py = x, y
    out += xb + yb
    while len(out) % 4:
        out += b"\0"
    return out


def cmap_format4(mapping):
    """mapping: {codepoint: glyph}; one Windows Unicode BMP subtable, one segment per code point
    plus the final 0xFFFF."""
    cps = sorted(mapping)
    segs = [(c, c, (mapping[c] - c) & 0xFFFF) for c in cps] + [(0xFFFF, 0xFFFF, 1)]
    n = len(segs)
    sr = 2 * (1 << int(math.log2(n)))
    body = struct.pack(">HHHH", n * 2, sr, int(math.log2(n)), 2 * n - sr)
    body += b"".join(struct.pack(">H", s[1]) for s in segs) + struct.pack(">H", 0)
    body += b"".join(struct.pack(">H", s[0]) for s in segs)
    body += b"".join(struct.pack(">H", s[2]) for s in segs)
    body += b"".join(struct.pack(">H", 0) for s in segs)
    sub = struct.pack(">HHH", 4, 6 + len(body), 0) + body
    return struct.pack(">HH", 0, 1) + struct.pack(">HHI", 3, 1, 12) + sub


def loca_table(records):
    """The long (32-bit) offsets of the glyf records, one past the last."""
    loca = [0]
    for r in records:
        loca.append(loca[-1] + len(r))
    return b"".join(struct.pack(">I", o) for o in loca)


def bounds(points):
    """(xmin, ymin, xmax, ymax) of points whose first two items are x and y."""
    return (min(p[0] for p in points), min(p[1] for p in points), max(p[0] for p in points),
            max(p[1] for p in points))


def head_table(units_per_em, xmin, ymin, xmax, ymax):
    """Version 1, no dates, no style bits, smallest readable size 8 px, long loca offsets."""
    return struct.pack(">IIIIHHqqhhhhHHhhh", 0x10000, 0x10000, 0, 0x5F0F3CF5, 0x000B, units_per_em, 0, 0,
                       xmin, ymin, xmax, ymax, 0, 8, 2, 1, 0)


def hhea_table(ascender, descender, line_gap, advance_max, xmax_extent, metrics_count):
    """Upright carets, zero side-bearing minima; `metrics_count` long hmtx records."""
    return struct.pack(">Ihhh" + "H" + "hhh" + "hhh" + "hhhh" + "hH", 0x10000, ascender, descender, line_gap,
                       advance_max, 0, 0, xmax_extent, 1, 0, 0, 0, 0, 0, 0, 0, metrics_count)


def maxp_table(glyph_count, max_points, max_contours):
    """Version 1.0 for TrueType outlines: no composites, no hinting resources (2 zones)."""
    return struct.pack(">IHHHHHHHHHHHHHH", 0x10000, glyph_count, max_points, max_contours, 0, 0, 2, 0, 0, 0, 0,
                       0, 0, 0, 0)


def sfnt(tables):
    """tables: {tag bytes: table bytes}. The whole file: the offset table, the directory sorted
    by tag with each table's checksum, then the tables, each padded to 4 bytes."""
    tags = sorted(tables)
    nt = len(tags)
    sr = 16 * (1 << int(math.log2(nt)))
    out = struct.pack(">IHHHH", 0x10000, nt, sr, int(math.log2(nt)), nt * 16 - sr)
    offset = 12 + 16 * nt
    data = b""
    for t in tags:
        body = tables[t]
        padded = body + b"\0" * (-len(body) % 4)
        checksum = sum(struct.unpack(">%dI" % (len(padded) // 4), padded)) & 0xFFFFFFFF
        out += struct.pack(">4sIII", t, checksum, offset + len(data), len(body))
        data += padded
    return out + data

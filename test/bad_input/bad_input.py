#!/usr/bin/env python3
# Copyright (c) 2026 The Intrinsic_simplification developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad and edge input for the command-line tool intrinsic_simplify (issue 14, item 5).

Each case writes its input files into WORK/<case>/, runs the tool and asserts: the exit code, key
words of the message (a regex over stdout and stderr), the number of points in the output when
one is written (counted from the file; when none is, that none is left behind, temporaries
included), and that every input file is unchanged (sha256 before and after).

  bad_input.py list                                   the case names, one a line (for ctest)
  bad_input.py --tool T --work W --data D run CASE... run cases
  bad_input.py --tool T --work W --data D all         run every case, print a table

D is CGAL's data set (INTRINSIC_SIMPLIFICATION_DATA). Standard library only.
"""

import argparse
import hashlib
import math
import os
import re
import shutil
import struct
import subprocess
import sys


# ------------------------------------------------------------------------------------------------
# Point sets and files


def sphere(n, scale=1.0, shift=0.0):
    """n Fibonacci points on the sphere of radius `scale`, moved by `shift` along every axis."""
    golden = math.pi * (3.0 - math.sqrt(5.0))
    out = []
    for i in range(n):
        z = 1.0 - 2.0 * (i + 0.5) / n
        r = math.sqrt(max(0.0, 1.0 - z * z))
        t = golden * i
        out.append((scale * r * math.cos(t) + shift, scale * r * math.sin(t) + shift, scale * z + shift))
    return out


def xyz_text(points):
    return "".join("%r %r %r\n" % p for p in points)


PLY_STRUCT = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I",
              "float": "f", "double": "d", "int8": "b", "uint8": "B", "int16": "h", "uint16": "H",
              "int32": "i", "uint32": "I", "float32": "f", "float64": "d"}


def ply_bytes(properties, rows, fmt="ascii", count=None, header_extra=""):
    """A PLY file of one vertex element: properties [(type, name)], rows of values."""
    head = "ply\nformat %s 1.0\nelement vertex %s\n" % (fmt, len(rows) if count is None else count)
    head += "".join("property %s %s\n" % p for p in properties) + header_extra + "end_header\n"
    if fmt == "ascii":
        body = "".join(" ".join(str(v) for v in row) + "\n" for row in rows).encode()
    else:
        order = "<" if fmt == "binary_little_endian" else ">"
        layout = order + "".join(PLY_STRUCT[t] for t, _ in properties)
        body = b"".join(struct.pack(layout, *row) for row in rows)
    return head.encode() + body


def read_ply(path):
    """(properties [(type, name)], rows) of the vertex element of an ascii or binary PLY file;
    raises ValueError when the data does not match the header."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    lines = data[:end].decode().splitlines()
    fmt, count, props, elements = None, None, [], 0
    for line in lines:
        t = line.split()
        if t[:1] == ["format"]:
            fmt = t[1]
        elif t[:1] == ["element"]:
            elements += 1
            if t[1] == "vertex":
                count = int(t[2])
        elif t[:1] == ["property"]:
            props.append((t[1], t[2]))
    if elements != 1 or count is None:
        raise ValueError("%s: expected one vertex element" % path)
    body = data[end:]
    if fmt == "ascii":
        rows = [tuple(float(v) for v in line.split()) for line in body.decode().splitlines() if line.strip()]
    else:
        order = "<" if fmt == "binary_little_endian" else ">"
        layout = struct.Struct(order + "".join(PLY_STRUCT[t] for t, _ in props))
        if len(body) != count * layout.size:
            raise ValueError("%s: %d bytes of data, the header declares %d" % (path, len(body), count * layout.size))
        rows = [layout.unpack_from(body, i * layout.size) for i in range(count)]
    if len(rows) != count:
        raise ValueError("%s: %d vertices, the header declares %d" % (path, len(rows), count))
    return props, rows


# LAS (ASPRS LAS 1.2 and 1.4; formats 3 and 6 here), written and read independently of the
# tool's src/las_file.h.
LAS_FIELDS = ("intensity", "return_number", "number_of_returns", "classification", "user_data",
              "point_source_id", "gps_time", "red", "green", "blue")


def las_bytes(rows, fmt=3, minor=2, scale=(0.001, 0.001, 0.001), offset=None, count=None,
              record_length=None, extra=b"", patch=None):
    """A LAS file of rows (x, y, z, then LAS_FIELDS' values), format 3 (LAS 1.2) or 6 (1.4);
    count, record_length (padded with zeros), trailing `extra` bytes and patch {offset: bytes}
    make it wrong on purpose."""
    if offset is None:
        offset = tuple(min(r[k] for r in rows) for k in range(3))
    size = {3: 34, 6: 30}[fmt]
    length = size if record_length is None else record_length
    header_size = 227 if minor == 2 else 375
    body, by_return = [], [0] * 15
    low, high = [math.inf] * 3, [-math.inf] * 3
    for r in rows:
        q = [int(round((r[k] - offset[k]) / scale[k])) for k in range(3)]
        for k in range(3):
            low[k], high[k] = min(low[k], q[k] * scale[k] + offset[k]), max(high[k], q[k] * scale[k] + offset[k])
        f = dict(zip(LAS_FIELDS, r[3:]))
        by_return[f["return_number"] - 1] += 1
        if fmt == 3:
            rec = struct.pack("<iiiHBBbBHdHHH", q[0], q[1], q[2], f["intensity"],
                              f["return_number"] | f["number_of_returns"] << 3, f["classification"], 0,
                              f["user_data"], f["point_source_id"], f["gps_time"], f["red"], f["green"], f["blue"])
        else:
            rec = struct.pack("<iiiHBBBBhHd", q[0], q[1], q[2], f["intensity"],
                              f["return_number"] | f["number_of_returns"] << 4, 0, f["classification"],
                              f["user_data"], 0, f["point_source_id"], f["gps_time"])
        body.append(rec[:length] + b"\0" * max(0, length - size))
    n = len(rows) if count is None else count
    h = bytearray(header_size)
    h[0:4] = b"LASF"
    h[24], h[25] = 1, minor
    struct.pack_into("<HIIBHI", h, 94, header_size, header_size, 0, fmt, length, n if fmt < 6 else 0)
    if fmt < 6:
        struct.pack_into("<5I", h, 111, *by_return[:5])
    struct.pack_into("<3d3d6d", h, 131, *scale, *offset, high[0], low[0], high[1], low[1], high[2], low[2])
    if minor == 4:
        struct.pack_into("<Q15Q", h, 247, n, *by_return)
    for at, b in (patch or {}).items():
        h[at:at + len(b)] = b
    return bytes(h) + b"".join(body) + extra


def read_las(path):
    """(header dict, rows) of a LAS 1.2-1.4 file of format 3 or 6; raises ValueError when the file
    does not match its header."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"LASF":
        raise ValueError("%s: no LASF signature" % path)
    minor, header_size, offset_to_points, _, fmt, length, legacy = (data[25],) + struct.unpack_from("<HIIBHI", data, 94)
    count = struct.unpack_from("<Q", data, 247)[0] if minor == 4 else legacy
    if len(data) != offset_to_points + count * length:
        raise ValueError("%s: %d bytes, the header declares %d" % (path, len(data), offset_to_points + count * length))
    scale, offset = struct.unpack_from("<3d", data, 131), struct.unpack_from("<3d", data, 155)
    bounds = struct.unpack_from("<6d", data, 179)
    if fmt not in (3, 6):
        raise ValueError("%s: format %d, not 3 or 6" % (path, fmt))
    layout = struct.Struct("<iiiHBBbBHdHHH" if fmt == 3 else "<iiiHBBBBhHd")
    rows = []
    for i in range(count):
        if fmt == 3:
            X, Y, Z, it, rb, cl, _, ud, ps, gps, red, green, blue = layout.unpack_from(data, offset_to_points + i * length)
            rn, nr, cl = rb & 7, rb >> 3 & 7, cl & 31
        else:
            X, Y, Z, it, rb, _, cl, ud, _, ps, gps = layout.unpack_from(data, offset_to_points + i * length)
            rn, nr, red, green, blue = rb & 15, rb >> 4, 0, 0, 0
        rows.append((X * scale[0] + offset[0], Y * scale[1] + offset[1], Z * scale[2] + offset[2],
                     it, rn, nr, cl, ud, ps, gps, red, green, blue))
    header = {"minor": minor, "format": fmt, "scale": scale, "offset": offset, "count": count,
              "record_length": length, "bounds": bounds}
    return header, rows


def building_rows(data):
    """CGAL's building scan with LAS fields made from its segment index and position."""
    rows = []
    with open(os.path.join(data, "points_3", "building.ply")) as f:
        lines = f.read().split("end_header\n", 1)[1].splitlines()
    for i, line in enumerate(lines):
        v = line.split()
        x, y, z, seg = float(v[0]), float(v[1]), float(v[2]), int(v[6])
        rows.append((x, y, z, (i * 37) % 65536, 1 + i % 3, 3, seg % 32, i % 256, seg % 65536, 1000.0 + i * 0.001,
                     (i * 97) % 65536, (i * 89) % 65536, (i * 83) % 65536))
    return rows


def las_output_matches_input(case_dir, out, input_name="in.las"):
    """The output LAS has the input's version, format, scale and offset, its bounds are its points',
    and every output point is an input point (by position) with the same fields."""
    hi, rows_in = read_las(os.path.join(case_dir, input_name))
    ho, rows_out = read_las(out)
    for key in ("minor", "format", "scale", "offset"):
        if hi[key] != ho[key]:
            return "output LAS %s %r, the input's %r" % (key, ho[key], hi[key])
    if ho["record_length"] != {3: 34, 6: 30}[ho["format"]]:
        return "output record length %d" % ho["record_length"]
    for k in range(3):
        got = (max(r[k] for r in rows_out), min(r[k] for r in rows_out))
        if got != ho["bounds"][2 * k:2 * k + 2]:
            return "axis %d: the header's bounds %r, the points' %r" % (k, ho["bounds"][2 * k:2 * k + 2], got)
    by_position = {}
    for r in rows_in:
        by_position.setdefault(r[:3], []).append(r)
    for r in rows_out:
        if r not in by_position.get(r[:3], []):
            return "output point %r is not an input point with its fields (%r)" % (r, by_position.get(r[:3]))
    return None


def ply_fields_match_las_input(case_dir, out):
    """A PLY output of a LAS input: every vertex an input point (by position) with the same LAS
    fields, read by the tool as properties of those names (independent of its LAS writer)."""
    props, rows = read_ply(out)
    names = [n for _, n in props]
    missing = [n for n in ("x", "y", "z") + LAS_FIELDS if n not in names]
    if missing:
        return "output properties %r: missing %r" % (names, missing)
    at = [names.index(n) for n in ("x", "y", "z") + LAS_FIELDS]
    inputs = set(read_las(os.path.join(case_dir, "in.las"))[1])
    for r in rows:
        got = tuple(r[i] for i in at)
        if got not in inputs:
            return "output vertex %r is not an input point with its fields" % (got,)
    return None


def count_points(path):
    """The number of points in an output file, counted from its contents."""
    ext = os.path.splitext(path)[1].lower()
    if ext == ".ply":
        return len(read_ply(path)[1])
    if ext == ".las":
        return len(read_las(path)[1])
    with open(path) as f:
        lines = [l for l in f.read().splitlines() if l.strip() and not l.lstrip().startswith("#")]
    if ext == ".xyz":
        return len(lines)
    declared = int(lines[1].split()[0])  # OFF: signature, counts, then the vertices
    if len(lines) - 2 < declared:
        raise ValueError("%s: %d vertex lines, the header declares %d" % (path, len(lines) - 2, declared))
    return declared


def xyz_of(path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".ply":
        props, rows = read_ply(path)
        names = [n for _, n in props]
        i = [names.index(c) for c in "xyz"]
        return [(r[i[0]], r[i[1]], r[i[2]]) for r in rows]
    with open(path) as f:
        lines = [l.split() for l in f.read().splitlines() if l.strip() and not l.lstrip().startswith("#")]
    if ext == ".off":
        lines = lines[2:2 + int(lines[1][0])]
    return [tuple(float(v) for v in l[:3]) for l in lines]


# ------------------------------------------------------------------------------------------------
# Checks beyond exit code, message and count (each returns an error string or None)


def output_points_are_input_points(case_dir, out):
    """Every output point is one of the input's (integer coordinates read as what they are)."""
    inputs = set(xyz_of(os.path.join(case_dir, "in.ply")))
    bad = [p for p in xyz_of(out) if p not in inputs]
    return "%d output points are not input points, e.g. %r" % (len(bad), bad[0]) if bad else None


def output_properties(*names):
    def check(case_dir, out):
        got = [n for _, n in read_ply(out)[0]]
        missing = [n for n in names if n not in got]
        twice = sorted(set(n for n in got if got.count(n) > 1))
        if missing or twice:
            return "output properties %r: missing %r, declared twice %r" % (got, missing, twice)
        return None
    return check


def resampled_onto_the_sphere(oriented):
    """--resample on the unit sphere: every point on it (within 1e-3), its normal radial (outwards
    when the input had outward normals), and source_index naming distinct input points near it."""
    def check(case_dir, out):
        props, rows = read_ply(out)
        names = [n for _, n in props]
        missing = [n for n in ("x", "y", "z", "nx", "ny", "nz", "source_index", "insertion_radius", "border")
                   if n not in names]
        if missing:
            return "output properties %r: missing %r" % (names, missing)
        at = {n: names.index(n) for n in names}
        sources = set()
        for r in rows:
            p = [r[at[c]] for c in "xyz"]
            n = [r[at[c]] for c in ("nx", "ny", "nz")]
            norm = math.sqrt(sum(c * c for c in p))
            cosine = sum(a * b for a, b in zip(p, n)) / (norm * math.sqrt(sum(c * c for c in n)))
            if abs(norm - 1) > 1e-3:
                return "a resampled point is %g from the sphere" % abs(norm - 1)
            if (cosine if oriented else abs(cosine)) < 0.999:
                return "a normal is %g degrees from the radial direction" % math.degrees(math.acos(max(-1, min(1, cosine))))
            i = int(r[at["source_index"]])
            if not 0 <= i < len(S2000) or math.dist(p, S2000[i]) > 0.1:
                return "source_index %d is not an input point near the output point" % i
            sources.add(i)
        return None if len(sources) == len(rows) else "%d distinct sources for %d points" % (len(sources), len(rows))
    return check


S8000 = sphere(8000)
HOLE = 0.14  # angular radius of the hole cut out of S8000 around (1, 0, 0): about 3.5 spacings


def with_hole(points, radius):
    return [p for p in points if math.acos(max(-1.0, min(1.0, p[0]))) >= radius]


def hole_filled(case_dir, out):
    """Some output points lie in the hole, each a hole point (source_index 4294967295) on the sphere,
    and every hole point lies in the hole or at its rim (a Fibonacci sphere has no other gaps)."""
    props, rows = read_ply(out)
    at = {n: i for i, (_, n) in enumerate(props)}

    def angle(r):
        return math.acos(max(-1.0, min(1.0, r[at["x"]] / math.sqrt(sum(r[at[c]] ** 2 for c in "xyz")))))
    inside = [r for r in rows if angle(r) < HOLE]
    if not inside:
        return "no output point in the hole"
    for r in inside:
        if int(r[at["source_index"]]) != 4294967295:
            return "a point in the hole has source_index %d" % int(r[at["source_index"]])
    for r in rows:
        if int(r[at["source_index"]]) == 4294967295:
            if angle(r) > 1.25 * HOLE:
                return "a hole point lies %g from the hole's centre, outside it" % angle(r)
            if abs(math.sqrt(sum(r[at[c]] ** 2 for c in "xyz")) - 1) > 1e-3:
                return "a hole point is off the sphere"
    return None


# ------------------------------------------------------------------------------------------------
# The cases. Each: files (name -> bytes, or a function of the data directory giving bytes), args
# ({d}: the case directory, {data}: CGAL's data set), rc, regex, points (in the output {d}/out/...,
# None when no output is expected), and optionally a check, dirs (directories to make) and keep
# (files the tool must leave in the output directory).


class Case:
    def __init__(self, name, args, rc, regex, files=None, points=None, output=None, check=None,
                 dirs=(), keep=()):
        self.name, self.args, self.rc, self.regex = name, args, rc, regex
        self.files, self.points, self.output, self.check = files or {}, points, output, check
        self.dirs, self.keep = dirs, keep


S2000 = sphere(2000)
INT_ROWS = [tuple(int(round(1000 * c)) for c in p) for p in S2000]
FLOAT = [("float", "x"), ("float", "y"), ("float", "z")]


def float_rows(points):
    return [tuple(struct.unpack("<f", struct.pack("<f", c))[0] for c in p) for p in points]


def with_line(points, index, text):
    """XYZ text of points with line `index` (0-based) replaced by text."""
    lines = xyz_text(points).splitlines(True)
    lines[index] = text + "\n"
    return "".join(lines).encode()


def off_text(points, declared=None, signature="OFF\n%d 0 0\n"):
    return ((signature % (len(points) if declared is None else declared)) + xyz_text(points)).encode()


def crlf_with_blank_line(points, index):
    lines = ["%r %r %r\r\n" % p for p in points]
    lines.insert(index, "\r\n")
    return "".join(lines).encode()


def nan_binary_rows():
    rows = float_rows(S2000)
    rows[6] = (float("nan"), 0.0, 0.0)
    return rows


def kitten(data):
    with open(os.path.join(data, "points_3", "kitten.xyz"), "rb") as f:
        return f.read()


def kitten_points_only(data):
    return b"".join(b" ".join(l.split()[:3]) + b"\n" for l in kitten(data).splitlines() if l.strip())


OUT_PLY = ["-o", "{d}/out/out.ply", "--size", "100"]
CASES = [
    # --- PLY coordinates CGAL 5.5 crashes on (SIGSEGV in its Point_set_3 filler) ---------------
    Case("ply_int_coordinates_ascii", ["{d}/in.ply"] + OUT_PLY, 0, r"in\.ply, 2000 points",
         {"in.ply": ply_bytes([("int", "x"), ("int", "y"), ("int", "z")], INT_ROWS)}, points=100,
         check=output_points_are_input_points),
    Case("ply_int_coordinates_binary", ["{d}/in.ply"] + OUT_PLY, 0, r"in\.ply, 2000 points",
         {"in.ply": ply_bytes([("int32", "x"), ("int32", "y"), ("int32", "z"), ("uchar", "red")],
                              [r + (i % 256,) for i, r in enumerate(INT_ROWS)], "binary_little_endian")},
         points=100, check=lambda d, o: output_points_are_input_points(d, o) or output_properties("red")(d, o)),
    Case("ply_float_and_double_mixed", ["{d}/in.ply"] + OUT_PLY, 0, r"in\.ply, 2000 points",
         {"in.ply": ply_bytes([("float", "x"), ("double", "y"), ("float", "z")], float_rows(S2000),
                              "binary_big_endian")}, points=100, check=output_points_are_input_points),
    Case("ply_short_normals", ["{d}/in.ply"] + OUT_PLY, 0, r"in\.ply, 2000 points",
         {"in.ply": ply_bytes(FLOAT + [("short", "nx"), ("short", "ny"), ("short", "nz")],
                              [p + tuple(int(round(100 * c)) for c in p) for p in float_rows(S2000)])},
         points=100, check=output_properties("nx", "ny", "nz", "insertion_radius", "border")),
    Case("ply_insertion_radius_float", ["{d}/in.ply"] + OUT_PLY, 0, r"in\.ply, 2000 points",
         {"in.ply": ply_bytes(FLOAT + [("float", "insertion_radius")], [p + (0.5,) for p in float_rows(S2000)],
                              "binary_little_endian")},
         points=100, check=output_properties("insertion_radius")),
    Case("ply_border_replaced", ["{d}/in.ply"] + OUT_PLY, 0, r"in\.ply, 2000 points",
         {"in.ply": ply_bytes(FLOAT + [("uchar", "border")], [p + (7,) for p in float_rows(S2000)],
                              "binary_little_endian")},
         points=100, check=output_properties("insertion_radius", "border")),
    # --- XYZ output of a set without normals (SIGSEGV in CGAL 5.5's write_XYZ) --------------------
    Case("xyz_output_without_normals", ["{d}/in.xyz", "-o", "{d}/out/out.xyz", "--size", "100"], 0,
         r"not written: insertion_radius", {"in.xyz": kitten_points_only}, points=100),
    Case("off_output", ["{data}/points_3/kitten.xyz", "-o", "{d}/out/out.off", "--size", "100"], 0,
         r"kitten\.xyz, 5210 points", points=100),
    # --- PLY header counts against the file size -----------------------------------------------
    Case("ply_vertex_count_huge", ["{d}/in.ply"] + OUT_PLY, 1,
         r"in\.ply': the PLY header declares 4000000000 vertices .* can hold at most \d+",
         {"in.ply": ply_bytes(FLOAT, float_rows(S2000[:10]), count=4000000000)}),
    Case("ply_vertex_count_negative", ["{d}/in.ply"] + OUT_PLY, 1,
         r"in\.ply', header line 3: the vertex count '-5' is not a non-negative integer",
         {"in.ply": ply_bytes(FLOAT, float_rows(S2000[:10]), count=-5)}),
    Case("ply_binary_truncated", ["{d}/in.ply"] + OUT_PLY, 1,
         r"declares 2000 vertices of 12 bytes each \(binary_little_endian\), but the 12000 bytes .* at most 1000",
         {"in.ply": ply_bytes(FLOAT, float_rows(S2000), "binary_little_endian")[:-12000]}),
    Case("ply_extra_data", ["{d}/in.ply"] + OUT_PLY, 1, r"data after the 1000 declared vertices",
         {"in.ply": ply_bytes(FLOAT, float_rows(S2000), count=1000)}),
    # --- PLY header structure -----------------------------------------------------------------------
    Case("ply_no_xyz", ["{d}/in.ply"] + OUT_PLY, 1, r"have no 'x' property .*only: a, b, c",
         {"in.ply": ply_bytes([("float", "a"), ("float", "b"), ("float", "c")], float_rows(S2000))}),
    Case("ply_no_end_header", ["{d}/in.ply"] + OUT_PLY, 1, r"no end_header",
         {"in.ply": ply_bytes(FLOAT, float_rows(S2000)).replace(b"end_header\n", b"")}),
    Case("ply_property_before_element", ["{d}/in.ply"] + OUT_PLY, 1, r"header line 3: a property before any element",
         {"in.ply": b"ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nproperty float y\n"
                    b"property float z\nend_header\n1 2 3\n"}),
    Case("ply_unknown_type", ["{d}/in.ply"] + OUT_PLY, 1, r"property type 'int64' is not one CGAL reads",
         {"in.ply": ply_bytes([("int64", "x"), ("float", "y"), ("float", "z")], INT_ROWS)}),
    Case("ply_duplicate_property", ["{d}/in.ply"] + OUT_PLY, 1, r"vertex property 'x' is declared twice",
         {"in.ply": ply_bytes(FLOAT + [("float", "x")], [p + (0,) for p in float_rows(S2000)])}),
    Case("ply_reserved_property_name", ["{d}/in.ply"] + OUT_PLY, 1, r"vertex property 'point' has a name",
         {"in.ply": ply_bytes(FLOAT + [("float", "point")], [p + (0,) for p in float_rows(S2000)])}),
    # --- non-finite and unreadable coordinates -------------------------------------------------------
    Case("ply_nan_binary", ["{d}/in.ply"] + OUT_PLY, 1, r"vertex 7 \(counting from 1\) has a non-finite coordinate",
         {"in.ply": ply_bytes(FLOAT, nan_binary_rows(), "binary_little_endian")}),
    Case("ply_nan_ascii", ["{d}/in.ply"] + OUT_PLY, 1, r"cannot parse the PLY data after 4 of 2000 vertices",
         {"in.ply": ply_bytes(FLOAT, [("nan", 0, 0) if i == 4 else r for i, r in enumerate(float_rows(S2000))])}),
    Case("off_nan_vertex", ["{d}/in.off"] + OUT_PLY, 1, r"in\.off', line 13: non-finite coordinate 'nan'",
         {"in.off": b"OFF\n2001 0 0\n" + with_line(S2000 + [(0, 0, 0)], 10, "nan nan nan")}),
    Case("off_count_mismatch", ["{d}/in.off"] + OUT_PLY, 1, r"declares 2001 vertices, the file holds 2000",
         {"in.off": off_text(S2000, declared=2001)}),
    Case("off_counts_on_signature_line", ["{d}/in.off"] + OUT_PLY, 1, r"line 1: .*'OFF' alone on its line",
         {"in.off": off_text(S2000, signature="OFF %d 0 0\n")}),
    Case("off_vertex_not_a_number", ["{d}/in.off"] + OUT_PLY, 1, r"line 6: 'a' is not a number",
         {"in.off": b"OFF\n2000 0 0\n" + with_line(S2000, 3, "a b c")}),
    Case("xyz_nan", ["{d}/in.xyz"] + OUT_PLY, 1, r"in\.xyz', line 11: non-finite coordinate 'nan'",
         {"in.xyz": with_line(S2000, 10, "nan 0 0")}),
    Case("xyz_overflow", ["{d}/in.xyz"] + OUT_PLY, 1, r"in\.xyz', line 11: non-finite coordinate '1e400'",
         {"in.xyz": with_line(S2000, 10, "1e400 0 0")}),
    Case("xyz_four_numbers", ["{d}/in.xyz"] + OUT_PLY, 1, r"line 11: 4 numbers; expected x y z or x y z nx ny nz",
         {"in.xyz": with_line(S2000, 10, "1 2 3 4")}),
    Case("xyz_count_line_mismatch", ["{d}/in.xyz"] + OUT_PLY, 1, r"first line declares 5 points, the file holds 2000",
         {"in.xyz": b"5\n" + xyz_text(S2000).encode()}),
    Case("xyz_crlf_blank_line", ["{d}/in.xyz"] + OUT_PLY, 1, r"line 3: a blank line of tabs or carriage returns",
         {"in.xyz": crlf_with_blank_line(S2000, 2)}),
    # --- the input file itself --------------------------------------------------------------------------
    Case("input_missing", ["{d}/missing.xyz"] + OUT_PLY, 1, r"cannot open input '.*missing\.xyz': No such file"),
    Case("input_directory", ["{d}/dir.xyz"] + OUT_PLY, 1, r"input '.*dir\.xyz' is a directory", dirs=("dir.xyz",)),
    Case("input_empty", ["{d}/in.xyz"] + OUT_PLY, 1, r"input '.*in\.xyz' is empty", {"in.xyz": b""}),
    Case("input_only_comments", ["{d}/in.xyz"] + OUT_PLY, 1, r"in\.xyz' holds no points",
         {"in.xyz": b"# nothing\n\n# here\n"}),
    Case("input_unknown_extension", ["{d}/in.txt"] + OUT_PLY, 1, r"input '.*in\.txt': unknown format '\.txt'",
         {"in.txt": xyz_text(S2000).encode()}),
    # --- outputs -------------------------------------------------------------------------------------
    Case("output_unknown_extension", ["{d}/in.xyz", "-o", "{d}/out/out.abc"], 1,
         r"^(?!.*points\n).*output '.*out\.abc': unknown format '\.abc'", {"in.xyz": xyz_text(S2000).encode()}),
    Case("output_is_input", ["{d}/in.xyz", "-o", "{d}/in.xyz", "--size", "100"], 1,
         r"-o '.*in\.xyz' names the input file; the input is never overwritten", {"in.xyz": xyz_text(S2000).encode()}),
    Case("output_is_input_through_link", ["{d}/in.xyz", "-o", "{d}/link.xyz", "--size", "100"], 1,
         r"names the input file", {"in.xyz": xyz_text(S2000).encode(), "link.xyz": "->in.xyz"}),
    Case("report_is_input", ["{d}/in.xyz", "--report", "{d}/in.xyz"] + OUT_PLY, 1,
         r"--report '.*in\.xyz' names the input file", {"in.xyz": xyz_text(S2000).encode()}),
    Case("report_is_output", ["{d}/in.xyz", "--report", "{d}/out/out.ply"] + OUT_PLY, 1,
         r"--report '.*out\.ply' names the output file too", {"in.xyz": xyz_text(S2000).encode()}),
    Case("output_is_directory", ["{d}/in.xyz", "-o", "{d}/out/dir.ply"], 1,
         r"cannot open output file '.*dir\.ply' for writing: it is a directory", {"in.xyz": xyz_text(S2000).encode()},
         dirs=("out/dir.ply",), keep=("dir.ply",)),
    Case("existing_output_kept_on_failure", ["{d}/in.xyz"] + OUT_PLY, 1, r"line 11: non-finite",
         {"in.xyz": with_line(S2000, 10, "nan 0 0"), "out/out.ply": b"an older output\n"}, keep=("out.ply",)),
    # --- exit codes and defaults --------------------------------------------------------------------------
    Case("help_exit_codes", ["--help"], 0, r"Exit codes:.*0 .*1 .*error.*2 .*usage.*3 .*density report fails"),
    # The building scan at 100 points is a known limit of the report (README, issue 15).
    Case("density_report_fails_exit_3", ["{data}/points_3/building.ply"] + OUT_PLY, 3,
         r"density check failed: .*exit code 3", points=100),
    # A density bound finer than the points: every distinct position, the band's defaults unchanged
    # (on 641d607 a message about an offset radius and a grid spacing the tool has no option for).
    Case("rho_finer_than_the_points", ["{d}/in.xyz", "-o", "{d}/out/out.ply", "--rho", "1e-9"], 0,
         r'"kept":2000,', {"in.xyz": xyz_text(S2000).encode()}, points=2000),
    Case("default_percent_10", ["{data}/points_3/kitten.xyz", "-o", "{d}/out/out.ply"], 0, r'"kept":521,', points=521),
    # --- resampling -----------------------------------------------------------------------------------
    Case("resample_ply", ["{d}/in.xyz", "--resample"] + OUT_PLY, 0, r'"kept":100,"resampled":true',
         {"in.xyz": xyz_text(S2000).encode()}, points=100, check=resampled_onto_the_sphere(False)),
    Case("resample_oriented_normals", ["{d}/in.ply", "--resample", "--fit-neighbors", "12"] + OUT_PLY, 0,
         r'"resampled":true', {"in.ply": ply_bytes([("double", c) for c in ("x", "y", "z", "nx", "ny", "nz")],
                                                    [p + p for p in S2000], "binary_little_endian")},
         points=100, check=resampled_onto_the_sphere(True)),
    Case("fit_neighbors_without_resample", ["{d}/in.xyz", "--fit-neighbors", "12"] + OUT_PLY, 2,
         r"--fit-neighbors: needs --resample", {"in.xyz": xyz_text(S2000).encode()}),
    Case("fit_neighbors_out_of_range", ["{d}/in.xyz", "--resample", "--fit-neighbors", "3"] + OUT_PLY, 2,
         r"--fit-neighbors: must be an integer from 6 to 1024.*got '3'", {"in.xyz": xyz_text(S2000).encode()}),
    Case("resample_fills_hole", ["{d}/in.xyz", "--resample", "-o", "{d}/out/out.ply", "--size", "800"], 0,
         r'"hole_points":[1-9][0-9]*,', {"in.xyz": xyz_text(with_hole(S8000, HOLE)).encode()}, points=800,
         check=hole_filled),
    Case("resample_keep_holes", ["{d}/in.xyz", "--resample", "--keep-holes", "-o", "{d}/out/out.ply", "--size", "400"], 0,
         r'"hole_points":0,', {"in.xyz": xyz_text(with_hole(S8000, HOLE)).encode()}, points=400),
    Case("keep_holes_without_resample", ["{d}/in.xyz", "--keep-holes"] + OUT_PLY, 2,
         r"--keep-holes: needs --resample", {"in.xyz": xyz_text(S2000).encode()}),
    Case("max_hole_radius_zero", ["{d}/in.xyz", "--max-hole-radius", "0"] + OUT_PLY, 2,
         r"--max-hole-radius: must be a finite number greater than 0.*got '0'", {"in.xyz": xyz_text(S2000).encode()}),
    # --- weights (a vertex property of a PLY input) -------------------------------------------------
    Case("weights_missing_property", ["{d}/in.ply", "--weights", "q"] + OUT_PLY, 2,
         r"--weights 'q': the input's vertices have no such property; their number properties: w, iw",
         {"in.ply": ply_bytes(FLOAT + [("float", "w"), ("int", "iw")], [p + (1.0, 2) for p in float_rows(S2000)])}),
    Case("weights_coordinate", ["{d}/in.ply", "--weights", "z"] + OUT_PLY, 2,
         r"--weights 'z': .*no such property \(coordinates and normals are not weights\)",
         {"in.ply": ply_bytes(FLOAT + [("float", "w")], [p + (1.0,) for p in float_rows(S2000)])}),
    Case("weights_list_property", ["{d}/in.ply", "--weights", "w"] + OUT_PLY, 2,
         r"--weights 'w': a list property \(list uchar int\); the weights must be a scalar property",
         {"in.ply": ply_bytes(FLOAT + [("list uchar int", "w")], [p + (2, 1, 1) for p in float_rows(S2000)])}),
    Case("weights_zero", ["{d}/in.ply", "--weights", "w"] + OUT_PLY, 1,
         r"--weights 'w': vertex 18 \(counting from 1\) has weight 0; every weight must be a number from 1e-30 to 1e30",
         {"in.ply": ply_bytes(FLOAT + [("float", "w")], [p + (0.0 if i == 17 else 1.0,)
                                                         for i, p in enumerate(float_rows(S2000))])}),
    Case("weights_above_1e30", ["{d}/in.ply", "--weights", "w"] + OUT_PLY, 1,
         r"--weights 'w': vertex 1 \(counting from 1\) has weight 1e\+31",
         {"in.ply": ply_bytes(FLOAT + [("double", "w")], [p + (1e31 if i == 0 else 1.0,)
                                                          for i, p in enumerate(float_rows(S2000))])}),
    # An int property; the weights kept in the output, no report, exit code 0.
    Case("weights_int_property", ["{d}/in.ply", "--weights", "w"] + OUT_PLY, 0,
         r'"weights":"w","density":null.*--weights: no density check',
         {"in.ply": ply_bytes(FLOAT + [("int", "w")], [p + (1 + (p[2] > 0),) for p in float_rows(S2000)])},
         points=100, check=output_properties("w", "insertion_radius", "border")),
    Case("resample_too_few_points", ["{d}/in.xyz", "--resample", "-o", "{d}/out/out.ply", "--size", "5"], 1,
         r"intrinsic_resample_point_set\(\): .*fitting_neighbors \+ 1 = 25 distinct points",
         {"in.xyz": xyz_text(S2000[:20]).encode()}),
]

# --- LAS (src/las_file.h) -------------------------------------------------------------------------
S2000_LAS = [p + ((i * 37) % 65536, 1 + i % 2, 2, i % 32, i % 256, i % 7, 5.0 + i / 8.0, i, 2 * i, 3 * i)
             for i, p in enumerate(S2000)]
LAS = las_bytes(S2000_LAS)
LAS_IN = ["{d}/in.las"] + OUT_PLY


def las_patched(**patch):
    """The 2000-point LAS with header fields replaced: name=(offset, struct format, value)."""
    return las_bytes(S2000_LAS, patch={at: struct.pack(f, v) for at, f, v in patch.values()})


CASES += [
    # The building scan as LAS 1.2 format 3 with every field set, simplified to the size asked:
    # the output of the input's scale and offset, each point an input point with its fields.
    # (Exit code 3: the building's density report fails at 1000 points too, a known limit, README.)
    Case("las_building_size", ["{d}/in.las", "-o", "{d}/out/out.las", "--size", "1000"], 3,
         r'"kept":1000,.*in\.las, 100000 points.*density check failed', {"in.las": lambda data: las_bytes(building_rows(data))},
         points=1000, check=las_output_matches_input),
    Case("las_1_4_format_6", ["{d}/in.las", "-o", "{d}/out/out.las", "--size", "100"], 0,
         r'"kept":100,.*\.las keeps the points and the LAS fields only; not written: insertion_radius, border',
         {"in.las": las_bytes(S2000_LAS, fmt=6, minor=4, scale=(0.0001, 0.0002, 0.0005), offset=(-3, -2, -1))},
         points=100, check=las_output_matches_input),
    Case("las_extra_bytes_skipped", ["{d}/in.las", "-o", "{d}/out/out.las", "--size", "100"], 0, r'"kept":100,',
         {"in.las": las_bytes(S2000_LAS, record_length=40)}, points=100,
         check=lambda d, o: las_output_matches_input(d, o)),
    Case("las_to_ply", LAS_IN, 0, r'"kept":100,', {"in.las": LAS}, points=100,
         check=lambda d, o: output_properties("insertion_radius", "border")(d, o) or ply_fields_match_las_input(d, o)),
    Case("las_output_of_xyz_too_large", ["{d}/in.xyz", "-o", "{d}/out/out.las", "--size", "100"], 1,
         r"LAS output: point \d+ \(counting from 1\) has . = .*LAS's 32-bit integers cannot hold at scale 0\.001",
         {"in.xyz": xyz_text(sphere(2000, 2e6)).encode()}),
    Case("las_output_laz", ["{d}/in.las", "-o", "{d}/out/out.laz", "--size", "100"], 1,
         r"output '.*out\.laz': LAZ \(compressed LAS\) is not supported.*write \.las", {"in.las": LAS}),
    Case("las_input_laz_extension", ["{d}/in.laz"] + OUT_PLY, 1,
         r"input '.*in\.laz': LAZ \(compressed LAS\) is not supported: decompress it with laszip first",
         {"in.laz": LAS}),
    Case("las_laz_compression_bits", LAS_IN, 1,
         r"in\.las': LAZ \(compressed LAS\) is not supported: decompress it with laszip first \(the point data "
         r"format has the compression bits set\)", {"in.las": las_patched(fmt=(104, "<B", 0x83))}),
    Case("las_wrong_signature", LAS_IN, 1, r"in\.las': not a LAS file \(it does not start with the signature 'LASF'\)",
         {"in.las": b"LASX" + LAS[4:]}),
    Case("las_truncated_header", LAS_IN, 1, r"in\.las': truncated: 100 bytes, fewer than a LAS header's 227",
         {"in.las": LAS[:100]}),
    Case("las_truncated_points", LAS_IN, 1,
         r"declares 2000 points of 34 bytes each, but the 67983 bytes after the point data offset can hold at most 1999",
         {"in.las": LAS[:-17]}),
    Case("las_count_beyond_file", LAS_IN, 1, r"declares 4000000000 points of 34 bytes each, .* can hold at most 2000",
         {"in.las": las_patched(count=(107, "<I", 4000000000))}),
    Case("las_zero_points", LAS_IN, 1, r"in\.las': the LAS header declares 0 points",
         {"in.las": las_patched(count=(107, "<I", 0))}),
    Case("las_extra_data", LAS_IN, 1, r"in\.las': 34 bytes after the 1999 declared points",
         {"in.las": las_patched(count=(107, "<I", 1999))}),
    Case("las_record_length_too_short", LAS_IN, 1,
         r"the point record length is 20 bytes, but format 3 needs at least 34",
         {"in.las": las_patched(length=(105, "<H", 20))}),
    Case("las_header_size_too_small", LAS_IN, 1, r"the header size is 100 bytes; LAS 1\.2 needs at least 227",
         {"in.las": las_patched(size=(94, "<H", 100))}),
    Case("las_point_offset_beyond_file", LAS_IN, 1, r"the point data offset 99999999 lies beyond the file",
         {"in.las": las_patched(offset=(96, "<I", 99999999))}),
    Case("las_vlr_past_points", LAS_IN, 1, r"variable length record 1 of 3 would run past the point data offset 227",
         {"in.las": las_patched(vlrs=(100, "<I", 3))}),
    Case("las_version_1_0", LAS_IN, 1, r"LAS version 1\.0 is not supported \(LAS 1\.2, 1\.3 and 1\.4 are\)",
         {"in.las": las_patched(minor=(25, "<B", 0))}),
    Case("las_unknown_format", LAS_IN, 1, r"unknown point data format 11; LAS formats are 0 to 10",
         {"in.las": las_patched(fmt=(104, "<B", 11))}),
    Case("las_format_6_in_1_2", LAS_IN, 1, r"point data format 6 needs LAS 1\.4, the header says 1\.2",
         {"in.las": las_patched(fmt=(104, "<B", 6))}),
    Case("las_nan_scale", LAS_IN, 1, r"the y scale factor is nan; it must be a finite number other than 0",
         {"in.las": las_patched(scale=(139, "<d", float("nan")))}),
    Case("las_infinite_offset", LAS_IN, 1, r"the z offset is not finite",
         {"in.las": las_patched(offset=(171, "<d", float("inf")))}),
]

# Coordinates far from the unit scale, and an outlier: the library computes in a frame scaled by a
# power of two and estimates the spacing robustly.
for name, make in [("sphere_with_outlier", lambda: sphere(5000) + [(1000.0, 0.0, 0.0)]),
                   ("sphere_scaled_1e150", lambda: sphere(5000, 1e150)),
                   ("sphere_scaled_1e-150", lambda: sphere(5000, 1e-150)),
                   ("sphere_scaled_1e40", lambda: sphere(5000, 1e40)),
                   ("sphere_scaled_1e300", lambda: sphere(5000, 1e300)),
                   ("sphere_translated_1e9", lambda: sphere(5000, 1.0, 1e9))]:
    CASES.append(Case("coordinates_" + name, ["{d}/in.xyz", "-o", "{d}/out/out.ply", "--size", "200"], 0,
                      r'"kept":200,', {"in.xyz": lambda data, make=make: xyz_text(make()).encode()},
                      points=200))

# ------------------------------------------------------------------------------------------------
# Running


def sha256_tree(root, skip):
    out = {}
    for base, dirs, files in os.walk(root):
        dirs[:] = [x for x in dirs if os.path.join(base, x) != skip]
        for f in files:
            p = os.path.join(base, f)
            if os.path.islink(p):
                continue
            with open(p, "rb") as h:
                out[os.path.relpath(p, root)] = hashlib.sha256(h.read()).hexdigest()
    return out


def prepare(case, work, data):
    d = os.path.join(work, case.name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(os.path.join(d, "out"))
    for sub in case.dirs:
        os.makedirs(os.path.join(d, sub), exist_ok=True)
    for name, content in case.files.items():
        path = os.path.join(d, name)
        if isinstance(content, str) and content.startswith("->"):
            os.symlink(content[2:], path)
            continue
        with open(path, "wb") as f:
            f.write(content(data) if callable(content) else content)
    return d


def run_case(case, tool, work, data):
    """Returns a list of failures (empty: the case passes) and the tool's output."""
    d = prepare(case, work, data)
    out_dir = os.path.join(d, "out")
    before = sha256_tree(d, out_dir)
    kept_before = {k: sha256_tree(out_dir, None).get(k) for k in case.keep}
    args = [a.format(d=d, data=data) for a in case.args]
    try:
        p = subprocess.run([tool] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300)
        rc, text = p.returncode, p.stdout.decode(errors="replace") + p.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return ["timed out after 300 s"], ""
    failures = []
    if rc != case.rc:
        failures.append("exit code %d, expected %d" % (rc, case.rc))
    if not re.search(case.regex, text, re.S):
        failures.append("output does not match %r" % case.regex)
    after = sha256_tree(d, out_dir)
    if after != before:
        changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
        failures.append("input files changed: %s" % ", ".join(changed))
    left = sorted(os.listdir(out_dir))
    for k in case.keep:
        if os.path.isfile(os.path.join(out_dir, k)) and sha256_tree(out_dir, None).get(k) != kept_before[k]:
            failures.append("existing %s was changed" % k)
    if case.points is None:
        extra = [f for f in left if f not in case.keep]
        if extra:
            failures.append("files left in the output directory: %s" % ", ".join(extra))
    else:
        out = args[args.index("-o") + 1] if "-o" in args else None
        if out is None or not os.path.isfile(out):
            failures.append("no output written")
        else:
            try:
                n = count_points(out)
                if n != case.points:
                    failures.append("%d points in the output, expected %d" % (n, case.points))
                elif case.check:
                    err = case.check(d, out)
                    if err:
                        failures.append(err)
            except (ValueError, IndexError, UnicodeDecodeError) as e:
                failures.append("output unreadable: %s" % e)
            others = [f for f in left if os.path.join(out_dir, f) != out and f not in case.keep]
            if others:
                failures.append("other files left in the output directory: %s" % ", ".join(others))
    return failures, text


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tool")
    ap.add_argument("--work")
    ap.add_argument("--data")
    ap.add_argument("command", choices=["list", "run", "all"])
    ap.add_argument("cases", nargs="*")
    a = ap.parse_args()
    if a.command == "list":
        print("\n".join(c.name for c in CASES))
        return 0
    if not (a.tool and a.work and a.data):
        ap.error("run and all need --tool, --work and --data")
    by_name = {c.name: c for c in CASES}
    unknown = [n for n in a.cases if n not in by_name]
    if unknown:
        ap.error("unknown cases: %s" % ", ".join(unknown))
    chosen = [by_name[n] for n in a.cases] if a.command == "run" else CASES
    status = 0
    for c in chosen:
        failures, text = run_case(c, a.tool, a.work, a.data)
        message = [l for l in re.split(r"[\r\n]+", text) if l and not l.startswith("[") and '"density"' not in l]
        print("%-36s %s | %s" % (c.name, "FAIL: " + "; ".join(failures) if failures else "ok",
                                 " / ".join(message[-2:])[:300]))
        if failures:
            status = 1
            if a.command == "run":
                print("--- output:\n" + text)
    return status


if __name__ == "__main__":
    sys.exit(main())

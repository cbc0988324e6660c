#!/usr/bin/env python3
"""The figures of the user manual, from real runs of the command-line tool and the benchmark.

Each figure is one function registered with @figure: it makes its inputs (synthetic ones with a
fixed seed, or CGAL's data set in BUILD/cgal_data/data/points_3/), runs
BUILD/src/intrinsic_simplify on them (or BUILD/benchmark/benchmark_simplification, which runs CGAL's
grid and hierarchy simplifications beside ours), reads the outputs back, renders a PNG into
doc/Intrinsic_simplification/fig/ and prints the numbers the figure shows (quoted by the manual's
captions). Run through scripts/make_figures.sh, which installs matplotlib and SciPy and builds the tool
and the benchmark:

    bash scripts/make_figures.sh                      # every figure
    bash scripts/make_figures.sh build hole_filling   # one figure (BUILD_DIR first)

A new figure is one more function: make its inputs, call run_tool() (or run_benchmark()),
read_points(), render with draw_points() on the axes of new_figure(), save with save_figure().
"""

import argparse
import itertools
import json
import os
import subprocess
import sys
import time

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NO_SOURCE = 4294967295  # source_index of a point filling a hole
SEED = 20240  # numpy's generator for every synthetic input and random subset
TOOL_SEED = 42  # the tool's --seed (its default)

FIGURES = {}


def figure(function):
    """Registers a figure function, named for the PNG it writes."""
    FIGURES[function.__name__] = function
    return function


class Context:
    def __init__(self, build, out, work):
        self.build, self.out, self.work = build, out, work
        self.tool = os.path.join(build, "src", "intrinsic_simplify")
        self.benchmark = os.path.join(build, "benchmark", "benchmark_simplification")
        self.data = os.path.join(build, "cgal_data", "data", "points_3")

    def work_file(self, name):
        return os.path.join(self.work, name)

    def data_file(self, name):
        """A file of CGAL's data set: NAME in points_3/, or meshes/NAME."""
        path = os.path.join(os.path.dirname(self.data), name) if "/" in name else os.path.join(self.data, name)
        if not os.path.exists(path):
            sys.exit(f"missing {path}: configure the build (cmake) to extract CGAL's data set")
        return path


# ---------------------------------------------------------------------------------------------
# Point set files

PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
             "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
             "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply(path):
    """The vertex element of a PLY file (ascii or binary) as a dict of numpy arrays, by property."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"ply":
            raise ValueError(f"{path}: not a PLY file")
        fmt, elements = None, []  # elements: [name, count, [(property, type)]]
        while True:
            line = f.readline()
            if not line:
                raise ValueError(f"{path}: no end_header")
            words = line.decode("ascii", "replace").split()
            if not words or words[0] in ("comment", "obj_info"):
                continue
            if words[0] == "format":
                fmt = words[1]
            elif words[0] == "element":
                elements.append([words[1], int(words[2]), []])
            elif words[0] == "property":
                if words[1] == "list":
                    elements[-1][2].append((words[4], None))
                else:
                    elements[-1][2].append((words[2], PLY_TYPES[words[1]]))
            elif words[0] == "end_header":
                break
        name, count, props = elements[0]
        if name != "vertex" or any(t is None for _, t in props):
            raise ValueError(f"{path}: the first element is not a vertex element of scalars")
        if fmt == "ascii":
            table = np.loadtxt(f, max_rows=count, ndmin=2, usecols=range(len(props)))
            return {p: table[:, i] for i, (p, _) in enumerate(props)}
        order = {"binary_little_endian": "<", "binary_big_endian": ">"}[fmt]
        dtype = np.dtype([(p, order + t) for p, t in props])
        table = np.frombuffer(f.read(dtype.itemsize * count), dtype=dtype, count=count)
        return {p: table[p].astype(np.float64) for p, _ in props}


def read_points(path):
    """(positions n x 3, properties dict) of a PLY or XYZ file; properties hold the PLY's others."""
    if path.endswith(".ply"):
        props = read_ply(path)
        xyz = np.column_stack([props.pop("x"), props.pop("y"), props.pop("z")])
        return xyz, props
    table = np.loadtxt(path, ndmin=2)
    props = {}
    if table.shape[1] >= 6:
        props = {"nx": table[:, 3], "ny": table[:, 4], "nz": table[:, 5]}
    return table[:, :3].copy(), props


def write_ply(path, xyz, normals=None):
    """An ascii PLY of the points (and normals)."""
    with open(path, "w") as f:
        f.write(f"ply\nformat ascii 1.0\ncomment made by scripts/make_figures.py\nelement vertex {len(xyz)}\n")
        f.write("property double x\nproperty double y\nproperty double z\n")
        if normals is not None:
            f.write("property double nx\nproperty double ny\nproperty double nz\n")
        table = xyz if normals is None else np.column_stack([xyz, normals])
        f.write("end_header\n")
        np.savetxt(f, table, fmt="%.17g")


# ---------------------------------------------------------------------------------------------
# The tool

def run_tool(ctx, inp, out, *options, report=True):
    """Runs intrinsic_simplify INPUT -o OUTPUT OPTIONS --report; returns its JSON report.
    Exit code 3 (written, density report fails) is accepted and said; anything else stops.
    report=False for runs without a density report (weighted ones): returns None."""
    if not report:
        command = [ctx.tool, inp, "-o", out, "--seed", str(TOOL_SEED), "--quiet", *options]
        done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            sys.exit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr[-2000:]}")
        print(f"  ran: intrinsic_simplify {' '.join(os.path.basename(c) for c in command[1:])}")
        return None
    report = out + ".json"
    command = [ctx.tool, inp, "-o", out, "--seed", str(TOOL_SEED), "--report", report, *options]
    start = time.time()
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode not in (0, 3):
        sys.exit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr[-2000:]}")
    with open(report) as f:
        result = json.load(f)
    shown = " ".join(os.path.basename(c) if os.path.isabs(c) else c for c in command[1:])
    holds = all(level["ok"] for level in result["levels"]) if "levels" in result else result["density"]["ok"]
    verdict = "holds" if holds else "FAILS (exit code 3)"
    print(f"  ran: intrinsic_simplify {shown}  ({time.time() - start:.1f} s; density report {verdict})")
    return result


def run_benchmark(ctx, name, *options):
    """Runs benchmark_simplification OPTIONS --csv; returns its CSV lines as dicts (case, input,
    target, method, output, seconds, other_cores) and keeps its printout in WORK/NAME.txt."""
    if not os.access(ctx.benchmark, os.X_OK):
        sys.exit(f"missing {ctx.benchmark}: build it (bash scripts/make_figures.sh does)")
    csv, log = ctx.work_file(name + ".csv"), ctx.work_file(name + ".txt")
    command = [ctx.benchmark, *options, "--csv", csv]
    start = time.time()
    with open(log, "w") as f:
        done = subprocess.run(command, stdout=f, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({done.returncode}); see {log}")
    shown = " ".join(os.path.relpath(c, ctx.work) if os.path.isabs(c) else c for c in command[1:])
    print(f"  ran: benchmark_simplification {shown}  ({time.time() - start:.1f} s; printout {log})")
    with open(csv) as f:
        head = f.readline().strip().split(",")
        rows = [dict(zip(head, line.strip().split(","))) for line in f if line.strip()]
    for r in rows:
        for key in ("input", "target", "output"):
            r[key] = int(r[key])
        for key in ("seconds", "other_cores"):
            r[key] = float(r[key])
    return rows


# ---------------------------------------------------------------------------------------------
# Geometry helpers (brute force in blocks: the figures' point sets are small)

def nearest_distances(queries, points, exclude_self=False, block=1024):
    """Distance from every query to its nearest point (to its nearest other point with
    exclude_self, the queries being the points)."""
    points = np.asarray(points, dtype=np.float64)
    p2 = np.einsum("ij,ij->i", points, points)
    result = np.empty(len(queries))
    for start in range(0, len(queries), block):
        q = queries[start:start + block]
        d2 = np.einsum("ij,ij->i", q, q)[:, None] + p2[None, :] - 2.0 * q @ points.T
        if exclude_self:
            d2[np.arange(len(q)), np.arange(start, start + len(q))] = np.inf
        result[start:start + block] = np.sqrt(np.maximum(d2.min(axis=1), 0.0))
    return result


def average_spacing(points, k=6, block=1024):
    """Mean distance of every point to its k nearest other points, averaged: CGAL's
    compute_average_spacing(points, k)."""
    p2 = np.einsum("ij,ij->i", points, points)
    total = 0.0
    for start in range(0, len(points), block):
        q = points[start:start + block]
        d2 = np.einsum("ij,ij->i", q, q)[:, None] + p2[None, :] - 2.0 * q @ points.T
        d2[np.arange(len(q)), np.arange(start, start + len(q))] = np.inf
        nearest = np.partition(d2, k - 1, axis=1)[:, :k]
        total += np.sqrt(np.maximum(nearest, 0.0)).sum()
    return total / (k * len(points))


def uniform_sphere(rng, n):
    v = rng.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1)[:, None]


def direction(azimuth, elevation):
    a, e = np.radians(azimuth), np.radians(elevation)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def evenness(subset, points):
    """(minimum separation, coverage radius) of a subset of points, in Euclidean distance (with
    SciPy's k-d tree when it is there: the same distances, fast for a million points)."""
    try:
        from scipy.spatial import cKDTree
    except ImportError:
        return nearest_distances(subset, subset, exclude_self=True).min(), nearest_distances(points, subset).max()
    tree = cKDTree(subset)
    return tree.query(subset, k=2)[0][:, 1].min(), tree.query(points, k=1)[0].max()


# ---------------------------------------------------------------------------------------------
# Rendering

def view_frame(azimuth, elevation):
    """(right, up, towards the viewer) of an orthographic camera."""
    d = direction(azimuth, elevation)
    right = np.cross([0.0, 0.0, 1.0], d)
    if np.linalg.norm(right) < 1e-9:
        right = np.array([0.0, 1.0, 0.0]) if d[2] > 0 else np.array([0.0, -1.0, 0.0])
    right /= np.linalg.norm(right)
    return right, np.cross(d, right), d


def draw_points(ax, xyz, frame, color, size=1.0, normals=None, shade=0.6, cull=False, depth_shade=0.0,
                marker="o", zorder=1, label=None, edgecolor="none", linewidth=0.0):
    """Points as seen by the orthographic camera frame (see view_frame), painted far to near.
    normals: shaded by |n . view| (1 - shade to 1); cull: only the points facing the camera;
    depth_shade: the farthest points darkened by this fraction. Returns the screen coordinates."""
    right, up, d = frame
    xyz = np.asarray(xyz)
    color = np.broadcast_to(np.asarray(matplotlib.colors.to_rgba_array(color), dtype=float), (len(xyz), 4)).copy()
    keep = np.ones(len(xyz), dtype=bool)
    factor = np.ones(len(xyz))
    if normals is not None:
        facing = normals @ d
        if cull:
            keep &= facing > 0
        factor *= (1.0 - shade) + shade * np.abs(facing)
    depth = xyz @ d
    if depth_shade > 0 and len(xyz) > 1 and np.ptp(depth) > 0:
        factor *= 1.0 - depth_shade * (depth.max() - depth) / np.ptp(depth)
    color[:, :3] *= factor[:, None]
    order = np.argsort(depth[keep], kind="stable")
    idx = np.nonzero(keep)[0][order]
    u, v = xyz[idx] @ right, xyz[idx] @ up
    ax.scatter(u, v, s=size, c=color[idx], marker=marker, linewidths=linewidth, edgecolors=edgecolor,
               zorder=zorder, label=label, rasterized=True)
    return u, v


def new_figure(rows, cols, width_px=1200, height_px=None, dpi=100, height_ratios=None):
    height_px = height_px or int(width_px / cols * rows)
    fig, axes = plt.subplots(rows, cols, figsize=(width_px / dpi, height_px / dpi), dpi=dpi, squeeze=False,
                             gridspec_kw=None if height_ratios is None else {"height_ratios": height_ratios})
    for ax in axes.flat:
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        for side in ax.spines.values():
            side.set_visible(False)
    return fig, axes


def save_figure(ctx, fig, name):
    path = os.path.join(ctx.out, name + ".png")
    fig.savefig(path, dpi=fig.dpi, facecolor="white")
    plt.close(fig)
    try:  # a palette image is several times smaller; Pillow comes with Debian's matplotlib
        from PIL import Image
        image = Image.open(path).convert("RGB")
        image.quantize(colors=256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE).save(path, optimize=True)
    except ImportError:
        pass
    print(f"  wrote {os.path.relpath(path, ROOT)} ({os.path.getsize(path) // 1024} KB)")


# ---------------------------------------------------------------------------------------------
# Figures

INPUT_GREY = "#9a9a9a"
OURS_BLUE = "#2a62c9"
HOLE_RED = "#e0301e"
BORDER_ORANGE = "#f2a100"


def draw_resampled(ax, xyz, props, frame, size, normals=None, cull=False, depth_shade=0.0):
    """An output of --resample: hole points in red, border points in orange, the others in blue."""
    hole, border = props["source_index"] == NO_SOURCE, props["border"] == 1
    for mask, colour, scale, z in ((~hole & ~border, OURS_BLUE, 1.0, 2), (border & ~hole, BORDER_ORANGE, 1.3, 3),
                                   (hole, HOLE_RED, 2.0, 4)):
        draw_points(ax, xyz[mask], frame, colour, size=size * scale, zorder=z, cull=cull, depth_shade=depth_shade,
                    normals=None if normals is None else normals[mask], shade=0.4)


def coverage_radius(queries, samples):
    """Largest great-circle distance from a query to its nearest sample (unit vectors)."""
    return max(np.arccos(np.clip((q @ samples.T).max(axis=1), -1, 1)).max()
               for q in np.array_split(queries, max(1, len(queries) // 2048)))


@figure
def hole_filling(ctx):
    """A sphere with a small hole (bridged by the band, filled) and a large one (kept as a
    border), resampled with and without hole filling; the same on a floor of CGAL's building scan."""
    rng = np.random.default_rng(SEED)
    n, m = 20000, 2000
    sphere = uniform_sphere(rng, n)
    s = average_spacing(sphere)
    small_centre, large_centre = direction(-28, 12), direction(30, -8)
    small, large = 4 * s, 10 * s

    def arc(points, c):
        return np.arccos(np.clip(points @ c, -1, 1))

    holed = sphere[(arc(sphere, small_centre) >= small) & (arc(sphere, large_centre) >= large)]
    inp = ctx.work_file("sphere_holes.ply")
    write_ply(inp, holed, normals=holed)
    print(f"  sphere: {n} uniformly random points, average spacing s = {s:.5f}; round holes of radius "
          f"{small / s:.0f} s and {large / s:.0f} s (great-circle): {len(holed)} points left")
    # Exact coverage on the sphere, from a fine uniform sampling: around the small hole (within 3 s
    # of its rim) and everywhere but the large hole.
    fine = uniform_sphere(np.random.default_rng(SEED + 1), 200000)
    near_small, outside_large = fine[arc(fine, small_centre) < small + 3 * s], fine[arc(fine, large_centre) >= large]
    runs = {}
    for label, options in (("kept", ["--keep-holes"]), ("filled", [])):
        out = ctx.work_file(f"sphere_holes_{label}.ply")
        report = run_tool(ctx, inp, out, "--size", str(m), "--resample", *options)
        xyz, props = read_points(out)
        unit = xyz / np.linalg.norm(xyz, axis=1)[:, None]
        hole = props["source_index"] == NO_SOURCE
        off = np.abs(np.linalg.norm(xyz[hole], axis=1) - 1).max() if hole.any() else 0.0
        runs[label] = (xyz, props, unit)
        print(f"    holes {label}: {len(xyz)} points, {int(hole.sum())} filling holes (report: {report['hole_points']}; "
              f"{int((hole & (arc(unit, small_centre) < small)).sum())} in the small hole; from its centre: "
              f"{', '.join(f'{a / s:.2f} s' for a in arc(unit[hole], small_centre)) or 'none'}; "
              f"within {off / s:.1g} s of the sphere), {int((arc(unit, small_centre) < small).sum())} output points "
              f"in the small hole and {int((arc(unit, large_centre) < large).sum())} in the large one, "
              f"{int((props['border'] == 1).sum())} border points; exact coverage radius "
              f"{coverage_radius(near_small, unit) / s:.2f} s around the small hole, "
              f"{coverage_radius(outside_large, unit) / s:.2f} s on the sphere but the large hole")

    # CGAL's building scan: a floor with a gap, chosen by eye among the places with hole points;
    # seen from above.
    scan_in = ctx.data_file("building.ply")
    scan, _ = read_points(scan_in)
    centre, half = np.array([3.3, 11.6, -1.8]), 2.5
    in_box = np.all(np.abs(scan - centre) < half, axis=1)
    scan_runs = {}
    for label, options in (("kept", ["--keep-holes"]), ("filled", [])):
        out = ctx.work_file(f"building_{label}.ply")
        report = run_tool(ctx, scan_in, out, "--percent", "10", "--resample", *options)
        xyz, props = read_points(out)
        hole = props["source_index"] == NO_SOURCE
        box = np.all(np.abs(xyz - centre) < half, axis=1)
        scan_runs[label] = (xyz[box], {k: v[box] for k, v in props.items()})
        print(f"    building, holes {label}: {len(scan)} -> {len(xyz)} points, {int(hole.sum())} filling holes "
              f"(report: {report['hole_points']}), {int((props['border'] == 1).sum())} border points; in the "
              f"{2 * half:.0f} m box around ({centre[0]}, {centre[1]}, {centre[2]}): {int(in_box.sum())} input points, "
              f"{int(box.sum())} output points, {int((box & hole).sum())} filling holes, "
              f"{int((hole & (np.linalg.norm(xyz - centre, axis=1) < 1.0)).sum())} of them within 1 m of its centre")

    fig, axes = new_figure(2, 3, 1200, 700)
    frame = view_frame(0, 2)
    a = axes[0]
    draw_points(a[0], holed, frame, "#6d6d6d", size=0.8, normals=holed, cull=True)
    a[0].set_title(f"(a) input: {n:,} points on a sphere, holes of\n4 s (left) and 10 s (right): {len(holed):,} left",
                   fontsize=10)
    for ax, label, title in ((a[1], "kept", "(b) --resample --keep-holes --size 2000:\nthe small hole stays a gap"),
                             (a[2], "filled", "(c) --resample --size 2000: {} hole point\n(red), border points (orange); rims dashed")):
        xyz, props, unit = runs[label]
        draw_resampled(ax, xyz, props, frame, 11, normals=unit, cull=True)
        holes = int((props["source_index"] == NO_SOURCE).sum())
        ax.set_title(title.format(holes).replace("hole point\n", "hole points\n" if holes != 1 else "hole point\n"),
                     fontsize=10)
    for ax in a[1:]:  # the holes' rims, dashed
        for c, r in ((small_centre, small), (large_centre, large)):
            e1 = np.cross(c, [0.0, 0.0, 1.0])
            e1 /= np.linalg.norm(e1)
            t = np.linspace(0, 2 * np.pi, 200)[:, None]
            rim = np.cos(r) * c + np.sin(r) * (np.cos(t) * e1 + np.sin(t) * np.cross(c, e1))
            ax.plot(rim @ frame[0], rim @ frame[1], "--", color="#333333", linewidth=0.8, zorder=5)
    for ax in a:
        ax.set_xlim(-0.9, 0.9)
        ax.set_ylim(-0.55, 0.62)
    top = view_frame(0, 90)
    b = axes[1]
    draw_points(b[0], scan[in_box], top, "#6d6d6d", size=2)
    b[0].set_title(f"(d) building scan, a floor seen from above\n({2 * half:.0f} m across): {int(in_box.sum())} input points",
                   fontsize=10)
    for ax, label, title in ((b[1], "kept", "(e) --resample --keep-holes --percent 10"),
                             (b[2], "filled", "(f) --resample --percent 10:\n{} hole points here")):
        xyz, props = scan_runs[label]
        draw_points(ax, scan[in_box], top, "#a8a8a8", size=2)
        draw_resampled(ax, xyz, props, top, 22)
        ax.set_title(title.format(int((props["source_index"] == NO_SOURCE).sum())), fontsize=10)
    cu, cv = centre @ top[0], centre @ top[1]
    for ax in b:
        ax.set_xlim(cu - half, cu + half)
        ax.set_ylim(cv - half, cv + half)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.93, wspace=0.03, hspace=0.18)
    save_figure(ctx, fig, "hole_filling")


def wavy_patch(rng, n, ratio):
    """n points on the height field z = 0.06 sin(3 pi x) sin(2 pi y) over [0, 1]^2, their density
    (per unit of the plane) growing linearly from 1 at x = 0 to ratio at x = 1; and the normals."""
    u = rng.random(n)
    a = (ratio - 1) / 2  # density 1 + (ratio - 1) x, cumulative x + a x^2, normalised by 1 + a
    x = (-1 + np.sqrt(1 + 4 * a * (1 + a) * u)) / (2 * a)
    y = rng.random(n)
    z = 0.06 * np.sin(3 * np.pi * x) * np.sin(2 * np.pi * y)
    fx = 0.06 * 3 * np.pi * np.cos(3 * np.pi * x) * np.sin(2 * np.pi * y)
    fy = 0.06 * 2 * np.pi * np.sin(3 * np.pi * x) * np.cos(2 * np.pi * y)
    normals = np.column_stack([-fx, -fy, np.ones(n)])
    return np.column_stack([x, y, z]), normals / np.linalg.norm(normals, axis=1)[:, None]


def spacing_ratio(subset, coordinate, low, high):
    """Mean nearest-neighbour distance within the subset where coordinate < low over the same
    where coordinate > high (1: as spread at both ends)."""
    nn = nearest_distances(subset, subset, exclude_self=True)
    return nn[coordinate < low].mean() / nn[coordinate > high].mean()


@figure
def non_uniform(ctx):
    """Scans of uneven density simplified to 10 %: a wavy patch whose density grows 1:10 along x,
    and CGAL's radar scan (a globe sampled where the radar stations are); ours against a plain
    random subset of the same size."""
    rng = np.random.default_rng(SEED + 2)
    n = 20000
    patch, patch_normals = wavy_patch(rng, n, 10.0)
    inp, out = ctx.work_file("wavy_patch.ply"), ctx.work_file("wavy_patch_10.ply")
    write_ply(inp, patch, normals=patch_normals)
    report = run_tool(ctx, inp, out, "--percent", "10")
    ours, ours_props = read_points(out)
    random_patch = patch[rng.choice(n, len(ours), replace=False)]
    print(f"  wavy patch: {n} points, density 1:10 from x = 0 to x = 1; mean nearest-neighbour distance "
          f"at x < 0.1 over x > 0.9 (1 = as spread at both ends), Euclidean separation and coverage radius "
          f"(coverage / separation; 1 for a perfectly even subset):")
    rows = [("input", patch, None), (f"ours, {len(ours)}", ours, report), (f"random, {len(random_patch)}", random_patch, None)]
    for label, points, r in rows:
        line = f"    {label}: spacing ratio {spacing_ratio(points, points[:, 0], 0.1, 0.9):.2f}"
        if points is not patch:
            separation, coverage = evenness(points, patch)
            line += f", separation {separation:.4f}, coverage {coverage:.4f} ({coverage / separation:.2f})"
        if r is not None:
            line += f"; the tool's report: rho {r['density']['rho']:.4f}, coverage {r['density']['coverage_radius']:.4f}"
        print(line)

    scan_in = ctx.data_file("radar.xyz")
    scan_out = ctx.work_file("radar_10.ply")
    scan_report = run_tool(ctx, scan_in, scan_out, "--percent", "10")
    radar, _ = read_points(scan_in)
    radar_ours, _ = read_points(scan_out)
    radar_random = radar[rng.choice(len(radar), len(radar_ours), replace=False)]
    radius = np.linalg.norm(radar, axis=1)
    print(f"  radar: {len(radar)} points at {radius.min():.2f} to {radius.max():.2f} from the origin (a globe);"
          f" -> {len(radar_ours)}; nearest-neighbour distance 5th / 50th / 95th percentile, separation, coverage:")
    for label, points in (("input", radar), (f"ours, {len(radar_ours)}", radar_ours),
                          (f"random, {len(radar_random)}", radar_random)):
        nn = nearest_distances(points, points, exclude_self=True)
        p5, p50, p95 = np.percentile(nn, [5, 50, 95])
        line = f"    {label}: nearest-neighbour distance {p5:.2f} / {p50:.2f} / {p95:.2f} (95th / 5th: {p95 / p5:.1f})"
        if points is not radar:
            separation, coverage = evenness(points, radar)
            line += f", separation {separation:.3f}, coverage {coverage:.2f} ({coverage / separation:.1f})"
        print(line)
    print(f"    the tool's report: rho {scan_report['density']['rho']:.3f}, coverage "
          f"{scan_report['density']['coverage_radius']:.3f}, {'holds' if scan_report['density']['ok'] else 'fails'}")

    fig, axes = new_figure(2, 3, 1200, 800)
    frame = view_frame(-90, 62)
    for ax, (label, points, _), size in zip(axes[0], rows, (0.8, 5, 5)):
        normals = patch_normals if points is patch else None
        colour = INPUT_GREY if points is patch else (OURS_BLUE if points is ours else "#7a4bb0")
        draw_points(ax, points - [0.5, 0.5, 0], frame, colour, size=size, normals=normals, depth_shade=0.35)
        ax.set_xlim(-0.56, 0.56)
        ax.set_ylim(-0.36, 0.36)
    axes[0][0].set_title(f"(a) input: {n:,} points, density growing\n1:10 from left to right", fontsize=10)
    axes[0][1].set_title(f"(b) ours, --percent 10: {len(ours):,} points,\nevenly spread", fontsize=10)
    axes[0][2].set_title(f"(c) a random subset of {len(random_patch):,} points\n(for contrast)", fontsize=10)
    globe = view_frame(-85, 25)
    for ax, points, colour, size in zip(axes[1], (radar, radar_ours, radar_random),
                                        ("#555555", OURS_BLUE, "#7a4bb0"), (0.5, 3, 3)):
        unit = points / np.linalg.norm(points, axis=1)[:, None]
        draw_points(ax, points, globe, colour, size=size, normals=unit, cull=True, shade=0.5)
        t = np.linspace(0, 2 * np.pi, 400)
        ax.plot(100 * np.cos(t), 100 * np.sin(t), color="#bbbbbb", linewidth=0.7, zorder=0)  # the globe's outline
        ax.set_xlim(-104, 104)
        ax.set_ylim(-104, 104)
    axes[1][0].set_title(f"(d) CGAL's radar scan: {len(radar):,} points on a\nglobe, dense where the stations are", fontsize=10)
    axes[1][1].set_title(f"(e) ours, --percent 10: {len(radar_ours):,} points", fontsize=10)
    axes[1][2].set_title(f"(f) a random subset of {len(radar_random):,} points", fontsize=10)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.93, wspace=0.03, hspace=0.15)
    save_figure(ctx, fig, "non_uniform")


def surface_variation(points, k=16, block=512):
    """Per point, l0 / (l0 + l1 + l2) of the covariance of its k nearest neighbours and itself
    (Pauly et al. 2002, unweighted): an estimate independent of the tool's, for the captions."""
    p2 = np.einsum("ij,ij->i", points, points)
    result = np.empty(len(points))
    for start in range(0, len(points), block):
        q = points[start:start + block]
        d2 = np.einsum("ij,ij->i", q, q)[:, None] + p2[None, :] - 2.0 * q @ points.T
        nearest = np.argpartition(d2, k, axis=1)[:, :k + 1]
        local = points[nearest] - points[nearest].mean(axis=1)[:, None, :]
        eigen = np.linalg.eigvalsh(np.einsum("nki,nkj->nij", local, local))
        result[start:start + block] = eigen[:, 0] / np.maximum(eigen.sum(axis=1), 1e-300)
    return result


@figure
def curvature(ctx):
    """CGAL's bunny (its mesh's vertices) simplified to 2 %, uniformly and curvature-sensitively
    (--curvature 3), as the paper's figure 8; every point coloured by the input's surface variation."""
    inp = ctx.data_file("meshes/bunny00.off")
    with open(inp) as f:
        f.readline()
        n = int(f.readline().split()[0])
        bunny = np.loadtxt(itertools.islice((line for line in f if line.strip()), n))[:, :3]  # blank lines skipped
    variation = surface_variation(bunny)
    scale = np.quantile(variation, 0.95)
    colour = lambda v: plt.get_cmap("viridis")(np.clip(np.sqrt(v / scale), 0, 1))
    runs = {}
    for label, options in (("uniform", []), ("curvature", ["--curvature", "3"])):
        out = ctx.work_file(f"bunny_{label}.ply")
        run_tool(ctx, inp, out, "--percent", "2", *options, report=label == "uniform")
        xyz, _ = read_points(out)
        index = np.array([np.argmin(np.linalg.norm(bunny - x, axis=1)) for x in xyz])  # samples are input points
        spacing = nearest_distances(xyz, xyz, exclude_self=True)
        bent = variation[index] >= np.quantile(variation, 0.9)
        flat = variation[index] <= np.quantile(variation, 0.5)
        runs[label] = (xyz, variation[index])
        print(f"    {label}: {len(bunny)} -> {len(xyz)} points; {int(bent.sum())} samples where the input's surface "
              f"variation (16 neighbours) is in its top 10 %, {int(flat.sum())} in its lower half; mean distance to "
              f"the nearest other sample there: {spacing[bent].mean():.5f} and {spacing[flat].mean():.5f} "
              f"(ratio {spacing[flat].mean() / spacing[bent].mean():.2f})")
    # The bunny stands on its y axis: seen from the side, y up.
    frame, up = view_frame(90, 10), [0, 2, 1]
    fig, axes = new_figure(1, 3, 1200, 430)
    a = axes[0]
    order = np.argsort(variation)
    draw_points(a[0], bunny[order][:, up], frame, colour(variation[order]), size=0.5, depth_shade=0.4)
    a[0].set_title(f"(a) input: {len(bunny):,} points, coloured by their\nsurface variation (yellow: bends most)",
                   fontsize=10)
    for ax, label, title in ((a[1], "uniform", "(b) --percent 2: {} points, uniform"),
                             (a[2], "curvature", "(c) --percent 2 --curvature 3: {} points,\ncrowded where it bends")):
        xyz, v = runs[label]
        draw_points(ax, xyz[:, up], frame, colour(v), size=7, depth_shade=0.5, edgecolor="#333333", linewidth=0.2)
        ax.set_title(title.format(len(xyz)), fontsize=10)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.86, wspace=0.03)
    save_figure(ctx, fig, "curvature")


def read_off_vertices(path):
    """The vertices of an OFF file (blank lines skipped)."""
    with open(path) as f:
        f.readline()
        lines = (line for line in f if line.strip())
        n = int(next(lines).split()[0])
        return np.loadtxt(itertools.islice(lines, n))[:, :3]


@figure
def levels_of_detail(ctx):
    """Levels of detail of CGAL's armadillo (its mesh's vertices) from one run of --levels
    0.25,0.5,1,5, as the paper's figure 10: each level a prefix of the next."""
    inp = ctx.data_file("meshes/armadillo.off")
    armadillo = read_off_vertices(inp)
    out = ctx.work_file("armadillo_lod.ply")
    percents = ["0.25", "0.5", "1", "5"]
    report = run_tool(ctx, inp, out, "--levels", ",".join(percents))
    levels = [read_points(ctx.work_file(f"armadillo_lod_level_{p}.ply"))[0] for p in percents]
    for p, xyz, level in zip(percents, levels, report["levels"]):
        print(f"    level {p} %: {len(xyz)} points, coverage radius {level['rho']:.4g}, separation "
              f"{level['separation']:.4g}, check {'holds' if level['ok'] else 'FAILS: ' + level['failed_clauses']}")
    for coarse, fine in zip(levels, levels[1:]):
        assert np.array_equal(coarse, fine[:len(coarse)]), "a level is not a prefix of the next"
    frame, up = view_frame(90, 5), [0, 2, 1]  # it stands on its y axis: seen from the front, y up
    fig, axes = new_figure(1, 5, 1500, 430)
    a = axes[0]
    draw_points(a[0], armadillo[:, up], frame, "#6d6d6d", size=0.3, depth_shade=0.5)
    a[0].set_title(f"input: {len(armadillo):,} points", fontsize=10)
    for ax, p, xyz, level in zip(a[1:], percents, levels, report["levels"]):
        draw_points(ax, xyz[:, up], frame, OURS_BLUE, size=max(4.0, 2600.0 / len(xyz)), depth_shade=0.5)
        check = "" if level["ok"] else f" (check fails: {level['failed_clauses']})"
        ax.set_title(f"{p} %: {len(xyz):,} points\nrho {level['rho']:.3g}{check}", fontsize=10)
    for ax in a:
        ax.set_xlim(*a[0].get_xlim())
        ax.set_ylim(*a[0].get_ylim())
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.86, wspace=0.03)
    save_figure(ctx, fig, "levels_of_detail")


@figure
def insertion_radius(ctx):
    """The insertion radius of every sample against its rank, for CGAL's building scan and the
    armadillo's vertices at 10 %: it falls as the square root of the count on a surface (every
    prefix covers the surface with k discs of radius r_k)."""
    fig, ax = plt.subplots(figsize=(7.0, 4.6), dpi=100)
    for name, inp, colour in (("building scan, 100,000 points", ctx.data_file("building.ply"), OURS_BLUE),
                              ("armadillo vertices, 26,002 points", ctx.data_file("meshes/armadillo.off"), HOLE_RED)):
        out = ctx.work_file(f"radius_{os.path.splitext(os.path.basename(inp))[0]}.ply")
        report = run_tool(ctx, inp, out, "--percent", "10")
        _, props = read_points(out)
        radius = props["insertion_radius"]
        k = np.arange(1, len(radius) + 1)
        finite = np.isfinite(radius)
        scale = radius[finite][len(radius) // 2] * np.sqrt(k[finite][len(radius) // 2])
        ax.loglog(k[finite], radius[finite] / scale, color=colour, linewidth=1.2, label=name)
        increases = int(np.sum(np.diff(radius[finite]) > 0))
        print(f"    {name}: {len(radius)} samples, {int((~finite).sum())} of infinite radius (the first of each "
              f"part), radius {radius[finite][0]:.4g} at the 2nd to {radius[-1]:.4g} at the last (rho "
              f"{report['density']['rho']:.4g}); {increases} increases; r_k sqrt(k) from "
              f"{(radius[finite] * np.sqrt(k[finite]))[10:].min() / scale:.3f} to "
              f"{(radius[finite] * np.sqrt(k[finite]))[10:].max() / scale:.3f} times its value at the middle rank")
    kk = np.array([2.0, 10000.0])
    ax.loglog(kk, 1 / np.sqrt(kk), "--", color="#444444", linewidth=0.9, label="k^(-1/2)")
    ax.set_xlabel("sample rank k (progressive order)")
    ax.set_ylabel("r_k / (r_m sqrt(m)), m the middle rank")
    ax.set_title("--percent 10: insertion radius r_k of the k-th sample", fontsize=10)
    ax.legend(fontsize=9)
    fig.tight_layout()
    save_figure(ctx, fig, "insertion_radius")


METHODS = (("ours", "ours", OURS_BLUE), ("grid", "grid_simplify_point_set", "#2e8b3a"),
           ("hierarchy", "hierarchy_simplify_point_set", "#c0392b"))


def in_box(xyz, frame, centre, half_size, depth_range):
    """The points within half_size = (du, dv) of centre = (u, v) on the screen of the camera frame
    (see view_frame) and at a depth towards the viewer within depth_range: a close-up box that
    keeps one layer of the surface."""
    right, up, towards = frame
    depth = xyz @ towards
    return ((np.abs(xyz @ right - centre[0]) < half_size[0]) & (np.abs(xyz @ up - centre[1]) < half_size[1])
            & (depth > depth_range[0]) & (depth < depth_range[1]))


@figure
def comparison(ctx):
    """CGAL's building scan (100k -> 10k) and the armadillo sampled to 1M points (-> 10k) simplified
    by ours and by CGAL's grid and hierarchy simplifications tuned to the same size, from one run of
    benchmark_simplification; under each view a close-up of the points in the grey box; each
    panel's evenness (Euclidean minimum separation over coverage radius of the input) computed here."""
    # case, label, camera, coordinate order (the armadillo stands on its y axis), and the close-up:
    # its camera, centre and half-size on its screen, depth range (towards its viewer)
    cases = (("building-10k", "building scan", view_frame(135, 30), [0, 1, 2],
              (view_frame(180, 0), (5.0, 1.0), (6.6, 3.3), (6.0, 9.0))),  # the portico's ground floor, x < -6
             ("armadillo1m-10k", "armadillo, 1M samples", view_frame(90, 5), [0, 2, 1],
              (view_frame(90, 5), (0.0, 20.0), (22.0, 11.0), (18.0, 60.0))))  # the front of its belly
    rows = run_benchmark(ctx, "comparison", "--cases", "building,armadillo1m", "--skip-bruteforce",
                         "--write-outputs", ctx.work)
    fig, axes = new_figure(4, 3, 1500, 1700, height_ratios=[1.0, 0.55, 1.15, 0.55])
    for a, close, (case, label, frame, axis_order, (close_frame, centre, half, depths)) in zip(
            axes[0::2], axes[1::2], cases):
        inp, _ = read_points(ctx.work_file(f"{case}_input.ply"))
        box = inp[:, axis_order][in_box(inp[:, axis_order], close_frame, centre, half, depths)]
        outline = np.column_stack([box @ frame[0], box @ frame[1]])  # the close-up's box on the main view
        print(f"  {case}: {label}, {len(inp):,} points ({len(box):,} in the close-up's box); Euclidean minimum "
              f"separation, coverage radius of the input, their ratio (1: perfectly even), the call's time "
              f"(one run, the benchmark's):")
        for ax, ax_close, (slug, name, colour) in zip(a, close, METHODS):
            out, _ = read_points(ctx.work_file(f"{case}_{slug}.ply"))
            row = next(r for r in rows if r["case"] == case and r["method"] == slug)
            assert row["output"] == len(out), f"{case}_{slug}.ply: {len(out)} points, the benchmark says {row['output']}"
            separation, coverage = evenness(out, inp)
            view = out[:, axis_order]
            inside = in_box(view, close_frame, centre, half, depths)
            print(f"    {slug}: {len(out):,} points ({int(inside.sum())} in the close-up), separation {separation:.4g}, "
                  f"coverage {coverage:.4g} (ratio {separation / coverage:.3f}), {row['seconds']:.3f} s "
                  f"(other processes: {row['other_cores']:.2f} cores)")
            draw_points(ax, view, frame, colour, size=1.2, depth_shade=0.55)
            ax.set_title(f"{label}: {name}\n{len(out):,} points, separation / coverage {separation / coverage:.3f}",
                         fontsize=10)
            lo, hi = outline.min(axis=0), outline.max(axis=0)
            ax.add_patch(matplotlib.patches.Rectangle(lo, *(hi - lo), fill=False, edgecolor="#555555",
                                                      linewidth=0.9, zorder=5))
            draw_points(ax_close, view[inside], close_frame, colour, size=10, edgecolor="#222222", linewidth=0.3)
            ax_close.set_xlim(centre[0] - half[0], centre[0] + half[0])
            ax_close.set_ylim(centre[1] - half[1], centre[1] + half[1])
            ax_close.set_title(f"close-up of the grey box: {int(inside.sum())} points", fontsize=9)
            for side in ax_close.spines.values():
                side.set_visible(True)
                side.set_color("#555555")
        for ax in a[1:]:  # the same view in every panel of a row
            ax.set_xlim(*a[0].get_xlim())
            ax.set_ylim(*a[0].get_ylim())
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.96, wspace=0.04, hspace=0.16)
    save_figure(ctx, fig, "comparison")


@figure
def scaling(ctx):
    """Time against output size for a fixed input and against input size at 1 % kept, as the
    paper's figure 7: ours, grid and hierarchy on samplings of the armadillo, from one run of
    benchmark_simplification (one run per point)."""
    fixed, outputs, inputs = 200000, [500, 1000, 2000, 5000, 10000, 20000], [25000, 50000, 100000, 200000, 400000, 800000]
    rows = run_benchmark(ctx, "scaling", "--cases", "none", "--time-vs-output",
                         f"{fixed}:{','.join(map(str, outputs))}", "--time-vs-input", ",".join(map(str, inputs)))
    with open(ctx.work_file("scaling.txt")) as f:  # "ours with Parallel_tag (TBB 2021.8, 2 threads)"
        build_line = next(line for line in f if line.startswith("build:"))
    ours_tag = build_line.split("ours with ")[1].split(";")[0].strip().replace(" (", ", ").replace(")", "")
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.4), dpi=100)
    for ax, sweep, x_key, xlabel, title in (
            (axes[0], "vs-output", "output", "output size (points)",
             f"(a) armadillo sampled to {fixed:,} points, to M points"),
            (axes[1], "vs-input", "input", "input size N (points)", "(b) armadillo sampled to N points, to 1 % of N")):
        print(f"  {sweep}: seconds per call (one run each; other processes' cores in brackets):")
        for slug, name, colour in METHODS:
            points = sorted((r for r in rows if r["case"] == sweep and r["method"] == slug), key=lambda r: r[x_key])
            x, t = [r[x_key] for r in points], [r["seconds"] for r in points]
            threads = f" ({ours_tag})" if slug == "ours" else " (1 thread)"
            ax.loglog(x, t, "o-", color=colour, linewidth=1.3, markersize=4, label=name + threads)
            print(f"    {slug}: " + ", ".join(f"{r['input']:,} -> {r['output']:,}: {r['seconds']:.3f} "
                                              f"({r['other_cores']:.2f})" for r in points))
        ax.set_xlabel(xlabel)
        ax.set_ylabel("time of the call (s)")
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="both", color="#e4e4e4", linewidth=0.6)
    loads = [r["other_cores"] for r in rows if r["seconds"] >= 0.2]
    print(f"  other processes used {min(loads):.2f} to {max(loads):.2f} cores during the calls of 0.2 s or more")
    fig.suptitle(f"one run per point on a shared 2-core machine (other processes: {min(loads):.1f} to "
                 f"{max(loads):.1f} cores during the calls of 0.2 s or more)", fontsize=9, y=0.995)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=3, fontsize=9, frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 0.97))
    save_figure(ctx, fig, "scaling")


# ---------------------------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="build directory (default: build/)")
    parser.add_argument("--out", default=os.path.join(ROOT, "doc", "Intrinsic_simplification", "fig"),
                        help="where the PNGs go (default: doc/Intrinsic_simplification/fig/)")
    parser.add_argument("figures", nargs="*", help=f"figures to make (default: all): {', '.join(FIGURES)}")
    args = parser.parse_args()
    unknown = [f for f in args.figures if f not in FIGURES]
    if unknown:
        parser.error(f"unknown figure {', '.join(unknown)}; known: {', '.join(FIGURES)}")
    ctx = Context(os.path.abspath(args.build), os.path.abspath(args.out),
                  os.path.join(os.path.abspath(args.build), "figures"))
    if not os.access(ctx.tool, os.X_OK):
        sys.exit(f"missing {ctx.tool}: build it (bash scripts/make_figures.sh does)")
    os.makedirs(ctx.out, exist_ok=True)
    os.makedirs(ctx.work, exist_ok=True)
    for name in args.figures or FIGURES:
        print(f"{name}:")
        FIGURES[name](ctx)


if __name__ == "__main__":
    main()

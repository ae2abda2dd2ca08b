#!/usr/bin/env python3
"""explain_figures.py FIGURES.json DIR: draw the pictures of `linespace explain`.

The C++ side (app/explain/step_*.cpp) reads every number from the buffers and
writes them to FIGURES.json, one entry per picture; this script only draws
them (matplotlib), one function per picture, and computes nothing of the line
space itself.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402
from PIL import Image  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection  # noqa: E402

KIND_COLOURS = {0: "#bbbbbb", 1: "#9a9a9a", 2: "#3b7dd8", 3: "#e0241b"}  # empty, voxel list, line space, subject
SELECTION_COLOURS = {"empty": "#cccccc", "voxel list": "#9a9a9a", "shaft": "#3b7dd8", "fallback": "#f28e2b"}


def save(fig, folder, name):
    """The figure as a PNG of at most 256 colours (a third of the bytes, the same look for these drawings)."""
    fig.canvas.draw()
    image = Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[:, :, :3])
    image.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
        os.path.join(folder, name), optimize=True)
    plt.close(fig)


def scene(f, folder):
    """Step 1: the frame with the non-empty voxels' edges and the subject pixel."""
    image = mpimg.imread(os.path.join(folder, f["render"]))
    w, h = f["width"], f["height"]
    fig, ax = plt.subplots(figsize=(6.4, 6.4 * h / w + 0.3))
    ax.imshow(image, extent=(0, w, h, 0))
    for kind, width, alpha in ((1, 0.5, 0.45), (2, 0.6, 0.6), (3, 1.8, 1.0)):
        segments = [((e[0], e[1]), (e[2], e[3])) for e in f["edges"] if e[4] == kind]
        if segments:
            ax.add_collection(LineCollection(segments, colors=KIND_COLOURS[kind], linewidths=width, alpha=alpha))
    px, py = f["pixel"]
    ax.plot([px + 0.5], [py + 0.5], marker="o", markerfacecolor="none", markeredgecolor="yellow", markersize=14,
            markeredgewidth=1.5)
    ax.set_xlim(0, w)
    ax.set_ylim(h, 0)
    ax.set_axis_off()
    ax.set_title("non-empty voxels: blue with a line space, grey voxel list, red the subject", fontsize=9)
    fig.tight_layout()
    save(fig, folder, f["file"])


def slice_heat_map(f, folder):
    """Step 1: candidates per voxel in the subject's z slice."""
    counts = np.array(f["counts"], dtype=float)
    kind = np.array(f["kind"])
    ny, nx = counts.shape
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    shown = np.ma.masked_where(kind == 0, counts)
    im = ax.imshow(shown, origin="lower", cmap="viridis", interpolation="nearest")
    fig.colorbar(im, ax=ax, label="candidates (voxelCandList entries)")
    if nx <= 16 and ny <= 16:
        for y in range(ny):
            for x in range(nx):
                if kind[y, x]:
                    ax.text(x, y, "%d" % counts[y, x], ha="center", va="center", fontsize=8,
                            color="white" if counts[y, x] < counts.max() * 0.6 else "black")
    for y in range(ny):  # voxels keeping their list: hatched
        for x in range(nx):
            if kind[y, x] == 1:
                ax.add_patch(Rectangle((x - 0.5, y - 0.5), 1, 1, fill=False, hatch="//", edgecolor="white", lw=0))
    sx, sy = f["subject"]
    ax.add_patch(Rectangle((sx - 0.5, sy - 0.5), 1, 1, fill=False, edgecolor="red", lw=2.5))
    ax.set_xlabel("voxel " + f["u"])
    ax.set_ylabel("voxel " + f["v"])
    ax.set_title("slice %s = %d (white: empty; hatched: fewer than %d candidates, voxel list; red: subject)"
                 % (f["axis"], f["at"], f["min_candidates"]), fontsize=8)
    fig.tight_layout()
    save(fig, folder, f["file"])


def finish_diagram(fig, ax, folder, name, title, xlim, ylim):
    """A flat diagram without axes: its extent and title, saved."""
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_axis_off()
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    save(fig, folder, name)


def boxes(ax, y, cells, height=0.8, colours=None, fontsize=8):
    """A row of labelled boxes at height y: cells = [(x, width, text, colour)]."""
    for x, width, text, colour in cells:
        ax.add_patch(Rectangle((x, y), width, height, facecolor=colour, edgecolor="black", lw=0.8))
        ax.text(x + width / 2, y + height / 2, text, ha="center", va="center", fontsize=fontsize)


def grid_buffers(f, folder):
    """Step 2: offset_VoxelCandList of the neighbours, arrows into voxelCandList (thesis Fig. 8)."""
    voxels, entries = f["voxels"], f["list"]
    first = entries[0][0] if entries else 0
    n = max(len(entries), 1)
    scale = len(voxels) * 2.0 / n  # the width of one voxelCandList entry: the list spans the voxels' boxes
    fig, ax = plt.subplots(figsize=(10, 3.4))
    palette = ["#cfe2f3", "#fde9c9", "#d9ead3", "#ead1dc", "#fff2cc"]
    colour_of = {}
    for k, v in enumerate(voxels):
        colour_of[v["id"]] = "#f4b6b6" if v["subject"] else palette[k % len(palette)]
        boxes(ax, 2.2, [(k * 2.0, 1.8, "v %d\ncount %d\noffset %d" % (v["id"], v["count"], v["offset"]), colour_of[v["id"]])])
        if v["count"] and v["offset"] - first < n:
            ax.annotate("", xy=((v["offset"] - first) * scale + 0.05, 1.05), xytext=(k * 2.0 + 0.9, 2.2),
                        arrowprops=dict(arrowstyle="->", color="black", lw=0.8))
    cells = []
    for at, tri in entries:
        owner = next((v["id"] for v in voxels if v["offset"] <= at < v["offset"] + v["count"]), None)
        cells.append(((at - first) * scale, scale, str(tri) if scale > 0.25 else "", colour_of.get(owner, "white")))
    boxes(ax, 0.25, cells, fontsize=7 if scale > 0.4 else 5)
    # The index of each slice's first entry (too narrow boxes carry no triangle ids: the table lists them).
    for at in sorted({v["offset"] for v in voxels} | {f["end"]}):
        if first <= at <= first + n:
            ax.text((at - first) * scale, 0.12, str(at), ha="center", va="top", fontsize=7)
    ax.text(-0.2, 2.6, "offset_VoxelCandList", ha="right", va="center", fontsize=9)
    ax.text(-0.2, 0.65, "voxelCandList", ha="right", va="center", fontsize=9)
    finish_diagram(fig, ax, folder, f["file"],
                   "each voxel's offset is the sum of the counts before it; its candidates follow from there",
                   (-3.2, len(voxels) * 2.0 + 0.2), (0, 3.4))


def patches(f, folder):
    """Step 3: the 6 faces unfolded (a cross), each N x N patches with their ids."""
    n = f["n"]
    # Where each face sits in the cross, in face-size units; each drawn in its own (u, v) axes.
    place = {0: (0, 1), 1: (2, 1), 2: (1, 0), 3: (1, 2), 4: (1, 1), 5: (3, 1)}
    fig, ax = plt.subplots(figsize=(8.8, 6.8))
    size = float(n)
    step = size + 0.25 + 0.12 * n  # a face and the gap that holds its label
    for face in f["faces"]:
        fx, fy = place[face["face"]]
        fx, fy = fx * step / size, fy * step / size
        for j, row in enumerate(face["ids"]):
            for i, pid in enumerate(row):
                colour = "#9fd89f" if pid == f["pa"] else ("#f7b36b" if pid == f["pb"] else "#f4f4f4")
                x, y = fx * size + i, fy * size + j
                ax.add_patch(Rectangle((x, y), 1, 1, facecolor=colour, edgecolor="#888888", lw=0.5))
                ax.text(x + 0.5, y + 0.5, str(pid), ha="center", va="center", fontsize=max(4, 10 - n))
        ax.add_patch(Rectangle((fx * size, fy * size), size, size, fill=False, edgecolor="black", lw=1.5))
        ax.text(fx * size + size / 2, fy * size + size + 0.15, "face %d: %s %s  (i along %s, j along %s)"
                % (face["face"], face["axis"], "high" if face["side"] else "low", face["u"], face["v"]),
                ha="center", va="bottom", fontsize=7)
    ax.set_aspect("equal")
    finish_diagram(fig, ax, folder, f["file"],
                   "patch ids f N^2 + j N + i (i to the right, j up); green: patch a, orange: patch b",
                   (-0.2, 4 * step), (-0.2, 3 * step + 0.2))


def matrix(f, folder):
    """Step 4: the 6N^2 x 6N^2 shaft occupancy matrix."""
    n = f["n"]
    m = np.array(f["matrix"], dtype=float)
    size = m.shape[0]
    nn = n * n
    fig, ax = plt.subplots(figsize=(7.4, 6.4))
    shown = np.ma.masked_where(m < 0, m)
    cmap = matplotlib.colormaps["magma_r"].copy()
    cmap.set_bad("#dddddd")
    im = ax.imshow(shown, cmap=cmap, interpolation="nearest", extent=(0, size, size, 0))
    fig.colorbar(im, ax=ax, label="candidates of the shaft (p, q)")
    for face in range(6):  # same-face blocks: no shafts
        ax.add_patch(Rectangle((face * nn, face * nn), nn, nn, fill=False, hatch="xx", edgecolor="#777777", lw=0))
    for k in range(7):
        ax.axhline(k * nn, color="#444444", lw=0.6)
        ax.axvline(k * nn, color="#444444", lw=0.6)
    # The stored half: the blocks right of the diagonal (face a < face b).
    stair = [(nn, 0)]
    for face in range(1, 6):
        stair += [(face * nn, face * nn), ((face + 1) * nn, face * nn)]
    stair += [(size, 0), (nn, 0)]
    xs, ys = zip(*[(x, y) for x, y in stair])
    ax.plot(xs, ys, color="#1f77b4", lw=2.2)
    pa, pb = f["subject"]
    ax.add_patch(Rectangle((pb, pa), 1, 1, fill=False, edgecolor="#00c000", lw=2))
    ax.add_patch(Rectangle((pa, pb), 1, 1, fill=False, edgecolor="#00c000", lw=1, ls=":"))
    ticks = [k * nn + nn / 2 for k in range(6)]
    ax.set_xticks(ticks, ["face %d" % k for k in range(6)], fontsize=8)
    ax.set_yticks(ticks, ["face %d" % k for k in range(6)], fontsize=8)
    ax.set_xlabel("patch q")
    ax.set_ylabel("patch p")
    ax.set_title("blue outline: the stored half (15 N^4 shafts); hatched: same face; green: the subject shaft",
                 fontsize=8)
    fig.tight_layout()
    save(fig, folder, f["file"])


def voxel_edges(units, origin=(0, 0, 0)):
    o = np.array(origin, dtype=float)
    corners = [o + units * np.array([x, y, z]) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    edges = []
    for a in range(8):
        for b in range(a + 1, 8):
            if np.sum(np.abs(corners[a] - corners[b]) > 0) == 1:
                edges.append((corners[a], corners[b]))
    return edges


def clamped_edges(edges, low, high):
    """The parts of axis-aligned edges inside the box [low, high]."""
    out = []
    for a, b in edges:
        axis = int(np.argmax(np.abs(b - a)))
        others = [k for k in range(3) if k != axis]
        if all(low[k] - 1e-9 <= a[k] <= high[k] + 1e-9 for k in others):
            p, q = a.copy(), b.copy()
            p[axis] = max(min(a[axis], b[axis]), low[axis])
            q[axis] = min(max(a[axis], b[axis]), high[axis])
            if p[axis] < q[axis]:
                out.append((p, q))
    return out


def draw_shaft(ax, shaft, with_rays=False):
    """The shaft's patches and corner lines, zoomed to the shaft's bounding box (the voxel's edges within it)."""
    units = shaft["units"]
    c = np.array(shaft["corners"], dtype=float)
    pad = 0.04 * units
    low, high = np.maximum(c.min(axis=0) - pad, 0), np.minimum(c.max(axis=0) + pad, units)
    ax.add_collection3d(Line3DCollection(clamped_edges(voxel_edges(units), low, high), colors="black", linewidths=1.0))
    ax.add_collection3d(Poly3DCollection([c[:4]], facecolors="#7fd17f", edgecolors="#1a7f1a", alpha=0.35))
    ax.add_collection3d(Poly3DCollection([c[4:]], facecolors="#f7b36b", edgecolors="#b05f00", alpha=0.35))
    ax.add_collection3d(Line3DCollection([(c[k], c[4 + k]) for k in range(4)], colors="#555555", linewidths=0.8,
                                         linestyles="dashed"))
    if with_rays:
        for r, (front, back) in enumerate(shaft["rays"]):
            ax.plot(*zip(front, back), color="#d62728" if r == 0 else "#9467bd", lw=2 if r == 0 else 1.2)
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_zlim(low[2], high[2])
    extent = high - low
    # The shaft's proportions, a thin one widened; zoomed out so that the axis labels fit.
    ax.set_box_aspect(tuple(np.maximum(extent, 0.4 * extent.max())), zoom=0.85)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.tick_params(labelsize=6)


def candidate_colour(k):
    """The colour of a shaft's candidate k in the pictures of steps 5 and 6."""
    return matplotlib.colormaps["tab20"](k % 20)


def draw_candidates(ax, candidates):
    """Each candidate's part inside the shaft, in its own colour; the legend names its triangle."""
    handles = []
    for k, c in enumerate(candidates):
        colour = candidate_colour(k)
        poly = np.array(c["shaft"], dtype=float)
        if len(poly) >= 3:
            ax.add_collection3d(Poly3DCollection([poly], facecolors=colour, edgecolors="black", linewidths=0.6,
                                                 alpha=0.55))
        else:
            ax.plot(*poly.T, color=colour, lw=3, marker="o")
        handles.append(Rectangle((0, 0), 1, 1, facecolor=colour, alpha=0.7, label="triangle %d" % c["triangle"]))
    if handles:
        ax.legend(handles=handles, fontsize=7, loc="upper left", ncol=2 if len(handles) > 8 else 1)


def shaft_figure(f, folder):
    """Step 5: the shaft in its voxel with each candidate's clipped polygon."""
    fig = plt.figure(figsize=(6.8, 6.4))
    ax = fig.add_subplot(projection="3d")
    draw_shaft(ax, f["shaft"])
    draw_candidates(ax, f["candidates"])
    ax.set_title("the shaft (green: patch a, orange: patch b, dashed: corresponding corners) and the part of\n"
                 "each candidate inside it (coloured); black: the voxel's edges", fontsize=9)
    fig.tight_layout()
    save(fig, folder, f["file"])


def sort_keys(f, folder):
    """Step 6: the five rays, and each sort's order along the shaft."""
    fig = plt.figure(figsize=(11, 6))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    draw_shaft(ax, f["shaft"], with_rays=True)
    draw_candidates(ax, f["candidates"])
    ax.set_title("centre ray (red) and corner rays (purple)", fontsize=9)
    bx = fig.add_subplot(1, 2, 2)
    rows = f["methods"]
    index_of = {c["triangle"]: k for k, c in enumerate(f["candidates"])}
    longest = max([len(m["entries"]) for m in rows] + [1])
    for r, method in enumerate(rows):
        y = len(rows) - 1 - r
        # The list in order, nearest first: a box per entry with its triangle id, its key below.
        for rank, (tri, key) in enumerate(method["entries"]):
            bx.add_patch(Rectangle((rank, y), 0.92, 0.55, facecolor=candidate_colour(index_of.get(tri, 0)),
                                   edgecolor="black", lw=0.5))
            vertical = longest > 8
            bx.text(rank + 0.46, y + 0.275, str(tri), ha="center", va="center", fontsize=6,
                    rotation=90 if vertical else 0)
            bx.text(rank + 0.46, y - 0.05, "%.0f" % key, ha="center", va="top", fontsize=6,
                    rotation=90 if vertical else 0)
    if not any(m["entries"] for m in rows):
        bx.text(0.5, len(rows) / 2, "the shaft holds no candidates", ha="left", va="center", fontsize=10)
        longest = 4
    bx.set_yticks([y + 0.275 for y in range(len(rows))],
                  ["%s%s" % (m["sort"], "\n(back list)" if m["back"] else "") for m in reversed(rows)], fontsize=8)
    bx.set_xlim(-0.2, longest + 0.2)
    bx.set_ylim(-0.6, len(rows))
    bx.set_xticks([])
    bx.set_xlabel("position in the list (nearest first); under each entry its key in lattice units,\n"
                  "the distance from patch a (back list: from patch b)", fontsize=8)
    for side in ("top", "right", "bottom"):
        bx.spines[side].set_visible(False)
    bx.set_title("each sort's list of the shaft (triangle ids; colours as on the left)", fontsize=9)
    fig.tight_layout()
    save(fig, folder, f["file"])


def ray(f, folder):
    """Step 7: the voxels the ray visits from the first non-empty one on, coloured by what they select."""
    units = f["units"]
    fig = plt.figure(figsize=(7.2, 6.4))
    ax = fig.add_subplot(projection="3d")
    visits = f["visits"][f["skipped"]:]
    held = [v for v in visits if v["selection"] != "empty" or v["subject"]] or visits
    lo = np.array([v["cell"] for v in held], dtype=float) * units if held else np.zeros((1, 3))
    for v in visits:
        origin = np.array(v["cell"], dtype=float) * units
        if v["selection"] == "empty" and not v["subject"]:  # skipped: only a dot at its centre
            ax.scatter(*(origin + units / 2), color=SELECTION_COLOURS["empty"], s=8, depthshade=False)
            continue
        colour = "#e0241b" if v["subject"] else SELECTION_COLOURS[v["selection"]]
        ax.add_collection3d(Line3DCollection(voxel_edges(units, origin), colors=colour,
                                             linewidths=2.0 if v["subject"] else 1.0))
    a, b = np.array(f["from"]), np.array(f["to"])
    ax.plot(*zip(a, b), color="black", lw=2)
    if f["hit"]:
        ax.scatter(*b, color="gold", edgecolors="black", s=80, depthshade=False)
    low, high = lo.min(axis=0), lo.max(axis=0) + units
    centre, half = (low + high) / 2, (high - low).max() / 2
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1), zoom=0.85)
    ax.tick_params(labelsize=6)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    handles = [plt.Line2D([], [], color=c, label=s, marker="o" if s == "empty" else None, lw=0 if s == "empty" else 1.5)
               for s, c in SELECTION_COLOURS.items()]
    handles.append(plt.Line2D([], [], color="#e0241b", lw=2, label="subject voxel"))
    ax.legend(handles=handles, fontsize=7, loc="upper left")
    ax.set_title("the ray (black) from the first voxel with candidates (after %d empty ones), the voxels it\n"
                 "visits by what they select (empty ones: dots), the hit (gold)" % f["skipped"], fontsize=9)
    fig.tight_layout()
    save(fig, folder, f["file"])


def column(ax, title, rows):
    """A column of labelled boxes, top down: rows = [(text, colour)]; long lists end in a row of dots."""
    ax.text(0, len(rows) + 0.4, title, fontsize=10, weight="bold")
    for k, (text, colour) in enumerate(rows):
        y = len(rows) - 1 - k
        if colour is None:
            ax.text(0.2, y + 0.4, text, fontsize=8, va="center")
            continue
        ax.add_patch(Rectangle((0, y), 10, 0.8, facecolor=colour, edgecolor="black", lw=0.6))
        ax.text(0.2, y + 0.4, text, fontsize=8, va="center", family="monospace")
    ax.set_xlim(-0.2, 10.2)
    ax.set_ylim(-1.6, len(rows) + 1)  # room below for a legend
    ax.set_axis_off()


def shown(entries, limit=10):
    """At most `limit` of a list's rows, and a note of how many more the table lists."""
    if len(entries) <= limit:
        return entries
    return entries[:limit] + [("... %d more in the table" % (len(entries) - limit), None)]


def buffers(f, folder):
    """Step 8: the voxel's line space in the thesis layout beside the compact layout."""
    t, c = f["thesis"], f["compact"]
    thesis_rows = [("offset_LS[v]        = %d" % t["offset_LS"], "#cfe2f3")]
    for shaft, value in t["lineSpaces"]:
        thesis_rows.append(("lineSpaces[%d]  = %d   shaft %d" % (t["offset_LS"] + shaft, value, shaft),
                            "#f4b6b6" if shaft == f["shaft"] else "#fde9c9"))
    thesis_rows.append(("offset_LSCandList[v], [v+1] = %d, %d" % tuple(t["offset_LSCandList"]), "#d9ead3"))
    thesis_rows += shown([("lsCandList[%d] = %d" % (t["begin"] + k, tri), "#f4b6b6")
                          for k, tri in enumerate(t["lsCandList"])])
    part_colour = {"header": "#cfe2f3", "list ids": "#fde9c9", "list starts": "#d9ead3", "entries": "#f4b6b6"}
    fields = [field for field in c["fields"] if field["part"] != "entries"]
    entries = [field for field in c["fields"] if field["part"] == "entries"]
    compact_rows = [("lsCompact[%d] (%d B) = %d  %s" % (e["at"], e["width"], e["value"], e["label"]),
                     part_colour[e["part"]]) for e in fields]
    compact_rows += shown([("lsCompact[%d] (%d B) = %d  -> %s" % (e["at"], e["width"], e["value"], e["label"]),
                            part_colour["entries"]) for e in entries])
    height = max(len(thesis_rows), len(compact_rows)) + 2
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 0.3 * height + 1.0))
    pad = [("", None)] * (height - 2 - len(thesis_rows))
    column(left, "thesis layout (Fig. 9): %d bytes for this voxel" % f["bytes"][0], thesis_rows + pad)
    pad = [("", None)] * (height - 2 - len(compact_rows))
    column(right, "compact layout, record at byte %d: %d bytes" % (c["record"], f["bytes"][1]), compact_rows + pad)
    handles = [Rectangle((0, 0), 1, 1, facecolor=col, edgecolor="black", label=p) for p, col in part_colour.items()]
    right.legend(handles=handles, fontsize=7, loc="lower right", ncol=4)
    fig.tight_layout()
    save(fig, folder, f["file"])


DRAW = {"scene": scene, "slice": slice_heat_map, "grid_buffers": grid_buffers, "patches": patches,
        "matrix": matrix, "shaft": shaft_figure, "sort_keys": sort_keys, "ray": ray, "buffers": buffers}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: explain_figures.py FIGURES.json DIR")
    with open(sys.argv[1]) as f:
        figures = json.load(f)
    for name, data in figures.items():
        DRAW[name](data, sys.argv[2])


if __name__ == "__main__":
    main()

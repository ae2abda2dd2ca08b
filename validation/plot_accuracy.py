#!/usr/bin/env python3
"""Plot error against render time, one point per method, from an accuracy JSON.

usage: plot_accuracy.py accuracy.json out.png
Embree (the truth) and the exact line space are marked; points on the Pareto
front of (render time, wrong-id percentage) are named.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        result = json.load(f)
    rows = result["rows"]
    fig, ax = plt.subplots(figsize=(10, 5.5))
    colors = {"none": "black", "intersection": "tab:blue", "projection": "tab:orange", "mean-projection": "tab:green",
              "depth-bound": "tab:purple"}
    markers = {"closest": "o", "first-candidate": "v", "first-nk": "s", "first-hit": "D", "exact-early-out": "X"}
    for r in rows:
        x, y = r["render_ms"], r["wrong_id_pct"]
        if r["structure"] == "embree":
            ax.scatter([x], [y], marker="*", s=220, color="red", zorder=5, label="Embree (truth)")
        elif r["structure"] == "grid":
            ax.scatter([x], [y], marker="P", s=110, color="gray", zorder=4, label="grid (exact)")
        elif r["sort"] == "none":
            ax.scatter([x], [y], marker="*", s=220, color="black", zorder=5, label="line space, unsorted (exact)")
        else:
            ax.scatter([x], [y], marker=markers[r["trace"]], s=60, color=colors[r["sort"]],
                       facecolors="none" if r["plane"] else colors[r["sort"]], zorder=3)
        if r.get("pareto"):
            ax.annotate(r["name"], (x, y), textcoords="offset points", xytext=(6, 4), fontsize=7)
    for sort, color in colors.items():
        if sort != "none":
            ax.scatter([], [], color=color, marker="o", label=f"sort: {sort}")
    for trace, marker in markers.items():
        ax.scatter([], [], color="gray", marker=marker, label=f"trace: {trace}")
    ax.scatter([], [], facecolors="none", edgecolors="gray", marker="o", label="plane variant (hollow)")
    ax.set_xlabel("render time per frame, ms (median, primary + shadow rays)")
    ax.set_ylabel("pixels with a wrong primitive id, % (vs Embree)")
    ax.set_yscale("symlog", linthresh=0.01)
    # A report's second run of a scene (at the default settings) says so.
    run = " (defaults)" if result.get("run") == "defaults" else ""
    ax.set_title(f"{result['scene']}{run}: error against run time ({result['size'][0]}x{result['size'][1]}, "
                 f"grid {'x'.join(map(str, result['grid']))}, N={result['patches']})")
    # The legend goes to the right of the axes, outside them, so that it covers
    # no point on any scene, wherever the points fall.
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    legend = ax.legend(unique.values(), unique.keys(), fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0),
                       borderaxespad=0.0)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    # Check it: the legend's box and the axes' box do not overlap on the canvas.
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    box, axes_box = legend.get_window_extent(renderer), ax.get_window_extent(renderer)
    if box.x0 < axes_box.x1 and axes_box.x0 < box.x1 and box.y0 < axes_box.y1 and axes_box.y0 < box.y1:
        sys.exit("plot_accuracy.py: the legend overlaps the axes")
    fig.savefig(sys.argv[2], dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Split a perf profile of the reference frame into the steps of the walk.

Input: the text of `perf script --inline -F ip,sym` of a `perf record
--call-graph dwarf` run of a build with debug lines (docs/measurements.md,
"Where the frame time goes"). Each sample is a block of lines, leaf first,
one line per frame, inlined frames included; blocks are separated by blank
lines.

Each sample counts for the first step, from its leaf upwards, whose
functions contain the frame. Vector helpers (portable.h), floorf and fabsf
name no step, so they count for the step that calls them. A sample that
reaches none of the steps counts as "frame loop" (the pixel loop, its
counters, whatever libc or the kernel does for it). Only samples inside a
frame count: their stack holds the frame loop (ls::render_frame) or the
camera rays (primary_rays); the others (the build, loading) are left out and
their number is printed.

Usage: perf script -i perf.data --inline -F ip,sym | validation/profile_split.py [--json out.json]
"""
import argparse
import json
import re
import sys

# The steps, each with the functions (regular expressions on the symbol) that
# belong to it. Order matters only where a frame could match two: it cannot.
STEPS = [
    ("triangle tests", [r"ls_intersect_triangle", r"ls_intersect_plane", r"ls_plane_distance", r"ls_make_shear"]),
    ("shaft lookup", [r"ls_choose_shaft", r"ls_patch_of_point", r"ls_near_patch_border", r"ls_patch_id",
                      r"ls_shaft_id", r"ls_face_pair_index"]),
    ("reading the candidate lists", [r"ls_compact_", r"ls_select_", r"ls_selection_triangle", r"ls_shaft_range",
                                     r"ls_load_narrow", r"ls_candidates_to_test", r"ls_load_vec3f"]),
    ("empty-space jump", [r"ls_dda_jump", r"ls_dda_crossing", r"ls_dda_move_axis"]),
    ("DDA steps", [r"ls_dda_begin", r"ls_dda_next", r"ls_dda_slab", r"ls_dda_face_t", r"ls_dda_voxel",
                   r"ls_walk_next"]),
    ("rest of the walk loop", [r"ls_trace_closest", r"ls_trace_occluded", r"ls_voxel_candidates",
                               r"ls_test_candidate", r"ls_hit_candidate", r"ls_closer", r"ls_walk_done",
                               r"ls_early_out", r"ls_stops_at_first_hit",
                               r"walk_closest_hit", r"walk_occluded", r"Tracer::closest_hit", r"Tracer::occluded"]),
    ("shading", [r"ls_surface_at", r"ls_light_factor", r"ls_shade_color", r"ls_pixel_", r"ls_to_8bit",
                 r"ls_normalize"]),
    ("camera rays", [r"ls_pinhole_ray", r"primary_rays", r"ls_camera_ray"]),
]
COMPILED = [(name, [re.compile(p) for p in pats]) for name, pats in STEPS]
FRAME = re.compile(r"render_frame|primary_rays")


def samples(lines):
    block = []
    for line in lines:
        line = line.strip()
        if not line:
            if block:
                yield block
            block = []
            continue
        parts = line.split(None, 1)
        block.append(parts[1] if len(parts) > 1 else "")
    if block:
        yield block


def attribute(frames):
    for sym in frames:
        for name, pats in COMPILED:
            if any(p.search(sym) for p in pats):
                return name
    return "frame loop"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", help="also write the shares as JSON")
    args = ap.parse_args()
    counts = {name: 0 for name, _ in STEPS}
    counts["frame loop"] = 0
    total = outside = 0
    for frames in samples(sys.stdin):
        if not any(FRAME.search(sym) for sym in frames):
            outside += 1
            continue
        counts[attribute(frames)] += 1
        total += 1
    if total == 0:
        sys.exit("profile_split: no frame samples on stdin (expected `perf script --inline -F ip,sym` output of a frame)")
    print(f"{total} samples in frames ({outside} outside, left out)")
    print("| step | share of the frame |\n|---|---:|")
    for name, n in sorted(counts.items(), key=lambda kv: -kv[1]):
        print(f"| {name} | {100.0 * n / total:.1f}% |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"samples": total, "shares": {k: v / total for k, v in counts.items()}}, f, indent=1)


if __name__ == "__main__":
    main()

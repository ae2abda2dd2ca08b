#!/usr/bin/env python3
"""Write two meshes that no setting of linespace was tuned on (issue 23, section 3).

  terrain.obj  a height field of 224 x 224 samples (99,458 triangles): a sum of
               seeded waves of falling amplitude over a 10 x 10 square, heights
               up to about 1.5, open at its border, like a scanned landscape tile;
  blob.obj     a closed scan-like surface: a subdivided icosahedron (81,920
               triangles) whose vertices are moved along their direction by a
               seeded sum of 40 waves of wavelengths from 6 to 0.3 radii
               (amplitude ~ wavelength; 15% of the radius their deviation).

Both are made from fixed seeds with plain float arithmetic, so every run
writes the same files. Usage: make_unseen_meshes.py OUTDIR
"""
import math
import os
import random
import sys


def waves(rng, count, lowest, highest):
    """count random plane waves (direction, frequency, phase, amplitude ~ 1/frequency)."""
    out = []
    for _ in range(count):
        freq = lowest * (highest / lowest) ** rng.random()
        theta = rng.uniform(0, 2 * math.pi)
        phi = math.acos(rng.uniform(-1, 1))
        direction = (math.sin(phi) * math.cos(theta), math.sin(phi) * math.sin(theta), math.cos(phi))
        out.append((direction, freq, rng.uniform(0, 2 * math.pi), 1.0 / freq))
    return out


def wave_sum(ws, p):
    return sum(a * math.sin(f * (d[0] * p[0] + d[1] * p[1] + d[2] * p[2]) + ph) for d, f, ph, a in ws)


def write_obj(path, name, vertices, faces):
    with open(path, "w") as f:
        f.write(f"# {name}: written by validation/make_unseen_meshes.py\n")
        for v in vertices:
            f.write("v %.6f %.6f %.6f\n" % v)
        for a, b, c in faces:
            f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))


def terrain(out_dir):
    rng = random.Random(23)
    ws = waves(rng, 24, 0.3, 6.0)
    n = 224
    vertices, faces = [], []
    for j in range(n):
        for i in range(n):
            x, z = 10.0 * i / (n - 1), 10.0 * j / (n - 1)
            vertices.append((x, 0.35 * wave_sum(ws, (x, 0.0, z)), z))
    for j in range(n - 1):
        for i in range(n - 1):
            a, b, c, d = j * n + i, j * n + i + 1, (j + 1) * n + i, (j + 1) * n + i + 1
            faces.append((a, c, b))
            faces.append((b, c, d))
    write_obj(os.path.join(out_dir, "terrain.obj"), "terrain", vertices, faces)
    return len(faces)


def blob(out_dir):
    # The icosahedron, then 6 times each face split into four, midpoints on the sphere.
    t = (1 + math.sqrt(5)) / 2
    vertices = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
                (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    vertices = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in vertices]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
             (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(6):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p = [(vertices[a][k] + vertices[b][k]) / 2 for k in range(3)]
                length = math.sqrt(sum(x * x for x in p))
                vertices.append(tuple(x / length for x in p))
                middle[key] = len(vertices) - 1
            return middle[key]

        split = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            split += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = split
    rng = random.Random(24)
    ws = waves(rng, 40, 1.0, 20.0)
    spread = math.sqrt(sum(a * a for _, _, _, a in ws) / 2)  # the standard deviation of the wave sum
    moved = []
    for v in vertices:
        r = 1.0 + 0.15 * wave_sum(ws, v) / spread
        moved.append(tuple(r * x for x in v))
    write_obj(os.path.join(out_dir, "blob.obj"), "blob", moved, faces)
    return len(faces)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_unseen_meshes.py OUTDIR")
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    print("terrain.obj: %d triangles" % terrain(out_dir))
    print("blob.obj: %d triangles" % blob(out_dir))


if __name__ == "__main__":
    main()

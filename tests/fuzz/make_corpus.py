#!/usr/bin/env python3
"""make_corpus.py: write the seed corpus of every fuzz target, tests/fuzz/corpus/<target>/.

Each seed is small (< 4 KB) and made from the format's own features, not
copied from a real mesh. Run it from anywhere; it rewrites corpus/ beside it.
"""
import json
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")

# A square of 4 vertices and a tetrahedron: the geometry of most seeds.
SQUARE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
TETRA = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_FACES = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]


def write(target, name, data):
    folder = os.path.join(CORPUS, target)
    os.makedirs(folder, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    assert len(data) < 4096, (target, name, len(data))
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


# ---------------------------------------------------------------------------
# PLY: ascii and binary (both byte orders), scalar and list types, comments,
# obj_info, extra vertex and face properties, colours, elements after the faces.

PLY_PACK = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
            "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
            "float": "f", "float32": "f", "double": "d", "float64": "d"}


def ply(fmt, vertices, faces, coord="float", count="uchar", index="int", vertex_extra=(), face_extra=(),
        header_extra=(), tail_elements=()):
    """vertex_extra / face_extra: (type, name, value) scalar properties after x y z / after the list."""
    head = ["ply", "format %s 1.0" % fmt, *header_extra, "element vertex %d" % len(vertices)]
    head += ["property %s %s" % (coord, a) for a in "xyz"]
    head += ["property %s %s" % (t, n) for t, n, _ in vertex_extra]
    head += ["element face %d" % len(faces), "property list %s %s vertex_indices" % (count, index)]
    head += ["property %s %s" % (t, n) for t, n, _ in face_extra]
    for name, n, props in tail_elements:
        head += ["element %s %d" % (name, n)] + ["property %s %s" % (t, p) for t, p in props]
    head.append("end_header")
    text = "\n".join(head) + "\n"
    if fmt == "ascii":
        body = ""
        for v in vertices:
            body += " ".join(str(c) for c in v) + "".join(" %s" % x for _, _, x in vertex_extra) + "\n"
        for f in faces:
            body += "%d %s" % (len(f), " ".join(str(i) for i in f)) + "".join(" %s" % x for _, _, x in face_extra) + "\n"
        for name, n, props in tail_elements:
            body += ("1 " * len(props) + "\n") * n
        return text.encode() + body.encode()
    order = "<" if fmt == "binary_little_endian" else ">"
    body = b""
    for v in vertices:
        body += struct.pack(order + PLY_PACK[coord] * 3, *v)
        for t, _, x in vertex_extra:
            body += struct.pack(order + PLY_PACK[t], x)
    for f in faces:
        body += struct.pack(order + PLY_PACK[count], len(f)) + struct.pack(order + PLY_PACK[index] * len(f), *f)
        for t, _, x in face_extra:
            body += struct.pack(order + PLY_PACK[t], x)
    for name, n, props in tail_elements:
        for _ in range(n):
            for t, _, in props:
                body += struct.pack(order + PLY_PACK[t], 1)
    return text.encode() + body


def make_ply():
    tri = [(0, 1, 2), (0, 2, 3)]
    write("ply", "ascii_square.ply", ply("ascii", SQUARE, tri))
    write("ply", "ascii_quad_comment.ply", ply("ascii", SQUARE, [(0, 1, 2, 3)],
                                                header_extra=("comment made by make_corpus.py", "obj_info a square")))
    write("ply", "ascii_colours.ply", ply("ascii", TETRA, TETRA_FACES, vertex_extra=(("float", "nx", 0.5),),
                                          face_extra=(("uchar", "red", 200), ("uchar", "green", 10),
                                                      ("uchar", "blue", 30))))
    write("ply", "ascii_degenerate.ply", ply("ascii", SQUARE, [(0, 1, 1), (0, 1, 2, 2), (3, 2, 1, 0, 3)]))
    write("ply", "ascii_double_uint.ply", ply("ascii", TETRA, TETRA_FACES, coord="double", count="uint8",
                                              index="uint32"))
    write("ply", "ascii_crlf.ply", ply("ascii", SQUARE, tri).replace(b"\n", b"\r\n"))
    write("ply", "le_square.ply", ply("binary_little_endian", SQUARE, tri))
    write("ply", "be_square.ply", ply("binary_big_endian", SQUARE, tri))
    write("ply", "le_types.ply", ply("binary_little_endian", TETRA, TETRA_FACES, coord="double", count="int",
                                     index="ushort", vertex_extra=(("uchar", "red", 255), ("short", "k", -3)),
                                     face_extra=(("float", "quality", 0.25),)))
    write("ply", "be_types.ply", ply("binary_big_endian", TETRA, TETRA_FACES, coord="float32", count="uint16",
                                     index="int32", face_extra=(("uint8", "red", 1), ("uint8", "green", 2),
                                                                ("uint8", "blue", 3), ("uint8", "alpha", 4))))
    write("ply", "le_tail_element.ply", ply("binary_little_endian", SQUARE, tri, index="uint",
                                            tail_elements=(("edge", 2, (("int", "vertex1"), ("int", "vertex2"))),)))
    write("ply", "le_polygon_repeat.ply", ply("binary_little_endian", SQUARE, [(0, 1, 2, 3, 0), (0, 0, 1)],
                                              count="uint8", index="char"))
    write("ply", "ascii_unknown_header.ply", ply("ascii", SQUARE, tri, header_extra=("made_by_hand yes",)))


# ---------------------------------------------------------------------------
# OBJ: v (with w and colours), vt, vn, vp, f in every corner form, negative
# indices, polygons, groups, objects, smoothing, usemtl and mtllib (m.mtl lies
# beside the input, tests/fuzz/obj.cpp), comments, statements the loader skips.

def make_obj():
    v = "".join("v %g %g %g\n" % p for p in TETRA)
    write("obj", "plain.obj", v + "f 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n")
    write("obj", "corner_forms.obj", v + "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nvn 1 0 0\n"
          "f 1/1 2/2 3/3\nf 1//1 2//1 4//2\nf 1/1/1 3/3/1 4/2/2\n")
    write("obj", "negative.obj", v + "f -4 -3 -2\nf -1 -2 -3\n" + "v 2 2 2\nf -1 -2 -3 -4\n")
    write("obj", "polygon.obj", "".join("v %g %g 0\n" % (x, y) for x, y in
                                         [(0, 0), (2, 0), (3, 1), (2, 2), (0, 2), (-1, 1)]) + "f 1 2 3 4 5 6\n")
    write("obj", "materials.obj", "mtllib m.mtl\n" + v + "usemtl red\nf 1 2 3\nusemtl white\nf 1 2 4\n"
          "usemtl light\nf 1 3 4\nusemtl undefined\nf 2 3 4\n")
    write("obj", "missing_library.obj", "mtllib nothere.mtl\n" + v + "usemtl red\nf 1 2 3\n")
    write("obj", "groups.obj", "# a comment\no thing\n" + v + "g one two\ns 1\nf 1 2 3\ng three\ns off\nmg 1 0.5\n"
          "f 1 2 4 # trailing comment\n")
    write("obj", "vertex_extras.obj", "v 0 0 0 1\nv 1 0 0 1 0.5 0.5 0.5\nv 0 1 0 1.0\nvp 0.5 0.5\nf 1 2 3\n")
    write("obj", "skipped.obj", v + "l 1 2\np 3\ncurv 0 1 1 2\nfo 1 2 3\nf 1 2 3\ncstype bezier\n")
    write("obj", "repeat.obj", v + "f 1 2 2 3\nf 1 1 2\nf 4 3 4 2 1\n")
    write("obj", "forward_reference.obj", "f 1 2 3\n" + v)
    write("obj", "crlf_exponent.obj", ("v 1e-3 -2.5E+2 +3\nv 0.0 1 0\nv 0 0 1\nf 1 2 3\n").replace("\n", "\r\n"))


# ---------------------------------------------------------------------------
# OFF: plain, C (vertex colour), N (normals), ST (texture), face colours
# (integer and float), polygons, comments, counts on the keyword line, binary.

def make_off():
    tetra = "".join("%g %g %g\n" % p for p in TETRA)
    faces = "".join("3 %d %d %d\n" % f for f in TETRA_FACES)
    write("off", "plain.off", "OFF\n4 4 6\n" + tetra + faces)
    write("off", "counts_on_keyword_line.off", "OFF 4 4 6\n" + tetra + faces)  # refused: OpenMesh reads them below
    write("off", "comments.off", "# comment\nOFF\n# counts next\n4 2 0\n" + tetra + "3 0 1 2 # a face\n\n3 0 1 3\n")
    write("off", "face_colours_int.off", "COFF\n4 2 0\n" + tetra + "3 0 1 2 255 0 0\n3 0 1 3 0 255 0\n")
    write("off", "face_colours_float.off", "COFF\n4 2 0\n" + tetra + "3 0 1 2 1.0 0.0 0.0 1.0\n3 0 1 3 0 0.5 0 1\n")
    write("off", "vertex_colours.off", "COFF\n4 2 0\n" + "".join("%g %g %g 255 0 0 255\n" % p for p in TETRA)
          + "3 0 1 2\n3 0 1 3\n")
    write("off", "normals.off", "NOFF\n4 2 0\n" + "".join("%g %g %g 0 0 1\n" % p for p in TETRA) + "3 0 1 2\n3 0 2 3\n")
    write("off", "texture.off", "STOFF\n4 2 0\n" + "".join("%g %g %g 0.5 0.5\n" % p for p in TETRA) + "3 0 1 2\n3 0 2 3\n")
    write("off", "polygon.off", "OFF\n4 1 0\n" + "".join("%g %g %g\n" % p for p in SQUARE) + "4 0 1 2 3\n")
    write("off", "repeat.off", "OFF\n4 3 0\n" + tetra + "4 0 1 1 2\n3 0 0 1\n3 1 2 3\n")
    # OpenMesh reads binary OFF in the host's (little-endian) byte order.
    binary = b"OFF BINARY\n" + struct.pack("<3i", 4, 2, 0) + b"".join(struct.pack("<3f", *p) for p in TETRA) \
        + struct.pack("<5i", 3, 0, 1, 2, 0) + struct.pack("<5i", 3, 0, 1, 3, 0)
    write("off", "binary.off", binary)
    write("off", "crlf.off", ("OFF\n4 4 6\n" + tetra + faces).replace("\n", "\r\n"))


# ---------------------------------------------------------------------------
# STL: ascii (solid / facet normal / outer loop / vertex / endloop / endfacet /
# endsolid) and binary (80-byte header, count, 50-byte facets with attribute).

def stl_binary(facets, header=b"binary stl by make_corpus.py", attribute=0):
    data = header.ljust(80, b"\0") + struct.pack("<I", len(facets))
    for f in facets:
        data += struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *p) for p in f) + struct.pack("<H", attribute)
    return data


def make_stl():
    facets = [[TETRA[i] for i in f] for f in TETRA_FACES]

    def ascii(fs, name="t"):
        text = "solid %s\n" % name
        for f in fs:
            text += "  facet normal 0 0 1\n    outer loop\n" + "".join("      vertex %g %g %g\n" % p for p in f)
            text += "    endloop\n  endfacet\n"
        return text + "endsolid %s\n" % name
    write("stl", "ascii_tetra.stl", ascii(facets))
    write("stl", "ascii_one.stl", ascii(facets[:1], "one"))
    write("stl", "ascii_degenerate.stl", ascii([[TETRA[0], TETRA[0], TETRA[1]]] + facets[:1]))
    write("stl", "ascii_crlf.stl", ascii(facets[:2]).replace("\n", "\r\n"))
    write("stl", "ascii_exponent.stl", ascii([[(1e-3, 0, 0), (0, 2.5e2, 0), (0, 0, -1e1)]]))
    write("stl", "binary_tetra.stl", stl_binary(facets))
    write("stl", "binary_one.stl", stl_binary(facets[:1], attribute=0x7fff))
    write("stl", "binary_solid_header.stl", stl_binary(facets[:2], header=b"solid looks ascii but is binary"))
    write("stl", "binary_degenerate.stl", stl_binary([[TETRA[1], TETRA[1], TETRA[2]]] + facets[2:]))
    write("stl", "binary_empty.stl", stl_binary([]))


# ---------------------------------------------------------------------------
# JSON inputs. Scene files: every key scene_loader.cpp knows, each form of
# grid and patches, both geometries (the meshes m.obj and m.off lie beside the
# input, tests/fuzz/scene.cpp).

CAMERA = {"eye": [0.5, 0.5, 3], "target": [0.5, 0.5, 0], "up": [0, 1, 0], "fov_y": 40}


def dump(obj):
    return json.dumps(obj, indent=1) + "\n"


def make_scene():
    write("scene", "builtin.json", dump({"builtin": "cornell"}))
    write("scene", "builtin_all.json", dump({"builtin": "cornell", "camera": CAMERA, "lights": [
        {"position": [0.5, 0.9, 0.5], "color": [1, 1, 1]}, {"position": [0, 1, 2]}], "background": [0.1, 0.2, 0.3],
        "grid": 16, "patches": 4, "size": [64, 48]}))
    write("scene", "mesh_all.json", dump({"mesh": "m.obj", "camera": {"eye": [2, 2, 2], "target": [0, 0, 0]},
                                          "lights": [], "background": [0, 0, 0], "grid": [4, 5, 6],
                                          "patches": "auto", "size": [32, 32], "albedo": [0.5, 0.5, 0.5]}))
    write("scene", "mesh_off.json", dump({"mesh": "m.off", "grid": "auto"}))
    write("scene", "mesh_only.json", dump({"mesh": "m.obj"}))
    write("scene", "missing_mesh.json", dump({"mesh": "absent.ply"}))
    write("scene", "camera_up.json", dump({"builtin": "cornell", "camera": {"eye": [0, 0, 5], "target": [0, 0, 0],
                                                                             "up": [1, 0, 0], "fov_y": 90.5}}))
    write("scene", "numbers.json", '{"builtin": "cornell", "grid": 1024, "patches": 1, "size": [16384, 1],'
          ' "background": [1e-3, 0.0, 2E0]}\n')
    write("scene", "unknown_key.json", dump({"builtin": "cornell", "colour": [1, 1, 1]}))
    write("scene", "nested.json", '{"builtin":"cornell","lights":[{"position":[1,2,3],"color":[0.5,0.5,0.5]}],'
          '"camera":{"eye":[1,1,1],"target":[0,0,0],"up":[0,0,1]}}')
    write("scene", "unicode.json", '{"mesh": "m\\u002eobj", "albedo": [1, 1, 1]}\n')


def make_camera():
    write("camera", "full.json", dump({"camera": CAMERA}))
    write("camera", "minimal.json", dump({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0]}}))
    write("camera", "up_z.json", dump({"camera": {"eye": [1, 2, 3], "target": [0, 0, 0], "up": [0, 0, 1],
                                                  "fov_y": 10.25}}))
    write("camera", "exponents.json", '{"camera": {"eye": [1e2, -2E-3, 0.5], "target": [0, 0, 0], "fov_y": 1.79e2}}')
    write("camera", "parallel_up.json", dump({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 1, 0]}}))
    write("camera", "integers.json", '{"camera":{"eye":[1,1,1],"target":[0,0,0],"up":[0,1,0],"fov_y":45}}')
    write("camera", "extra_key.json", dump({"camera": CAMERA, "lights": []}))
    write("camera", "view_saved.json", dump({"camera": {"eye": [0.27799999713897705, 0.27300000190734863,
                                                                -0.800000011920929], "target": [0.278, 0.273, 0],
                                                        "up": [0, 1, 0], "fov_y": 39.31}}))


def make_path():
    key = [{"eye": [0, 0, 5], "target": [0, 0, 0]}, {"eye": [5, 0, 0], "target": [0, 0, 0], "up": [0, 1, 0],
                                                     "fov_y": 60}, {"eye": [0, 5, 1], "target": [0, 0, 0]}]
    write("path", "three.json", dump({"frames": 10, "keyframes": key}))
    write("path", "one.json", dump({"frames": 3, "keyframes": key[:1]}))
    write("path", "single_frame.json", dump({"frames": 1, "keyframes": key}))
    write("path", "two_full.json", dump({"frames": 5, "keyframes": [CAMERA, dict(CAMERA, fov_y=20)]}))
    write("path", "through_target.json", dump({"frames": 3, "keyframes": [{"eye": [0, 0, 1], "target": [0, 0, 0]},
                                                                          {"eye": [0, 0, -1], "target": [0, 0, 0]}]}))
    write("path", "many_frames.json", '{"frames": 2000, "keyframes": [{"eye": [1, 0, 0], "target": [0, 0, 0]},'
          ' {"eye": [0, 0, 1], "target": [0, 0, 0]}]}')
    write("path", "up_flips.json", dump({"frames": 4, "keyframes": [
        {"eye": [0, 0, 1], "target": [0, 0, 0], "up": [0, 1, 0]},
        {"eye": [0, 0, 1], "target": [0, 0, 0], "up": [0, -1, 0]}]}))
    write("path", "fov_range.json", dump({"frames": 6, "keyframes": [dict(CAMERA, fov_y=1), dict(CAMERA, fov_y=179)]}))


# The seeds that are plain text, by target and file name.
# MTL: newmtl with every colour statement OpenMesh and the census read, maps,
# illum, transparency, comments; the OBJ beside it uses red, white and light
# (tests/fuzz/mtl.cpp). Scripts: every step of view_script.h, each setting,
# comments, CRLF, and a few bad lines.
TEXT_SEEDS = {
    "mtl": {
        "three.mtl": "newmtl red\nKd 0.8 0.1 0.1\nnewmtl white\nKd 0.8 0.8 0.8\nnewmtl light\nKd 1 1 1\n",
        "full.mtl": "# full material\nnewmtl red\nNs 10\nKa 0 0 0\nKd 0.9 0.1 0.1\nKs 0.5 0.5 0.5\nKe 0 0 0\n"
                    "Ni 1.5\nd 1\nTr 0\nTf 1 1 1\nillum 2\nmap_Kd red.png\nmap_Ka -s 1 1 1 red.png\n"
                    "bump -bm 0.5 b.png\nnewmtl white\nKd 1 1 1\n",
        "indented.mtl": "  newmtl   light  \n\tKd 1 1 1\r\n\tKe 10 10 10\r\nnewmtl white\r\nKd 0.5 0.5 0.5\r\n",
        "only_one.mtl": "newmtl white\nKd 0.2 0.3 0.4\n",
        "no_kd.mtl": "newmtl red\nKa 1 0 0\nnewmtl light\nd 0.5\n",
        "exponents.mtl": "newmtl red\nKd 1e-1 2E-1 3e+0\nnewmtl white\nKd .5 .5 .5\n",
        "transparency.mtl": "newmtl red\nKd 1 0 0\nTr 0.5\nnewmtl white\nKd 1 1 1\nd 0.25\n",
        "spectral.mtl": "newmtl red\nKd spectral r.rfl 1.0\nnewmtl white\nKd xyz 0.5 0.5 0.5\n",
        "empty.mtl": "",
        "comments.mtl": "# nothing but\n# comments\n\n",
    },
    "script": {
        "moves.txt": "orbit 15 -5\nfly 1 0 -2\nzoom 3\nzoom -1.5\nreset\nquit\n",
        "settings.txt": "set backend reference\nset structure grid\nset line-space auto\nset layout compact\n"
                        "set sort projection\nset trace early-out\nset k 4\nset min-candidates 2\nset plane on\n"
                        "set shadows off\nset overlay on\n",
        "outputs.txt": "screenshot a.png\nscreenshot-window b.png\nsave-camera c.json\nwindow 640 480\n",
        "comments.txt": "# a script\n\n   \norbit 1e1 2.5E0 # turn\n\tfly -0 +1 .5\nquit # done\n",
        "crlf.txt": "orbit 10 0\r\nzoom 1\r\nwindow 16384 1\r\n",
        "bad_number.txt": "orbit ten 0\n",
        "unknown.txt": "jump 1 2\n",
        "window_fraction.txt": "window 640.5 480\n",
    },
}


def make_text_seeds():
    for target, seeds in TEXT_SEEDS.items():
        for name, text in seeds.items():
            write(target, name, text)


def make_ids():
    def ids(values):
        return struct.pack("<%dI" % len(values), *values)
    write("ids", "empty.ids", b"")
    write("ids", "four.ids", ids([0, 1, 2, 3]))
    write("ids", "no_hit.ids", ids([0xffffffff] * 8 + [7] * 8))
    write("ids", "square_8x8.ids", ids([(x // 4) + 2 * (y // 4) for y in range(8) for x in range(8)]))
    write("ids", "odd_size.ids", ids([1, 2]) + b"\x01")
    write("ids", "large_ids.ids", ids([0x7fffffff, 0x80000000, 0xfffffffe, 12345678]))


def main():
    shutil.rmtree(CORPUS, ignore_errors=True)
    for make in (make_ply, make_obj, make_off, make_stl, make_scene, make_camera, make_path, make_text_seeds, make_ids):
        make()
    for target in sorted(os.listdir(CORPUS)):
        files = os.listdir(os.path.join(CORPUS, target))
        print("%-7s %2d seeds, %5d bytes" % (target, len(files),
                                              sum(os.path.getsize(os.path.join(CORPUS, target, f)) for f in files)))


if __name__ == "__main__":
    main()

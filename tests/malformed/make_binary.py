#!/usr/bin/env python3
"""Writes the files of this corpus that are not plain ASCII text: binary PLYs (both
byte orders), and text with bad UTF-8, NUL bytes, garbage or mixed line ends.

    python3 tests/malformed/make_binary.py

The output is deterministic; the files are committed beside this script, and their
expected messages are in expected.txt.
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, data):
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def ply_header(fmt, vertices, faces, index_list="property list uchar int vertex_indices\n", extra=""):
    return (
        "ply\n"
        f"format {fmt} 1.0\n"
        f"element vertex {vertices}\n"
        "property float x\nproperty float y\nproperty float z\n"
        f"element face {faces}\n"
        f"{index_list}{extra}"
        "end_header\n"
    ).encode("ascii")


TRIANGLE = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]


def vertices(order, points):
    return b"".join(struct.pack(order + "3f", *p) for p in points)


def face(order, indices, count_format="B", index_format="i"):
    return struct.pack(order + count_format, len(indices)) + struct.pack(
        order + index_format * len(indices), *indices)


LE, BE = "<", ">"
FORMATS = {LE: "binary_little_endian", BE: "binary_big_endian"}

# Binary PLYs.
for order, tag in ((LE, "le"), (BE, "be")):
    fmt = FORMATS[order]
    # A quad face whose last index is cut off by the end of the file.
    body = vertices(order, TRIANGLE + [(1.0, 1.0, 0.0)]) + face(order, [0, 1, 2, 3])
    write(f"ply_{tag}_truncated.ply", ply_header(fmt, 4, 1) + body[:-4])
    # The same quad cut inside the vertices: the header's counts no longer fit.
    write(f"ply_{tag}_counts_do_not_fit.ply", ply_header(fmt, 4, 1) + body[:52])
    # Index 3 with 3 vertices.
    write(f"ply_{tag}_index_out_of_range.ply",
          ply_header(fmt, 3, 1) + vertices(order, TRIANGLE) + face(order, [0, 1, 3]))
    # A NaN, an infinity coordinate.
    nan_points = [TRIANGLE[0], (1.0, float("nan"), 0.0), TRIANGLE[2]]
    write(f"ply_{tag}_nan.ply", ply_header(fmt, 3, 1) + vertices(order, nan_points) + face(order, [0, 1, 2]))
    inf_points = [TRIANGLE[0], TRIANGLE[1], (0.0, 1.0, float("-inf"))]
    write(f"ply_{tag}_infinity.ply", ply_header(fmt, 3, 1) + vertices(order, inf_points) + face(order, [0, 1, 2]))

# A header that claims 2^31 vertices, with a body of one vertex.
write("ply_le_vertex_count_2pow31.ply",
      ply_header("binary_little_endian", 2 ** 31, 0) + vertices(LE, TRIANGLE[:1]))
# A face list that claims 10^9 corners (uint count) in a small file.
write("ply_le_list_count_1e9.ply",
      ply_header("binary_little_endian", 3, 1, "property list uint int vertex_indices\n") +
      vertices(LE, TRIANGLE) + struct.pack("<I3i", 10 ** 9, 0, 1, 2))
# A negative list count (int).
write("ply_be_negative_list_count.ply",
      ply_header("binary_big_endian", 3, 1, "property list int int vertex_indices\n") +
      vertices(BE, TRIANGLE) + struct.pack(">i3i", -1, 0, 1, 2))
# Vertex indices of a float type.
write("ply_le_float_indices.ply",
      ply_header("binary_little_endian", 3, 1, "property list uchar float vertex_indices\n") +
      vertices(LE, TRIANGLE) + struct.pack("<B3f", 3, 0, 1, 2))
# A binary body after a header that says ascii.
write("ply_binary_after_ascii_header.ply",
      ply_header("ascii", 3, 1) + vertices(LE, TRIANGLE) + face(LE, [0, 1, 2]))
# Garbage after a complete ascii body is ignored, but not inside it: '\x00' is no number.
write("ply_nul_in_ascii_body.ply",
      ply_header("ascii", 3, 1) + b"0 0 0\n1 0\x00 0\n0 1 0\n3 0 1 2\n")
# Mixed line ends (LF, CRLF, lone CR) before an error, which must still be placed right.
write("ply_mixed_line_endings.ply",
      b"ply\r\nformat ascii 1.0\relement vertex 3\nproperty float x\r\nproperty float y\rproperty float z\n"
      b"element face 1\r\nproperty list uchar int vertex_indices\rend_header\r\n"
      b"0 0 0\r1 0 0\r\n0 1 0\n3 0 1 x\r\n")
# A header keyword that is not UTF-8.
write("ply_bad_utf8_header.ply", b"ply\nformat ascii 1.0\n\xff\xfe\nend_header\n")

# OBJ.
write("obj_bad_utf8.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 \xe9\n")
write("obj_mixed_line_endings.obj", b"v 0 0 0\r\nv 1 0 0\rv 0 1 0\nf 1 2 3\r\nf 1 2 4\r\n")
write("obj_binary_garbage.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" + bytes(range(0x80, 0x90)) + b"\n")
write("obj_nul_in_number.obj", b"v 0 0 0\nv 1\x002 0 0\n")
write("obj_utf16.obj", "v 0 0 0\n".encode("utf-16"))

# Scene files.
write("cfg_bad_utf8.cfg", b"camera\n{\n    fov = 40;\xe9\n}\n")
write("cfg_nul_byte.cfg", b"camera\n{\n    fov = 40;\n}\n\x00\n")
write("cfg_fullwidth_semicolon.cfg", "camera\n{\n    fov = 40\uff1b\n}\n")
write("cfg_curly_quotes.cfg", "triangle_mesh\n{\n    filename = \u201cbunny_409.obj\u201d;\n}\n")
write("cfg_mixed_line_endings.cfg", b"camera\r\n{\r    position = (0, 0, 3);\n    target = (0, 0, 0)\r\n}\r\n")
write("cfg_utf8_in_comment_then_error.cfg",
      "// \u6cd5\u7dda\u30d9\u30af\u30c8\u30eb\ncamera { /* \u30ab\u30e1\u30e9 */ fov = 40; up = (0, 1); }\n")

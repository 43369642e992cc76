"""Procedural meshes, the textured PLY cube and the checker texture for raylab.

Conventions: y is up; a shape's texture reads the right way round seen from outside
(u to the right, v up); faces are counter-clockwise seen from outside.
"""

import math
import struct
import zlib

from meshlib import fmt_fixed

# --------------------------------------------------------------------------- OBJ with vt/vn


def obj_text_full(positions, texcoords, normals, faces, header=(), decimals=6):
    """OBJ text with v, vt, vn and faces given as ((v, vt, vn), (v, vt, vn), (v, vt, vn)), 0-based.

    texcoords / normals may be empty, faces then use the matching short forms.
    """
    f6 = lambda x: fmt_fixed(x, decimals)
    out = ["# " + h if h else "#" for h in header]
    for p in positions:
        out.append("v %s %s %s" % (f6(p[0]), f6(p[1]), f6(p[2])))
    for t in texcoords:
        out.append("vt %s %s" % (f6(t[0]), f6(t[1])))
    for n in normals:
        out.append("vn %s %s %s" % (f6(n[0]), f6(n[1]), f6(n[2])))
    for f in faces:
        corners = []
        for v, t, n in f:
            if texcoords and normals:
                corners.append("%d/%d/%d" % (v + 1, t + 1, n + 1))
            elif normals:
                corners.append("%d//%d" % (v + 1, n + 1))
            elif texcoords:
                corners.append("%d/%d" % (v + 1, t + 1))
            else:
                corners.append("%d" % (v + 1))
        out.append("f " + " ".join(corners))
    return "\n".join(out) + "\n"


def _around_y(phi):
    """Unit direction in the xz-plane; phi = 0 points to -z (the back), phi = pi to +z (the front),
    so that u = phi / 2pi increases to the right seen from the front."""
    return (-math.sin(phi), -math.cos(phi))


# --------------------------------------------------------------------------- UV sphere


def uv_sphere(segments=32, rings=16):
    """Unit sphere at the origin, poles on the y axis, poles as triangle fans.

    Vertex v = latitude mapped to [0, 1] (0 south pole, 1 north pole), u = longitude / 2pi.
    Positions are shared; the seam (u = 0 and u = 1) and the pole corners exist twice or more
    in vt only. vn[i] is the exact unit normal of v[i].
    """
    pos, tex, nrm, faces = [], [], [], []
    pos.append((0.0, -1.0, 0.0))                    # 0: south pole
    ring_start = []
    for i in range(1, rings):
        theta = -math.pi / 2 + math.pi * i / rings
        cy, sy = math.cos(theta), math.sin(theta)
        ring_start.append(len(pos))
        for j in range(segments):
            dx, dz = _around_y(2.0 * math.pi * j / segments)
            pos.append((cy * dx, sy, cy * dz))
    north = len(pos)
    pos.append((0.0, 1.0, 0.0))
    nrm = list(pos)
    # texcoords: S pole corners, then (segments + 1) per ring, then N pole corners
    south_t = len(tex)
    for j in range(segments):
        tex.append(((j + 0.5) / segments, 0.0))
    ring_t = []
    for i in range(1, rings):
        ring_t.append(len(tex))
        for j in range(segments + 1):
            tex.append((j / segments, i / rings))
    north_t = len(tex)
    for j in range(segments):
        tex.append(((j + 0.5) / segments, 1.0))

    def rv(i, j):   # ring i (0-based among interior rings), column j (may be == segments)
        return ring_start[i] + (j % segments)

    def rt(i, j):
        return ring_t[i] + j

    for j in range(segments):                       # south fan
        faces.append(((0, south_t + j, 0), (rv(0, j + 1), rt(0, j + 1), rv(0, j + 1)),
                      (rv(0, j), rt(0, j), rv(0, j))))
    for i in range(rings - 2):                      # bands
        for j in range(segments):
            a = (rv(i, j), rt(i, j), rv(i, j))
            b = (rv(i, j + 1), rt(i, j + 1), rv(i, j + 1))
            c = (rv(i + 1, j + 1), rt(i + 1, j + 1), rv(i + 1, j + 1))
            d = (rv(i + 1, j), rt(i + 1, j), rv(i + 1, j))
            faces.append((a, b, c))
            faces.append((a, c, d))
    top = rings - 2
    for j in range(segments):                       # north fan
        faces.append(((rv(top, j), rt(top, j), rv(top, j)),
                      (rv(top, j + 1), rt(top, j + 1), rv(top, j + 1)),
                      (north, north_t + j, north)))
    return pos, tex, nrm, faces


# --------------------------------------------------------------------------- torus


def torus(major=1.0, minor=0.35, nu=48, nv=24):
    """Torus around the y axis (lying in the xz-plane), centre at the origin.

    u = angle around the y axis / 2pi (same sense as the sphere: u = 0.5 faces +z), v = angle around
    the tube / 2pi starting on the inner equator (so both seams face away from a camera in front:
    u = 0 at the back, v = 0 inside the hole); on the outside v = 0.5 at the equator and grows
    upwards. Seams exist in vt only.
    """
    pos, tex, nrm, faces = [], [], [], []
    for i in range(nu):
        dx, dz = _around_y(2.0 * math.pi * i / nu)
        for j in range(nv):
            t = math.pi + 2.0 * math.pi * j / nv
            ct, st = math.cos(t), math.sin(t)
            rr = major + minor * ct
            pos.append((rr * dx, minor * st, rr * dz))
            nrm.append((ct * dx, st, ct * dz))
    for i in range(nu + 1):
        for j in range(nv + 1):
            tex.append((i / nu, j / nv))

    def corner(i, j):
        v = (i % nu) * nv + (j % nv)
        return (v, i * (nv + 1) + j, v)

    for i in range(nu):
        for j in range(nv):
            a, b, c, d = corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)
            faces.append((a, b, c))
            faces.append((a, c, d))
    return pos, tex, nrm, faces


# --------------------------------------------------------------------------- quad


def quad_uv():
    """The square [-1, 1]^2 in the xy-plane (z = 0), normal +z, UVs 0..1, two triangles."""
    pos = [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 1.0, 0.0)]
    tex = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    nrm = [(0.0, 0.0, 1.0)]
    c = [(k, k, 0) for k in range(4)]
    return pos, tex, nrm, [(c[0], c[1], c[2]), (c[0], c[2], c[3])]


# --------------------------------------------------------------------------- icosphere


def icosphere(level=3):
    """Icosahedron subdivided `level` times (each triangle into four), projected to the unit sphere."""
    t = (1.0 + math.sqrt(5.0)) / 2.0
    raw = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0),
           (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
           (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    pos = [_unit(p) for p in raw]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
             (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
             (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
             (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        cache = {}

        def mid(a, b):
            key = (a, b) if a < b else (b, a)
            if key not in cache:
                pa, pb = pos[a], pos[b]
                cache[key] = len(pos)
                pos.append(_unit(((pa[0] + pb[0]) * 0.5, (pa[1] + pb[1]) * 0.5, (pa[2] + pb[2]) * 0.5)))
            return cache[key]

        new = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    return pos, faces


def _unit(p):
    n = math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
    return (p[0] / n, p[1] / n, p[2] / n)


# --------------------------------------------------------------------------- textured cube (PLY)

# (outward normal, right, up) with right x up = normal: the texture reads upright from outside
CUBE_FACES = [
    ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
    ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
    ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
]


def textured_cube(half=0.5):
    """Cube [-half, half]^3: 4 vertices per side (own normals), 2 triangles per side,
    per-face texcoord lists mapping the whole texture onto every side."""
    verts, tris = [], []
    corners_uv = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    for n, r, u in CUBE_FACES:
        base = len(verts)
        for cu, cv in corners_uv:
            sr, su = 2.0 * cu - 1.0, 2.0 * cv - 1.0
            p = tuple(half * (n[k] + sr * r[k] + su * u[k]) for k in range(3))
            verts.append(p + tuple(float(c) for c in n))
        for a, b, c in ((0, 1, 2), (0, 2, 3)):
            tc = corners_uv[a] + corners_uv[b] + corners_uv[c]
            tris.append(((base + a, base + b, base + c), tc))
    return verts, tris


PLY_FORMATS = {"ascii": None, "binary_little_endian": "<", "binary_big_endian": ">"}


def ply_bytes(verts, tris, fmt, texture="checker.png"):
    header = "\n".join([
        "ply",
        "format %s 1.0" % fmt,
        "comment raylab generated",
        "comment TextureFile %s" % texture,
        "element vertex %d" % len(verts),
        "property float x",
        "property float y",
        "property float z",
        "property float nx",
        "property float ny",
        "property float nz",
        "element face %d" % len(tris),
        "property list uchar int vertex_indices",
        "property list uchar float texcoord",
        "end_header",
    ]) + "\n"
    out = bytearray(header.encode("ascii"))
    e = PLY_FORMATS[fmt]
    if e is None:
        lines = []
        for v in verts:
            lines.append(" ".join(_f32(x) for x in v))
        for idx, tc in tris:
            lines.append("3 %d %d %d 6 %s" % (idx[0], idx[1], idx[2], " ".join(_f32(x) for x in tc)))
        out += ("\n".join(lines) + "\n").encode("ascii")
    else:
        for v in verts:
            out += struct.pack(e + "6f", *v)
        for idx, tc in tris:
            out += struct.pack(e + "B3i", 3, *idx)
            out += struct.pack(e + "B6f", 6, *tc)
    return bytes(out)


def _f32(x):
    """Shortest decimal text that reads back as the same 32-bit float."""
    want = struct.pack("<f", x)
    for p in range(1, 10):
        s = "%.*g" % (p, struct.unpack("<f", want)[0])
        if struct.pack("<f", float(s)) == want:
            return "0" if s == "-0" else s
    return repr(x)


# --------------------------------------------------------------------------- checker texture (PNG)


def checker_pixels(size=256, cells=8):
    """RGB rows, top row first. u = x / size to the right, v = 1 - y / size upwards.

    red grows with u, green with v, blue is constant; the checkerboard (cell (0,0) light)
    scales brightness; a blue square framed in white marks the (u, v) = (0, 0) corner.
    Integer arithmetic only, so the bytes are the same everywhere.
    """
    rows = []
    cell = size // cells
    mark = size // 16            # marker square side (16 px at 256)
    for y in range(size):
        vy = size - 1 - y        # 0 at the bottom row
        row = bytearray()
        for x in range(size):
            r = 40 + (215 * (2 * x + 1)) // (2 * size)
            g = 40 + (215 * (2 * vy + 1)) // (2 * size)
            b = 90
            if ((x // cell) + (vy // cell)) % 2 == 1:
                r, g, b = r * 9 // 20, g * 9 // 20, b * 9 // 20
            if x < mark + 2 and vy < mark + 2:
                r, g, b = 255, 255, 255
                if 2 <= x < mark and 2 <= vy < mark:
                    r, g, b = 0, 0, 255
            row += bytes((r, g, b))
        rows.append(bytes(row))
    return rows


def png_bytes(rows, width, height):
    """8-bit RGB PNG. The zlib stream uses stored (uncompressed) deflate blocks written here,
    so the file does not depend on the zlib version; zlib supplies only crc32 / adler32."""
    raw = b"".join(b"\x00" + r for r in rows)      # filter type 0 on every row
    z = bytearray(b"\x78\x01")
    pos = 0
    while True:
        chunk = raw[pos:pos + 65535]
        pos += len(chunk)
        final = pos >= len(raw)
        z += struct.pack("<BHH", 1 if final else 0, len(chunk), len(chunk) ^ 0xFFFF)
        z += chunk
        if final:
            break
    z += struct.pack(">I", zlib.adler32(raw) & 0xFFFFFFFF)

    def chunk_(tag, data):
        return (struct.pack(">I", len(data)) + tag + data
                + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk_(b"IHDR", ihdr) + chunk_(b"IDAT", bytes(z)) + chunk_(b"IEND", b"")

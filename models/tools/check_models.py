#!/usr/bin/env python3
"""Check raylab's models/ folder with readers written here (independent of the generators).

    python3 models/tools/check_models.py [MODELS_DIR]

For every OBJ: all v/vt/vn indices in range (negative indices resolved), no NaN/inf, counts,
degenerate / duplicate faces, edge topology, orientation (signed volume), and per-file
expectations (closed, outward, normals agreeing with the winding, unit radius, ...).
For the PLYs: header, the three encodings giving the same mesh, texcoords, winding vs normals.
For checker.png: chunk CRCs, size, and the orientation marks.
Exit status 0 when every check passes, 1 otherwise.
"""

import math
import os
import struct
import sys
import zlib

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from meshlib import (bbox, cross, dot, edge_report, face_normal, norm, signed_volume,  # noqa: E402
                     sub, triangle_area)


class Failed(Exception):
    pass


# --------------------------------------------------------------------------- OBJ reader


def read_obj(path):
    v, vt, vn, faces = [], [], [], []
    with open(path, "rb") as f:
        data = f.read()
    if b"\r" in data:
        raise Failed("%s: CR in line ends" % path)
    text = data.decode("ascii")
    for lineno, line in enumerate(text.split("\n"), 1):
        t = line.split()
        if not t or t[0].startswith("#"):
            continue

        def nums(n):
            if len(t) - 1 != n:
                raise Failed("%s:%d: %s needs %d numbers" % (path, lineno, t[0], n))
            xs = [float(x) for x in t[1:]]
            if not all(math.isfinite(x) for x in xs):
                raise Failed("%s:%d: non-finite number" % (path, lineno))
            return tuple(xs)

        if t[0] == "v":
            v.append(nums(3))
        elif t[0] == "vt":
            vt.append(nums(2))
        elif t[0] == "vn":
            vn.append(nums(3))
        elif t[0] == "f":
            corners = []
            for c in t[1:]:
                parts = c.split("/")
                idx = []
                for k, (s, arr) in enumerate(zip(parts + [""] * (3 - len(parts)), (v, vt, vn))):
                    if s == "":
                        idx.append(None)
                        continue
                    i = int(s)
                    i = i - 1 if i > 0 else len(arr) + i
                    if not 0 <= i < len(arr):
                        raise Failed("%s:%d: index %s out of range (%d defined)" % (path, lineno, s, len(arr)))
                    idx.append(i)
                corners.append(tuple(idx))
            if len(corners) != 3:
                raise Failed("%s:%d: face with %d corners (only triangles are shipped)" % (path, lineno, len(corners)))
            faces.append(tuple(corners))
        else:
            raise Failed("%s:%d: unexpected statement %r" % (path, lineno, t[0]))
    return v, vt, vn, faces


# --------------------------------------------------------------------------- PLY reader

PLY_TYPES = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
             "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
             "float": "f", "float32": "f", "double": "d", "float64": "d"}


def read_ply(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").split("\n")[:-1]
    body = data[end:]
    fmt = header[1].split()[1]
    elements = []
    for line in header:
        t = line.split()
        if t[0] == "element":
            elements.append((t[1], int(t[2]), []))
        elif t[0] == "property":
            elements[-1][2].append(t[1:])
    out = {}
    if fmt == "ascii":
        tokens = body.decode("ascii").split()
        pos = 0
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                row = []
                for p in props:
                    if p[0] == "list":
                        n = int(tokens[pos]); pos += 1
                        conv = float if PLY_TYPES[p[2]] in "fd" else int
                        row.append([conv(x) for x in tokens[pos:pos + n]]); pos += n
                    else:
                        conv = float if PLY_TYPES[p[0]] in "fd" else int
                        row.append(conv(tokens[pos])); pos += 1
                rows.append(row)
            out[name] = rows
        if pos != len(tokens):
            raise Failed("%s: %d extra tokens" % (path, len(tokens) - pos))
    else:
        e = {"binary_little_endian": "<", "binary_big_endian": ">"}[fmt]
        pos = 0
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                row = []
                for p in props:
                    if p[0] == "list":
                        (n,) = struct.unpack_from(e + PLY_TYPES[p[1]], body, pos)
                        pos += struct.calcsize(PLY_TYPES[p[1]])
                        row.append(list(struct.unpack_from(e + str(n) + PLY_TYPES[p[2]], body, pos)))
                        pos += n * struct.calcsize(PLY_TYPES[p[2]])
                    else:
                        row.append(struct.unpack_from(e + PLY_TYPES[p[0]], body, pos)[0])
                        pos += struct.calcsize(PLY_TYPES[p[0]])
                rows.append(row)
            out[name] = rows
        if pos != len(body):
            raise Failed("%s: %d extra bytes" % (path, len(body) - pos))
    return header, out


# --------------------------------------------------------------------------- PNG reader


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise Failed("%s: not a PNG" % path)
    pos, chunks = 8, []
    while pos < len(data):
        (n,) = struct.unpack_from(">I", data, pos)
        tag = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack_from(">I", data, pos + 8 + n)
        if crc != zlib.crc32(tag + body) & 0xFFFFFFFF:
            raise Failed("%s: bad CRC in %s" % (path, tag))
        chunks.append((tag, body))
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", chunks[0][1])
    if (depth, ctype, interlace) != (8, 2, 0):
        raise Failed("%s: expected 8-bit RGB, not interlaced" % path)
    raw = zlib.decompress(b"".join(b for t, b in chunks if t == b"IDAT"))
    rows = []
    stride = 3 * w
    for y in range(h):
        line = raw[y * (stride + 1):(y + 1) * (stride + 1)]
        if line[0] != 0:
            raise Failed("%s: unexpected filter type %d" % (path, line[0]))
        rows.append(line[1:])
    return w, h, rows


# --------------------------------------------------------------------------- measures


def closest_on_triangle(p, a, b, c):
    """Closest point to p on triangle abc (Ericson, Real-Time Collision Detection 5.1.5)."""
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0:
        return a
    bp = sub(p, b)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3:
        return b
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        t = d1 / (d1 - d3)
        return (a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2])
    cp = sub(p, c)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6:
        return c
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        t = d2 / (d2 - d6)
        return (a[0] + t * ac[0], a[1] + t * ac[1], a[2] + t * ac[2])
    va = d3 * d6 - d5 * d4
    if va <= 0 and (d4 - d3) >= 0 and (d5 - d6) >= 0:
        t = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return (b[0] + t * (c[0] - b[0]), b[1] + t * (c[1] - b[1]), b[2] + t * (c[2] - b[2]))
    den = 1.0 / (va + vb + vc)
    v_, w_ = vb * den, vc * den
    return (a[0] + ab[0] * v_ + ac[0] * w_, a[1] + ab[1] * v_ + ac[1] * w_, a[2] + ab[2] * v_ + ac[2] * w_)


def points_to_surface(points, pos, faces):
    """Largest and mean distance from `points` to the triangle surface (pos, faces)."""
    spheres = []
    for f in faces:
        a, b, c = pos[f[0]], pos[f[1]], pos[f[2]]
        m = ((a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3)
        r = max(norm(sub(a, m)), norm(sub(b, m)), norm(sub(c, m)))
        spheres.append((m, r, a, b, c))
    worst, total = 0.0, 0.0
    for p in points:
        order = sorted((norm(sub(p, m)) - r, k) for k, (m, r, _, _, _) in enumerate(spheres))
        best = math.inf
        for lb, k in order:
            if lb >= best:
                break
            _, _, a, b, c = spheres[k]
            best = min(best, norm(sub(p, closest_on_triangle(p, a, b, c))))
        worst = max(worst, best)
        total += best
    return worst, total / len(points)


def shape_quality(a, b, c):
    s = sum(dot(e, e) for e in (sub(b, a), sub(c, b), sub(a, c)))
    return 0.0 if s == 0 else 4.0 * math.sqrt(3.0) * triangle_area(a, b, c) / s


def weld(positions, faces):
    """Merge equal positions (for meshes split per corner) and re-index the faces."""
    index, pos = {}, []
    remap = []
    for p in positions:
        key = tuple(p)
        if key not in index:
            index[key] = len(pos)
            pos.append(key)
        remap.append(index[key])
    return pos, [tuple(remap[i] for i in f) for f in faces]


# --------------------------------------------------------------------------- checks

EXPECT = {
    # name: (vertices, triangles, closed, outward, extra checks)
    "box.obj": (8, 12, True, True, ()),
    "bunny.obj": (1839, 3674, True, True, ()),
    "bunny_409.obj": (409, 814, True, True, ("decimals6",)),
    "teapot.obj": (792, 992, False, None, ()),
    "uv_sphere.obj": (482, 960, True, True, ("normals", "unit", "uv")),
    "torus.obj": (1152, 2304, True, True, ("normals", "uv")),
    "quad_uv.obj": (4, 2, False, None, ("normals", "uv")),
    "icosphere.obj": (642, 1280, True, True, ("unit",)),
}


class Report:
    def __init__(self):
        self.failures = 0

    def check(self, ok, what):
        if not ok:
            self.failures += 1
            print("    FAIL: " + what)
        return ok


def check_obj(rep, path, expect):
    name = os.path.basename(path)
    v, vt, vn, fc = read_obj(path)
    faces = [tuple(c[0] for c in f) for f in fc]
    nv, nt, closed, outward, extra = expect
    er = edge_report(faces)
    areas = [triangle_area(v[a], v[b], v[c]) for a, b, c in faces]
    vol = signed_volume(v, faces)
    used = {i for f in faces for i in f}
    lo, hi = bbox(v)
    print("  %-16s v %5d  vt %5d  vn %5d  triangles %5d  signed volume %+.6g  min area %.3g"
          % (name, len(v), len(vt), len(vn), len(faces), vol, min(areas)))
    print("  %-16s bbox (%.4g %.4g %.4g)..(%.4g %.4g %.4g)  edges %d, border %d, non-manifold %d, "
          "inconsistent %d, duplicate faces %d, unused vertices %d"
          % ("", lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], er["edges"], er["boundary"],
             er["nonmanifold"], er["inconsistent"], er["duplicate_faces"], len(v) - len(used)))
    rep.check(len(v) == nv and len(faces) == nt,
              "%s: expected %d vertices / %d triangles" % (name, nv, nt))
    rep.check(all(len(set(f)) == 3 for f in faces), "%s: face repeating a vertex" % name)
    rep.check(min(areas) > 0.0, "%s: zero-area triangle" % name)
    rep.check(er["duplicate_faces"] == 0 and er["nonmanifold"] == 0, "%s: duplicate / non-manifold" % name)
    rep.check(len(used) == len(v), "%s: unused vertices" % name)
    if closed:
        rep.check(er["boundary"] == 0 and er["inconsistent"] == 0, "%s: not closed and consistent" % name)
        chi = 0 if name == "torus.obj" else 2          # genus 1 for the torus, 0 otherwise
        rep.check(len(v) - er["edges"] + len(faces) == chi, "%s: Euler characteristic != %d" % (name, chi))
    if outward:
        rep.check(vol > 0, "%s: signed volume not positive" % name)
    if "normals" in extra:
        worst = 1.0
        for f in fc:
            n = face_normal(v[f[0][0]], v[f[1][0]], v[f[2][0]])
            for c in f:
                m = vn[c[2]]
                worst = min(worst, dot(n, m) / (norm(n) * norm(m)))
        rep.check(all(abs(norm(m) - 1.0) < 1e-5 for m in vn), "%s: vn not unit" % name)
        rep.check(worst > 0.0, "%s: a vn points against its face's winding" % name)
        print("  %-16s min cos(face normal, vn) %.4f" % ("", worst))
    if "uv" in extra:
        rep.check(all(0.0 <= a <= 1.0 and 0.0 <= b <= 1.0 for a, b in vt), "%s: vt outside [0,1]" % name)
        # texture must not be mirrored: winding in uv agrees with winding in 3D (both CCW)
        bad = 0
        for f in fc:
            (a, b, c) = (vt[k[1]] for k in f)
            if (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0:
                bad += 1
        rep.check(bad == 0, "%s: %d faces with uv winding clockwise (mirrored or degenerate)" % (name, bad))
    if "unit" in extra:
        dev = max(abs(norm(p) - 1.0) for p in v)
        print("  %-16s max | |v| - 1 | = %.3g" % ("", dev))
        rep.check(dev < 1e-5, "%s: vertices not on the unit sphere" % name)
    if "decimals6" in extra:
        with open(path) as f:
            ok = all(len(tok.split(".")[1]) == 6 for line in f if line.startswith("v ")
                     for tok in line.split()[1:])
        rep.check(ok, "%s: v not written with 6 decimals" % name)
    return v, faces


def check_bunny_409(rep, full, simp):
    (pf, ff), (ps, fs) = full, simp
    q = [shape_quality(ps[a], ps[b], ps[c]) for a, b, c in fs]
    areas = [triangle_area(ps[a], ps[b], ps[c]) for a, b, c in fs]
    # dihedral check: no neighbouring faces folded onto each other
    fn = [face_normal(ps[a], ps[b], ps[c]) for a, b, c in fs]
    edge_faces = {}
    for i, f in enumerate(fs):
        for k in range(3):
            e = tuple(sorted((f[k], f[(k + 1) % 3])))
            edge_faces.setdefault(e, []).append(i)
    min_cos = min(dot(fn[i], fn[j]) / (norm(fn[i]) * norm(fn[j])) for i, j in edge_faces.values())
    lo, hi = bbox(pf)
    diag = norm(sub(hi, lo))
    d1max, d1mean = points_to_surface(pf, ps, fs)
    d2max, d2mean = points_to_surface(ps, pf, ff)
    vol_f, vol_s = signed_volume(pf, ff), signed_volume(ps, fs)
    print("  bunny_409 vs bunny: min area %.4g (largest %.4g), min shape quality %.3f (median %.3f),"
          % (min(areas), max(areas), min(q), sorted(q)[len(q) // 2]))
    print("    smallest cos between neighbouring face normals %.3f (%.1f deg fold), "
          "volume %.4f vs %.4f (%+.2f %%)"
          % (min_cos, math.degrees(math.acos(max(-1.0, min(1.0, min_cos)))), vol_s, vol_f,
             100.0 * (vol_s - vol_f) / vol_f))
    print("    distance bunny -> bunny_409 max %.4f mean %.4f, bunny_409 -> bunny max %.4f mean %.4f "
          "(bbox diagonal %.3f: max %.2f %%)"
          % (d1max, d1mean, d2max, d2mean, diag, 100.0 * max(d1max, d2max) / diag))
    rep.check(min_cos > -0.5, "bunny_409: neighbouring faces folded over")
    rep.check(max(d1max, d2max) < 0.05 * diag, "bunny_409: too far from bunny.obj")


CUBE_HEADER = [
    "ply", None, "comment raylab generated", "comment TextureFile checker.png",
    "element vertex 24", "property float x", "property float y", "property float z",
    "property float nx", "property float ny", "property float nz", "element face 12",
    "property list uchar int vertex_indices", "property list uchar float texcoord", "end_header",
]


def check_plys(rep, folder):
    meshes = {}
    for name, fmt in (("textured_cube.ply", "binary_little_endian"),
                      ("textured_cube_ascii.ply", "ascii"),
                      ("textured_cube_be.ply", "binary_big_endian")):
        header, el = read_ply(os.path.join(folder, name))
        want = list(CUBE_HEADER)
        want[1] = "format %s 1.0" % fmt
        rep.check(header == want, "%s: header differs from the required structure" % name)
        verts = [tuple(r[:6]) for r in el["vertex"]]
        faces = [(tuple(r[0]), tuple(r[1])) for r in el["face"]]
        meshes[name] = (verts, faces)
        pos = [vv[:3] for vv in verts]
        rep.check(all(all(math.isfinite(x) for x in vv) for vv in verts), "%s: non-finite" % name)
        rep.check(all(len(i) == 3 and all(0 <= k < len(verts) for k in i) for i, _ in faces),
                  "%s: face not a triangle or index out of range" % name)
        rep.check(all(len(t) == 6 and all(0.0 <= x <= 1.0 for x in t) for _, t in faces),
                  "%s: texcoord list not 6 values in [0,1]" % name)
        ok_n = all(dot(face_normal(pos[i[0]], pos[i[1]], pos[i[2]]), verts[k][3:]) > 0 for i, _ in faces for k in i)
        rep.check(ok_n, "%s: vertex normals disagree with the winding" % name)
        ok_uv = all((t[2] - t[0]) * (t[5] - t[1]) - (t[3] - t[1]) * (t[4] - t[0]) > 0 for _, t in faces)
        rep.check(ok_uv, "%s: texture mirrored on some face" % name)
        wp, wf = weld(pos, [i for i, _ in faces])
        er = edge_report(wf)
        vol = signed_volume(wp, wf)
        rep.check(er["boundary"] == 0 and er["inconsistent"] == 0 and vol > 0,
                  "%s: welded cube not closed/outward" % name)
        print("  %-24s %-20s vertices %d, triangles %d, welded %d, signed volume %+.4g"
              % (name, fmt, len(verts), len(faces), len(wp), vol))
    base = meshes["textured_cube.ply"]
    for name, m in meshes.items():
        rep.check(m == base, "%s: differs from textured_cube.ply" % name)


def check_png(rep, folder):
    w, h, rows = read_png(os.path.join(folder, "checker.png"))

    def px(u, v):   # u right, v up, in [0,1)
        x, y = int(u * w), h - 1 - int(v * h)
        return tuple(rows[y][3 * x:3 * x + 3])

    rep.check((w, h) == (256, 256), "checker.png: not 256x256")
    rep.check(px(0.03, 0.03) == (0, 0, 255), "checker.png: no blue marker at (u,v)=(0,0)")
    # same checker parity, far apart: red must grow with u, green with v
    a, b, c = px(0.2, 0.2), px(0.95, 0.2), px(0.2, 0.95)
    rep.check(b[0] > a[0] and abs(b[1] - a[1]) <= 2, "checker.png: red does not grow with u")
    rep.check(c[1] > a[1] and abs(c[0] - a[0]) <= 2, "checker.png: green does not grow with v")
    d = px(0.2 + 0.125, 0.2)
    rep.check(sum(d) < sum(a) * 0.7, "checker.png: no checkerboard")
    print("  checker.png              %dx%d RGB, (0,0) marker %s, samples %s %s %s" % (w, h, px(0.03, 0.03), a, b, c))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    folder = argv[0] if argv else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    rep = Report()
    print("checking %s" % folder)
    loaded = {}
    for name in sorted(EXPECT):
        try:
            loaded[name] = check_obj(rep, os.path.join(folder, name), EXPECT[name])
        except (Failed, ValueError, OSError) as e:
            rep.check(False, "%s: %s" % (name, e))
    if "bunny.obj" in loaded and "bunny_409.obj" in loaded:
        check_bunny_409(rep, loaded["bunny.obj"], loaded["bunny_409.obj"])
    try:
        check_plys(rep, folder)
    except (Failed, ValueError, OSError, KeyError, struct.error) as e:
        rep.check(False, "PLY: %s" % e)
    try:
        check_png(rep, folder)
    except (Failed, ValueError, OSError, zlib.error) as e:
        rep.check(False, "PNG: %s" % e)
    total = sum(os.path.getsize(os.path.join(folder, n)) for n in os.listdir(folder)
                if os.path.isfile(os.path.join(folder, n)))
    print("  files in %s: %d bytes in all" % (folder, total))
    print("all checks passed" if rep.failures == 0 else "%d check(s) FAILED" % rep.failures)
    return 0 if rep.failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())

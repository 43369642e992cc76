"""Small helpers shared by the raylab model scripts (Python 3 standard library only).

Number formatting, OBJ writing, reading the npm mesh packages and a few
geometry measures used both when making and when checking the meshes.
"""

import hashlib
import json
import math
import os
import re

# --------------------------------------------------------------------------- numbers


def fmt_fixed(x, decimals=6):
    """Fixed-point text with `decimals` digits; never writes '-0.000000'."""
    s = "%.*f" % (decimals, x)
    if s.startswith("-") and float(s) == 0.0:
        s = s[1:]
    return s


def fmt_lossless(x, min_decimals=6):
    """Shortest fixed-point text (at least `min_decimals` digits) that reads back as x exactly."""
    if not math.isfinite(x):
        raise ValueError("non-finite coordinate %r" % (x,))
    for d in range(min_decimals, 40):
        s = fmt_fixed(x, d)
        if float(s) == x:
            return s
    raise ValueError("cannot format %r losslessly" % (x,))


# --------------------------------------------------------------------------- files


def write_bytes_if_changed(path, data):
    """Write `data` to `path`; return True if the file content changed."""
    old = None
    if os.path.exists(path):
        with open(path, "rb") as f:
            old = f.read()
    if old == data:
        return False
    tmp = path + ".part"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)
    return True


def obj_text(positions, faces, header=(), fmt=fmt_fixed):
    """OBJ text: optional '# ' comment lines, then 'v x y z' lines, then 1-based 'f a b c' lines."""
    out = []
    for line in header:
        out.append("# " + line if line else "#")
    for p in positions:
        out.append("v %s %s %s" % (fmt(p[0]), fmt(p[1]), fmt(p[2])))
    for f in faces:
        out.append("f " + " ".join(str(i + 1) for i in f))
    return "\n".join(out) + "\n"


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        h.update(f.read())
    return h.hexdigest()


# --------------------------------------------------------------------------- npm packages

_EXPORT = re.compile(r"exports\.([A-Za-z_]\w*)\s*=")


def read_npm_mesh(js_path):
    """Read a CommonJS module of the form `exports.positions=[[x,y,z],...];exports.cells=[[i,j,k],...]`.

    The arrays are JSON, so they are parsed with json (no JavaScript is run).
    Returns (positions as lists of 3 floats, cells as lists of 0-based ints).
    """
    with open(js_path, "r", encoding="utf-8") as f:
        text = f.read()
    parts = _EXPORT.split(text)
    if parts[0].strip():
        raise ValueError("%s: unexpected text before the first export" % js_path)
    exports = {}
    for i in range(1, len(parts), 2):
        body = parts[i + 1].strip()
        if body.endswith(";"):
            body = body[:-1]
        exports[parts[i]] = json.loads(body)
    if "positions" not in exports or "cells" not in exports:
        raise ValueError("%s: needs exports.positions and exports.cells" % js_path)
    positions = []
    for p in exports["positions"]:
        if len(p) != 3:
            raise ValueError("%s: position with %d components" % (js_path, len(p)))
        q = [float(c) for c in p]
        if not all(math.isfinite(c) for c in q):
            raise ValueError("%s: non-finite position %r" % (js_path, p))
        positions.append(q)
    cells = []
    n = len(positions)
    for c in exports["cells"]:
        if len(c) != 3 or not all(isinstance(i, int) for i in c):
            raise ValueError("%s: cell %r is not a triangle of integer indices" % (js_path, c))
        if not all(0 <= i < n for i in c):
            raise ValueError("%s: cell %r has an index out of range 0..%d" % (js_path, c, n - 1))
        cells.append(list(c))
    return positions, cells


# --------------------------------------------------------------------------- geometry


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def face_normal(p0, p1, p2):
    """Unnormalised (v1 - v0) x (v2 - v0): length is twice the area."""
    return cross(sub(p1, p0), sub(p2, p0))


def signed_volume(positions, faces):
    """Sum of dot(v0, cross(v1, v2)) / 6: positive for a closed mesh with outward (CCW) faces."""
    s = 0.0
    for a, b, c in faces:
        s += dot(positions[a], cross(positions[b], positions[c]))
    return s / 6.0


def triangle_area(p0, p1, p2):
    return 0.5 * norm(face_normal(p0, p1, p2))


def bbox(positions):
    lo = [min(p[k] for p in positions) for k in range(3)]
    hi = [max(p[k] for p in positions) for k in range(3)]
    return lo, hi


def edge_report(faces):
    """Counts about the edges of a triangle list.

    Returns a dict: 'edges' (undirected), 'boundary' (used once), 'nonmanifold' (used 3+ times),
    'inconsistent' (an interior edge whose two faces run it the same way),
    'duplicate_faces' (same vertex set twice).
    """
    directed = {}
    undirected = {}
    for f in faces:
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            directed[(a, b)] = directed.get((a, b), 0) + 1
            key = (a, b) if a < b else (b, a)
            undirected[key] = undirected.get(key, 0) + 1
    inconsistent = 0
    for (a, b), n in undirected.items():
        if n == 2 and (directed.get((a, b), 0) != 1 or directed.get((b, a), 0) != 1):
            inconsistent += 1
    seen = set()
    dup = 0
    for f in faces:
        key = tuple(sorted(f))
        if key in seen:
            dup += 1
        seen.add(key)
    return {
        "edges": len(undirected),
        "boundary": sum(1 for n in undirected.values() if n == 1),
        "nonmanifold": sum(1 for n in undirected.values() if n > 2),
        "inconsistent": inconsistent,
        "duplicate_faces": dup,
    }

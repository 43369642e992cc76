#!/usr/bin/env python3
"""Make every file in raylab's models/ folder, deterministically (byte for byte).

    python3 models/tools/make_models.py                       # runs `npm pack` into a temp dir
    python3 models/tools/make_models.py --bunny DIR --teapot DIR   # already unpacked packages

DIR is the unpacked npm package (the folder holding package.json, i.e. the `package/`
folder of the tarball). Without --bunny/--teapot the script runs
`npm pack bunny@1.0.1 teapot@1.0.0` in a temporary directory, unpacks the tarballs there
and deletes them afterwards; nothing is downloaded into the repository.
The input files are checked against their SHA-256 before use.

Python 3 standard library only. After writing, the files are checked with check_models.py.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
import time

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import meshlib  # noqa: E402
import procedural  # noqa: E402
import qem  # noqa: E402
import check_models  # noqa: E402

MODELS = os.path.dirname(HERE)

PACKAGES = {
    "bunny": {"version": "1.0.1", "main": "index.js",
              "sha256": "4c428649f2cabf3c11a0225f58367c503d181b7e2a59223a610c88a5308412b3"},
    "teapot": {"version": "1.0.0", "main": "teapot.js",
               "sha256": "de50e3911a8ee1f2995a5187cc61e041bb3ba7265ad455d54a280fdad1fbffd9"},
}

BUNNY_409_VERTICES = 409

# The handout's box.obj listing, verbatim.
BOX_OBJ = """v 0.500000 0.500000 0.500000
v -0.500000 0.500000 0.500000
v 0.500000 -0.500000 0.500000
v -0.500000 -0.500000 0.500000
v 0.500000 0.500000 -0.500000
v -0.500000 0.500000 -0.500000
v 0.500000 -0.500000 -0.500000
v -0.500000 -0.500000 -0.500000
f 1 2 3
f 4 3 2
f 1 3 5
f 7 5 3
f 1 5 2
f 6 2 5
f 8 6 7
f 5 7 6
f 8 7 4
f 3 4 7
f 8 4 6
f 2 6 4
"""


def log(msg):
    print(msg, flush=True)


def npm_pack(workdir):
    """Fetch and unpack both packages into workdir; return {name: package dir}."""
    specs = ["%s@%s" % (n, PACKAGES[n]["version"]) for n in sorted(PACKAGES)]
    npm = shutil.which("npm")
    if npm is None:
        sys.exit("make_models: npm not found; install it or pass --bunny/--teapot")
    subprocess.run([npm, "pack", "--silent"] + specs, cwd=workdir, check=True,
                   stdout=subprocess.DEVNULL)
    dirs = {}
    for n in sorted(PACKAGES):
        tgz = os.path.join(workdir, "%s-%s.tgz" % (n, PACKAGES[n]["version"]))
        dest = os.path.join(workdir, n)
        os.makedirs(dest)
        with tarfile.open(tgz, "r:gz") as t:
            for m in t.getmembers():
                if not m.isfile() or m.name.startswith("/") or ".." in m.name.split("/"):
                    continue
                t.extract(m, dest)
        dirs[n] = os.path.join(dest, "package")
    return dirs


def package_mesh(name, pkg_dir):
    js = os.path.join(pkg_dir, PACKAGES[name]["main"])
    got = meshlib.sha256_file(js)
    if got != PACKAGES[name]["sha256"]:
        sys.exit("make_models: %s has SHA-256 %s, expected %s (not %s@%s?)"
                 % (js, got, PACKAGES[name]["sha256"], name, PACKAGES[name]["version"]))
    return meshlib.read_npm_mesh(js)


class Writer:
    def __init__(self, out_dir):
        self.out = out_dir
        self.written = []

    def put(self, name, data):
        if isinstance(data, str):
            data = data.encode("ascii")
        changed = meshlib.write_bytes_if_changed(os.path.join(self.out, name), data)
        self.written.append(name)
        log("  %-26s %8d bytes%s" % (name, len(data), "" if changed else " (unchanged)"))


def make_box(w):
    w.put("box.obj", BOX_OBJ)


def make_bunny(w, pkg_dir):
    pos, faces = package_mesh("bunny", pkg_dir)
    vol = meshlib.signed_volume(pos, faces)
    flipped = vol < 0
    if flipped:
        faces = [[f[0], f[2], f[1]] for f in faces]
        vol = -vol
    log("  bunny: %d vertices, %d triangles, signed volume %+.6f%s"
        % (len(pos), len(faces), vol, " (faces flipped)" if flipped else " (as shipped)"))
    header = [
        "raylab: the Stanford bunny from the npm package bunny@%s (public domain)" % PACKAGES["bunny"]["version"],
        "%d vertices, %d triangles, 0-based cells written 1-based%s"
        % (len(pos), len(faces), "; every face flipped to face outwards" if flipped else ""),
        "made by models/tools/make_models.py",
    ]
    w.put("bunny.obj", meshlib.obj_text(pos, faces, header, fmt=meshlib.fmt_lossless))
    return pos, faces


def make_bunny_409(w, pos, faces):
    t0 = time.time()
    p, f, stats = qem.simplify(pos, faces, BUNNY_409_VERTICES)
    # what is written is what must be clean: round first, then check the rounded mesh
    p = [tuple(float(meshlib.fmt_fixed(c)) for c in q) for q in p]
    log("  bunny_409: %d -> %d vertices, %d triangles, %d collapses in %.2f s"
        % (len(pos), len(p), len(f), stats["collapses"], time.time() - t0))
    header = [
        "raylab: bunny.obj (npm bunny@%s, public domain) simplified to %d vertices"
        % (PACKAGES["bunny"]["version"], len(p)),
        "by quadric-error-metric edge collapse (Garland & Heckbert 1997), models/tools/qem.py",
        "%d vertices, %d triangles" % (len(p), len(f)),
    ]
    w.put("bunny_409.obj", meshlib.obj_text(p, f, header))


def make_teapot(w, pkg_dir):
    pos, faces = package_mesh("teapot", pkg_dir)
    header = [
        "raylab: the Utah teapot (Martin Newell, 1975) from the npm package teapot@%s (public domain)"
        % PACKAGES["teapot"]["version"],
        "%d vertices, %d triangles, converted as shipped: not closed, orientation not repaired"
        % (len(pos), len(faces)),
        "made by models/tools/make_models.py",
    ]
    w.put("teapot.obj", meshlib.obj_text(pos, faces, header, fmt=meshlib.fmt_lossless))


def make_procedural(w):
    pos, tex, nrm, faces = procedural.uv_sphere(32, 16)
    w.put("uv_sphere.obj", procedural.obj_text_full(pos, tex, nrm, faces, [
        "raylab: unit UV sphere at the origin, poles on the y axis, 32 segments x 16 rings",
        "u = longitude / 2pi (u = 0.5 faces +z, grows to the right seen from outside), v = latitude (0 south, 1 north)",
        "%d vertices, %d texcoords, %d normals, %d triangles; made by models/tools/make_models.py"
        % (len(pos), len(tex), len(nrm), len(faces))]))

    pos, tex, nrm, faces = procedural.torus(1.0, 0.35, 48, 24)
    w.put("torus.obj", procedural.obj_text_full(pos, tex, nrm, faces, [
        "raylab: torus around the y axis, major radius 1, minor radius 0.35, 48 x 24",
        "u = angle around y / 2pi (0.5 faces +z), v = angle around the tube / 2pi (0 on the inner equator, 0.5 on the outer)",
        "%d vertices, %d texcoords, %d normals, %d triangles; made by models/tools/make_models.py"
        % (len(pos), len(tex), len(nrm), len(faces))]))

    pos, tex, nrm, faces = procedural.quad_uv()
    w.put("quad_uv.obj", procedural.obj_text_full(pos, tex, nrm, faces, [
        "raylab: square [-1,1]^2 in the xy-plane (z = 0), normal +z, UV (0,0) at (-1,-1), (1,1) at (1,1)",
        "made by models/tools/make_models.py"]))

    pos, faces = procedural.icosphere(3)
    w.put("icosphere.obj", procedural.obj_text_full(pos, [], [], [tuple((v, 0, 0) for v in f) for f in faces], [
        "raylab: icosahedron subdivided 3 times, vertices on the unit sphere (9 decimals), positions only",
        "%d vertices, %d triangles; made by models/tools/make_models.py" % (len(pos), len(faces))],
        decimals=9))

    verts, tris = procedural.textured_cube(0.5)
    for name, fmt in (("textured_cube.ply", "binary_little_endian"),
                      ("textured_cube_ascii.ply", "ascii"),
                      ("textured_cube_be.ply", "binary_big_endian")):
        w.put(name, procedural.ply_bytes(verts, tris, fmt, texture="checker.png"))

    rows = procedural.checker_pixels(256, 8)
    w.put("checker.png", procedural.png_bytes(rows, 256, 256))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bunny", help="unpacked npm package bunny@1.0.1 (folder with index.js)")
    ap.add_argument("--teapot", help="unpacked npm package teapot@1.0.0 (folder with teapot.js)")
    ap.add_argument("--out", default=MODELS, help="output folder (default: models/)")
    ap.add_argument("--no-check", action="store_true", help="skip check_models.py afterwards")
    args = ap.parse_args(argv)
    if bool(args.bunny) != bool(args.teapot):
        ap.error("give both --bunny and --teapot, or neither (then npm pack is run)")
    os.makedirs(args.out, exist_ok=True)
    t_start = time.time()
    tmp = None
    try:
        if args.bunny:
            dirs = {"bunny": args.bunny, "teapot": args.teapot}
        else:
            tmp = tempfile.mkdtemp(prefix="raylab-npm-")
            log("npm pack bunny@%s teapot@%s into %s"
                % (PACKAGES["bunny"]["version"], PACKAGES["teapot"]["version"], tmp))
            dirs = npm_pack(tmp)
        w = Writer(args.out)
        log("writing to %s" % args.out)
        make_box(w)
        pos, faces = make_bunny(w, dirs["bunny"])
        make_bunny_409(w, pos, faces)
        make_teapot(w, dirs["teapot"])
        make_procedural(w)
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    log("generated %d files in %.2f s" % (len(w.written), time.time() - t_start))
    if not args.no_check:
        rc = check_models.main([args.out])
        if rc:
            return rc
    return 0


if __name__ == "__main__":
    sys.exit(main())

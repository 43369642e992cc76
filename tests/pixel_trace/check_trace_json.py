#!/usr/bin/env python3
"""raytracer --pixel X,Y --json checked against docs/pixel-trace.schema.json.

  check_trace_json.py SCHEMA SCENES_DIR RAYTRACER_SOLUTION RAYTRACER_NAN_NORMAL

Each trace must be valid by the schema; the layers scene's camera ray is also checked
against its geometry worked out by hand (the near quad at z = 0 seen from z = 3), and
the NaN-normal implementation's trace must hold a normal_not_finite finding with its
non-finite numbers written as null.
"""
import json
import os
import subprocess
import sys

import jsonschema


def trace(raytracer, scene, pixel, lang="en"):
    env = dict(os.environ, RAYLAB_LANG=lang)
    out = subprocess.run([raytracer, scene, "--pixel", pixel, "--json"], env=env, check=True,
                         stdout=subprocess.PIPE, timeout=60).stdout
    return json.loads(out.decode("utf-8"))


def check_layers(t):
    """Pixel (8, 8) of layers.cfg: the camera at (0, 0, 3) looks down -z; the sphere is
    off this ray, so the mesh (object 1) is asked for (0, inf) and its exact nearest hit
    is the near quad (triangles 2 and 3, z = 0) at t = 3 / -d.z, the far quads (z = -1,
    z = -2) behind it at 4 / -d.z and 5 / -d.z."""
    ray = t["rays"][0]
    assert ray["kind"] == "camera" and ray["parent"] is None and ray["tmin"] == 0 and ray["tmax"] is None
    assert ray["origin"] == [0, 0, 3], ray["origin"]
    dz = ray["direction"][2]
    mesh = ray["objects"][1]
    assert mesh["type"] == "triangle_mesh" and mesh["hit"], mesh
    hits = {h["triangle"]: h["t"] for h in mesh["exact"]["hits"]}
    assert len(hits) == 3, hits
    for tri, t_expected in hits.items():
        depth = {0: 4, 1: 4, 2: 3, 3: 3, 4: 5, 5: 5}[tri]
        assert abs(t_expected - depth / -dz) < 1e-12, (tri, t_expected, depth / -dz)
    nearest = mesh["exact"]["nearest"]
    assert nearest["hit"]["triangle"] in (2, 3), nearest
    assert abs(sum(nearest["hit"]["barycentric"]) - 1) < 1e-12
    assert all(v[2] == 0 for v in nearest["triangle"]["vertices"])
    record = mesh["record"]
    assert abs(record["t"] - 3 / -dz) < 1e-12 and abs(record["position"][2]) < 1e-12, record
    assert record["normal"] == [0, 0, 1] and record["normal_length"] == 1, record
    assert t["findings"] == [], t["findings"]
    # The light at (0, 0, 2) is in front: one shadow ray from the hit, nothing blocks it.
    shadows = [r for r in t["rays"] if r["kind"] == "shadow"]
    assert len(shadows) == 1 and shadows[0]["parent"] == 0 and not shadows[0]["blocked"], shadows


def main():
    schema_path, scenes, solution, nan_normal = sys.argv[1:5]
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    cases = [
        (solution, "layers.cfg", "8,8", "en"),
        (solution, "layers.cfg", "8,8", "ja"),
        (solution, "shadow.cfg", "8,12", "en"),
        (solution, "mirror.cfg", "8,8", "en"),
        (solution, "tent.cfg", "8,8", "ja"),
        (nan_normal, "tent.cfg", "8,8", "ja"),
    ]
    traces = {}
    for raytracer, scene, pixel, lang in cases:
        t = trace(raytracer, os.path.join(scenes, scene), pixel, lang)
        validator.validate(t)
        assert t["language"] == lang
        traces[(raytracer, scene, lang)] = t
    check_layers(traces[(solution, "layers.cfg", "en")])
    bounces = [r for r in traces[(solution, "mirror.cfg", "en")]["rays"] if r["kind"] == "bounce"]
    assert bounces and bounces[0]["depth"] == 1 and bounces[0]["parent"] == 0, bounces
    nan = traces[(nan_normal, "tent.cfg", "ja")]
    kinds = {f["kind"] for f in nan["findings"]}
    assert "normal_not_finite" in kinds, kinds
    assert nan["rays"][0]["objects"][0]["record"]["normal"] == [None, None, None]
    assert any("Triangle::hit" in f["message"] and "法線" in f["message"] for f in nan["findings"])
    print("check_trace_json: %d traces valid by %s" % (len(cases), os.path.basename(schema_path)))


if __name__ == "__main__":
    main()

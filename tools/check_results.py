#!/usr/bin/env python3
"""Checks a grading package's results file: valid against our JSON Schema of the platform
(grader/schemas/, with Debian's python3-jsonschema), and its score as expected.

  check_results.py FORMAT FILE EXPECT [--reason TEXT] [--images] [--max-bytes N]

FORMAT: gradescope | prairielearn | autolab (FILE is then the whole output; its last line
is the autoresult). EXPECT: full (100 %), low (at most 10 %), between (more than 10 %,
less than 100 %), failed (0, not graded, and --reason in the feedback). --images: a
test carries PNG images (at least 3: a failing scene's reference, submission and
difference), each decoded here (signature, IHDR, zlib, the scanlines' length).
--max-bytes: the file is smaller. Exit status 0 when all holds; else 1 and what did not.
"""
import argparse
import base64
import json
import os
import struct
import sys
import zlib

import jsonschema

HERE = os.path.dirname(os.path.abspath(__file__))
SCHEMAS = {
    "gradescope": "gradescope-results.schema.json",
    "prairielearn": "prairielearn-results.schema.json",
    "autolab": "autolab-autoresult.schema.json",
}


def decode_png(data):
    """(width, height) of an 8-bit RGB PNG whose pixel data inflates to its full size."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("no PNG signature")
    at, idat, size = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if zlib.crc32(kind + body) != struct.unpack(">I", data[at + 8 + length:at + 12 + length])[0]:
            raise ValueError("bad CRC in " + kind.decode("latin-1"))
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour != 2:
                raise ValueError("not 8-bit RGB")
            size = (w, h)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    if size is None:
        raise ValueError("no IHDR")
    pixels = zlib.decompress(idat)
    if len(pixels) != size[1] * (1 + 3 * size[0]):
        raise ValueError("pixel data of the wrong length")
    return size


def main():
    p = argparse.ArgumentParser()
    p.add_argument("format", choices=SCHEMAS)
    p.add_argument("file")
    p.add_argument("expect", choices=["full", "low", "between", "failed"])
    p.add_argument("--reason", default="")
    p.add_argument("--images", action="store_true")
    p.add_argument("--max-bytes", type=int, default=0)
    a = p.parse_args()
    problems = []

    with open(a.file, "rb") as f:
        raw = f.read()
    text = raw.decode("utf-8")
    if a.format == "autolab":
        lines = text.rstrip("\n").split("\n")
        doc, feedback = json.loads(lines[-1]), "\n".join(lines[:-1])
    else:
        doc = json.loads(text)
        feedback = json.dumps(doc, ensure_ascii=False)
    with open(os.path.join(HERE, "..", "grader", "schemas", SCHEMAS[a.format])) as f:
        schema = json.load(f)
    try:
        jsonschema.validate(doc, schema)
    except jsonschema.ValidationError as e:
        problems.append("not valid against %s: %s" % (SCHEMAS[a.format], e.message))

    if a.format == "gradescope":
        fraction = doc["score"] / doc.get("max_score", 100)
    elif a.format == "prairielearn":
        fraction = doc["score"]
        if doc["gradable"] != (a.expect != "failed"):
            problems.append("gradable is %s" % doc["gradable"])
    else:
        fraction = sum(doc["scores"].values()) / 100.0
    checks = {
        "full": abs(fraction - 1) < 1e-6,
        "low": fraction <= 0.10,
        "between": 0.10 < fraction < 1 - 1e-6,
        "failed": fraction == 0 and a.reason in feedback,
    }
    if not checks[a.expect]:
        problems.append("score %.4f of full marks is not '%s'%s" %
                        (fraction, a.expect, " with the reason %r" % a.reason if a.reason else ""))

    if a.images:
        images = [img for t in doc.get("tests", []) for img in t.get("images", [])]
        if len(images) < 3:
            problems.append("%d images, not 3 or more" % len(images))
        for img in images:
            try:
                decode_png(base64.b64decode(img["url"].split(",", 1)[1], validate=True))
            except (ValueError, zlib.error, struct.error) as e:
                problems.append("image %r does not decode: %s" % (img["label"], e))
    if a.max_bytes and len(raw) >= a.max_bytes:
        problems.append("%d bytes, not under %d" % (len(raw), a.max_bytes))

    for problem in problems:
        print("%s: %s" % (a.file, problem), file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

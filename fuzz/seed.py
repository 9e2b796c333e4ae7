#!/usr/bin/env python3
"""Builds the seed corpora of the fuzz targets in fuzz/seeds/<target>/.

Reproducible: the same repository (and corpus folder) gives the same
files, named by content hash. Sources:

* tests/bad/ (the malformed-input regressions, tendon and transmission
  rule files), examples/, tests/fixtures/, tests/xacro/;
* a corpus folder of real robots (the ros2_control demos), given with
  --corpus DIR (optional);
* tests/data/xacro_eval_cases.jsonl for expressions.

Files larger than --max-size bytes are left out, and each target keeps at
most --max-files seeds (smallest first), so the committed set stays small.
Grow a corpus by running the fuzzers (new inputs go to fuzz/corpus/<target>,
which is not committed) and `cargo fuzz cmin`; copy only a few hand-picked
inputs back into fuzz/seeds.
"""

import argparse
import hashlib
import json
import random
import re
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SEP = b"\x1e"


def files(*globs):
    out = []
    for g in globs:
        out.extend(sorted(p for p in ROOT.glob(g) if p.is_file()))
    return out


def put(seeds, data):
    seeds[hashlib.sha1(data).hexdigest()[:16]] = data


def xacro_records(main, pkgroots):
    """The main file plus the files it includes (recursively), as the
    xacro_expand record format: main, then PATH\\nTEXT records."""
    records = []
    seen = set()
    base = main.parent
    todo = [main]
    while todo:
        f = todo.pop()
        text = f.read_text(errors="replace")
        for spec in re.findall(r'filename="([^"]+)"', text) + re.findall(
            r"load_yaml\('([^']+)'\)", text
        ):
            m = re.match(r"\$\(find ([A-Za-z0-9_]+)\)/(.*)", spec)
            if m and m.group(1) in pkgroots:
                target = pkgroots[m.group(1)] / m.group(2)
                rel = f"{m.group(1)}/{m.group(2)}"
            elif "$" not in spec and "*" not in spec:
                target = f.parent / spec
                try:
                    rel = str(target.resolve().relative_to(base.resolve()))
                except ValueError:
                    continue
            else:
                continue
            if target.is_file() and target not in seen:
                seen.add(target)
                records.append((rel, target))
                if target.suffix == ".xacro":
                    todo.append(target)
    data = main.read_bytes()
    for rel, target in records:
        data += SEP + rel.encode() + b"\n" + target.read_bytes()
    args = main.with_suffix(".args")
    if args.is_file():
        for line in args.read_text().split():
            if ":=" in line:
                data += SEP + line.encode()
    return data


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--corpus", type=Path, help="folder of real robot descriptions")
    ap.add_argument("--out", type=Path, default=ROOT / "fuzz" / "seeds")
    ap.add_argument("--max-size", type=int, default=16 * 1024)
    ap.add_argument("--max-files", type=int, default=120)
    a = ap.parse_args()

    corpus_urdf, corpus_xacro, pkgroots = [], [], {}
    if a.corpus:
        corpus_urdf = sorted(a.corpus.rglob("*.urdf"))
        corpus_xacro = sorted(a.corpus.rglob("*.urdf.xacro"))
        for px in sorted(a.corpus.rglob("package.xml")):
            m = re.search(r"<name>\s*([^<\s]+)\s*</name>", px.read_text(errors="replace"))
            if m:
                pkgroots[m.group(1)] = px.parent

    urdfs = files(
        "tests/bad/*.urdf",
        "tests/bad/*/*.urdf",
        "examples/*.urdf",
        "examples/plain/*.urdf",
        "tests/fixtures/**/*.urdf",
    ) + corpus_urdf
    tendon = files("examples/tsai-lee-*.urdf", "tests/bad/tendon/*.urdf")
    xacros = files("tests/xacro/*.xacro") + corpus_xacro

    seeds = {t: {} for t in [
        "xml_roundtrip", "urdf_read", "tendon_analysis",
        "xacro_expr", "xacro_expand", "mjcf_write"]}
    for f in urdfs + files("tests/xacro/*.xacro", "tests/xacro/inc/*.xacro"):
        put(seeds["xml_roundtrip"], f.read_bytes())
    for f in urdfs + files("tests/xacro/*.xacro"):
        put(seeds["urdf_read"], f.read_bytes())
    for f in tendon:
        put(seeds["tendon_analysis"], f.read_bytes())
    # xacro_expr: first byte 0 = eval_text, 1 = eval_expr, 3 = $(…) resolver.
    for line in (ROOT / "tests/data/xacro_eval_cases.jsonl").read_text().splitlines():
        c = json.loads(line)
        mode = {"expr": b"\x01", "text": b"\x00"}.get(c["kind"])
        if mode:
            put(seeds["xacro_expr"], mode + c["input"].encode())
    for f in files("tests/xacro/*.xacro"):
        for m in re.findall(r"\$\{[^}]*\}|\$\([^)]*\)", f.read_text(errors="replace")):
            put(seeds["xacro_expr"], (b"\x03" if m.startswith("$(") else b"\x00") + m.encode())
    for f in xacros:
        put(seeds["xacro_expand"], xacro_records(f, pkgroots))
    # mjcf_write decodes bytes with `arbitrary`: a few fixed random inputs.
    rng = random.Random(8)
    for n in [16, 64, 256, 1024, 4096]:
        for _ in range(4):
            put(seeds["mjcf_write"], bytes(rng.randrange(256) for _ in range(n)))

    for t, s in seeds.items():
        d = a.out / t
        if d.exists():
            shutil.rmtree(d)
        d.mkdir(parents=True)
        kept = sorted((v for v in s.values() if len(v) <= a.max_size), key=lambda v: (len(v), v))
        # Keep the spread: every k-th input when there are too many.
        if len(kept) > a.max_files:
            step = len(kept) / a.max_files
            kept = [kept[int(i * step)] for i in range(a.max_files)]
        for v in kept:
            (d / hashlib.sha1(v).hexdigest()[:16]).write_bytes(v)
        print(f"{t}: {len(kept)} seeds, {sum(map(len, kept))} bytes")


if __name__ == "__main__":
    main()

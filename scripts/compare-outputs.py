#!/usr/bin/env python3
"""Run every command on every input with two capstan binaries and compare the bytes.

    scripts/compare-outputs.py [--base BIN] [--new BIN] [--jobs N] [--out DIR]

BASE defaults to /work/baseline/capstan (main before a refactor), NEW to
target/release/capstan. Inputs: every .urdf/.xacro under examples/,
tests/fixtures/, tests/corpus/ and tests/bad/, the robots of
tests/corpus/robots/*.toml a second time with their xacro args and MJCF flags
(as tests/it/corpus_real.rs runs them), and the ros2_control demos of
$CAPSTAN_SHARED/corpus when it exists. Commands: lint in every format (and
--no-config), analyze in every format, graph dot and svg, convert to mjcf
(its converted meshes compared too), urdf, yaml and json, expand, analyze
with torques on every joint (the tension distribution), rule (the
list, the markdown, every code) and every subcommand's --help.

For each run the stdout, stderr and exit status of both binaries are compared
with cmp semantics (bytes). Runs from the checkout with no ROS environment,
one mesh folder at the same path for both binaries. Every difference must
match a line of scripts/compare-outputs.expected (`GLOB<TAB>why`, the why
naming the issue item that changes that output; the glob matches
`INPUT :: COMMAND [PARTS]`, PARTS being which of stdout, stderr, status and
meshes differ, as printed); the script lists every
difference, says which expectation explains it, and exits 1 when one is not
explained. The expectations cover every pair compared so far (the baseline
and the merge base before a piece of work); those a pair does not need are
listed.
"""

import argparse
import concurrent.futures as cf
import fnmatch
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

LINT = [["lint", "--color", "never", "--format", f] for f in ("human", "json", "sarif", "github", "junit")]
PER_FILE = (
    LINT
    + [["lint", "--color", "never", "--no-config", "--format", "json"]]
    + [["analyze", "--format", f] for f in ("text", "json", "yaml", "html")]
    + [["graph", "--format", f] for f in ("dot", "svg")]
    + [["convert", "--color", "never", "--to", t] for t in ("mjcf", "urdf", "yaml", "json")]
    + [["expand", "--color", "never"]]
)
SUBCOMMANDS = ["lint", "rule", "analyze", "graph", "convert", "expand"]


def inputs():
    """(name, file, extra args per command kind) for every input."""
    out = []
    for root in ("examples", "tests/fixtures", "tests/corpus", "tests/bad"):
        for p in sorted((REPO / root).rglob("*")):
            if p.suffix in (".urdf", ".xacro") and p.is_file():
                out.append((str(p.relative_to(REPO)), str(p.relative_to(REPO)), {}))
    for toml in sorted((REPO / "tests/corpus/robots").glob("*.toml")):
        spec = tomllib.loads(toml.read_text())
        args = [x for a in spec.get("args", []) for x in ("--arg", a)]
        flags = spec.get("mjcf", {}).get("flags", [])
        top = "tests/corpus/" + spec["file"]
        out.append((f"robot:{toml.stem}", top, {"args": args, "flags": flags, "xargs": spec.get("args", [])}))
    shared = os.environ.get("CAPSTAN_SHARED")
    if shared and (Path(shared) / "corpus").is_dir():
        for p in sorted((Path(shared) / "corpus").glob("*/urdf/*.urdf.xacro")):
            out.append((f"demo:{p.parent.parent.name}/{p.name}", str(p), {}))
    return out


def jobs(bin_for_rules):
    """(job name, argv without the binary, uses a mesh folder)."""
    out = []
    for name, file, extra in inputs():
        robot = name.startswith("robot:")
        for cmd in PER_FILE:
            argv = cmd + [file]
            if robot:
                if cmd[0] == "expand":
                    argv += extra["xargs"]
                else:
                    argv += extra["args"]
                if cmd[:5] == ["convert", "--color", "never", "--to", "mjcf"]:
                    argv += extra["flags"]
            out.append((f"{name} :: {' '.join(cmd)}", argv, cmd[0] == "convert"))
    out += torque_jobs(bin_for_rules)
    out.append(("rule :: list", ["rule"], False))
    out.append(("rule :: markdown", ["rule", "--format", "markdown"], False))
    listing = subprocess.run([bin_for_rules, "rule"], capture_output=True, text=True).stdout
    for line in listing.splitlines():
        code = line.split(" ", 1)[0]
        if code:
            out.append((f"rule :: {code}", ["rule", code], False))
    out.append(("help :: capstan", ["--help"], False))
    for sub in SUBCOMMANDS:
        out.append((f"help :: {sub}", [sub, "--help"], False))
    return out


def torque_jobs(binary):
    """The tension distribution: analyze with torques on every joint, for
    each input whose analysis has joints (the examples, tests/bad/tendon)."""
    out = []
    for name, file, _ in inputs():
        if not (name.startswith("examples/") or name.startswith("tests/bad/tendon/")):
            continue
        p = subprocess.run([binary, "analyze", "--format", "json", file], cwd=REPO, env=env(), capture_output=True)
        try:
            joints = json.loads(p.stdout).get("joints") or []
        except ValueError:
            continue
        if not joints:
            continue
        torques = [f"{j}={0.1 * (k + 1) * (-1) ** k:g}" for k, j in enumerate(joints)]
        for fmt in ("text", "json", "html"):
            cmd = ["analyze", "--format", fmt, "--min-tension", "2", "--torque"] + torques + ["--", file]
            out.append((f"{name} :: analyze --format {fmt} --torque", cmd, False))
    return out


def env():
    e = {k: v for k, v in os.environ.items() if k not in ("ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH")}
    e["NO_COLOR"] = "1"
    return e


def run_one(binary, argv, mesh_dir):
    if mesh_dir is not None:
        shutil.rmtree(mesh_dir, ignore_errors=True)
        argv = argv + ["--mesh-dir", str(mesh_dir)]
    try:
        p = subprocess.run(["capstan"] + argv, executable=binary, cwd=REPO, env=env(), capture_output=True, timeout=600)
        result = {"stdout": p.stdout, "stderr": p.stderr, "status": str(p.returncode).encode()}
    except subprocess.TimeoutExpired:
        result = {"stdout": b"", "stderr": b"", "status": b"timeout"}
    meshes = b""
    if mesh_dir is not None and mesh_dir.is_dir():
        for f in sorted(mesh_dir.rglob("*")):
            if f.is_file():
                meshes += f"{f.relative_to(mesh_dir)} {hashlib.sha256(f.read_bytes()).hexdigest()}\n".encode()
        shutil.rmtree(mesh_dir, ignore_errors=True)
    result["meshes"] = meshes
    return result


def compare(job, base, new, scratch, index):
    name, argv, meshes = job
    mesh_dir = scratch / "meshes" / str(index) if meshes else None
    a = run_one(base, argv, mesh_dir)
    b = run_one(new, argv, mesh_dir)
    parts = [k for k in ("stdout", "stderr", "status", "meshes") if a[k] != b[k]]
    if parts:
        d = scratch / "diff" / str(index)
        d.mkdir(parents=True, exist_ok=True)
        (d / "job").write_text(name + "\n" + " ".join(argv) + "\n")
        for k in parts:
            (d / f"base.{k}").write_bytes(a[k])
            (d / f"new.{k}").write_bytes(b[k])
    return name, argv, parts, d if parts else None


def expectations():
    path = REPO / "scripts/compare-outputs.expected"
    out = []
    for line in path.read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            pattern, why = line.split("\t", 1)
            out.append((pattern, why))
    return out


def explains(pattern, name, parts):
    """Whether `GLOB [PARTS]` (the parts optional, exact) matches a difference."""
    glob, bracket, want = pattern.rpartition(" [")
    if not bracket or not want.endswith("]"):
        return fnmatch.fnmatchcase(name, pattern)
    return fnmatch.fnmatchcase(name, glob) and want[:-1] == ", ".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--base", default="/work/baseline/capstan")
    ap.add_argument("--new", default=str(REPO / "target/release/capstan"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", help="keep the differing outputs here (default: a temporary folder, removed)")
    a = ap.parse_args()
    scratch = Path(a.out) if a.out else Path(tempfile.mkdtemp(prefix="capstan-compare-"))
    scratch.mkdir(parents=True, exist_ok=True)
    todo = jobs(a.new)
    with cf.ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda ij: compare(ij[1], a.base, a.new, scratch, ij[0]), enumerate(todo)))
    expected = expectations()
    used = set()
    unexplained = 0
    differ = [r for r in results if r[2]]
    for name, argv, parts, d in differ:
        label = f"{name} [{', '.join(parts)}]"
        why = next(((p, w) for p, w in expected if explains(p, name, parts)), None)
        if why:
            used.add(why[0])
            print(f"differs (expected: {why[1]}): {label}")
        else:
            unexplained += 1
            print(f"DIFFERS: {label} -> {d}")
    unused = [p for p, _ in expected if p not in used]
    for p in unused:
        print(f"expectation not needed by this pair of binaries: {p}")
    print(f"{len(results)} runs per binary, {len(differ)} differ, {unexplained} unexplained")
    if not a.out and not unexplained:
        shutil.rmtree(scratch, ignore_errors=True)
    elif not a.out:
        print(f"outputs of the unexplained differences kept in {scratch}")
    return 1 if unexplained else 0


if __name__ == "__main__":
    sys.exit(main())

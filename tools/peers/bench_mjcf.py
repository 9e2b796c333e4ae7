#!/usr/bin/env python3
"""Benchmark `capstan convert --to mjcf` against MuJoCo's own URDF
load-and-save (`MjSpec.from_file(f); spec.compile(); spec.to_xml()`).

Usage: python tools/peers/bench_mjcf.py CAPSTAN_BIN [--repeat N] [--write BENCHMARKS.md]

Files: the example-robot-data URDFs MuJoCo's importer can load (it cannot
resolve package:// URIs, so 10 of 69 besides the empty ur3.urdf).
capstan runs as a subprocess (`--no-visual`, as MuJoCo's importer drops
visuals; `--fix-inertia` is a no-op on these) writing to a scratch file, so
its times include process start-up; MuJoCo runs in this process. Each
time is the best of N runs. With --write, replaces (or appends) the
section "convert --to mjcf vs MuJoCo" of the given markdown file.
"""

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time

import mujoco

HERE = os.path.dirname(os.path.abspath(__file__))
SECTION = "## convert --to mjcf vs MuJoCo"


def erd():
    out = subprocess.run([sys.executable, os.path.join(HERE, "erd_urdfs.py")],
                         check=True, capture_output=True, text=True).stdout
    prefix = subprocess.run([sys.executable, os.path.join(HERE, "erd_urdfs.py"), "--prefix"],
                            check=True, capture_output=True, text=True).stdout.strip()
    return out.split(), prefix


def best(fn, n):
    t = float("inf")
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        t = min(t, time.perf_counter() - t0)
    return t


def mujoco_roundtrip(path):
    spec = mujoco.MjSpec.from_file(path)
    spec.compile()
    return spec.to_xml()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("capstan")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--write")
    a = ap.parse_args()
    files, prefix = erd()
    env = dict(os.environ, AMENT_PREFIX_PATH=prefix)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.xml")
        for f in files:
            try:
                mujoco_roundtrip(f)
            except Exception:
                continue
            if "robots/ur_description/urdf/ur3.urdf" in f:
                continue  # empty robot: capstan refuses it
            cmd = [a.capstan, "convert", f, "--to", "mjcf", "--no-visual", "--fix-inertia", "-o", out]

            def run_capstan():
                subprocess.run(cmd, env=env, check=True, capture_output=True)

            tc = best(run_capstan, a.repeat)
            tm = best(lambda: mujoco_roundtrip(f), a.repeat)
            rows.append((f.split("/robots/")[-1], tc, tm))
    startup = best(lambda: subprocess.run([a.capstan, "--version"], check=True, capture_output=True), a.repeat)
    tot_c = sum(r[1] for r in rows)
    tot_m = sum(r[2] for r in rows)
    lines = [
        SECTION,
        "",
        "`python tools/peers/bench_mjcf.py target/release/capstan --write BENCHMARKS.md` "
        "(best of %d; MuJoCo %s in-process, capstan as a subprocess including start-up; "
        "%s, %s, %d cores, shared machine)." % (a.repeat, mujoco.__version__, platform.system(),
                                                 platform.python_version(), os.cpu_count() or 0),
        "",
        "| file | capstan ms | MuJoCo load+compile+to_xml ms | capstan / MuJoCo |",
        "|---|---:|---:|---:|",
    ]
    for name, tc, tm in rows:
        lines.append("| %s | %.2f | %.2f | %.2f |" % (name, tc * 1e3, tm * 1e3, tc / tm))
    lines.append("| **total (%d files)** | %.2f | %.2f | %.2f |" % (len(rows), tot_c * 1e3, tot_m * 1e3, tot_c / tot_m))
    lines.append("")
    lines.append("capstan's process start-up alone (`capstan --version`): %.2f ms per file. capstan "
                 "also runs every lint rule (which resolves every mesh URI, visual ones included) "
                 "before writing; where its time goes per file is not profiled yet." % (startup * 1e3))
    lines.append("")
    text = "\n".join(lines)
    print(text)
    if a.write:
        old = open(a.write, encoding="utf-8").read() if os.path.exists(a.write) else "# Benchmarks\n\n"
        if SECTION in old:
            start = old.index(SECTION)
            nxt = old.find("\n## ", start + len(SECTION))
            old = old[:start] + text + ("" if nxt < 0 else old[nxt:])
        else:
            old = old.rstrip("\n") + "\n\n" + text
        with open(a.write, "w", encoding="utf-8") as fh:
            fh.write(old)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Time `capstan lint` against `check_urdf`, side by side, and write the
"Lint vs check_urdf" section of BENCHMARKS.md.

Usage (from anywhere; Python 3.8+ standard library only):

    python3 bench/compare_check_urdf.py [--reps N] [--no-write] [--quick]

What it does:
  1. builds `capstan` and `examples/gen_robot` in release mode (niced);
  2. generates chains of 2,500 / 5,000 / 10,000 / 20,000 links, a wide
     tree of 20,000 links (branching 10) and the 20,000-link chain with a
     mesh on every visual (to see what the mesh-existence rule U028's
     stat calls cost) under target/bench-compare/;
  3. finds tiago_dual.urdf and the largest URDF of example-robot-data with
     tools/peers/erd_urdfs.py and the peer venv's Python ($CAPSTAN_PYTHON,
     else <repo>/.venv/bin/python; those cases are skipped if neither
     works); capstan gets `--package NAME=DIR` for them (from
     `erd_urdfs.py --packages`) so that U028 stats the real meshes;
  4. runs both tools on each input, alternating them in every repetition so
     that the machine's load falls on both alike; wall time from
     time.perf_counter around the child, max RSS from wait4's rusage; both
     tools' output goes to /dev/null (check_urdf prints the tree);
  5. prints a markdown table (medians) and puts it in BENCHMARKS.md.

Env: CAPSTAN_PYTHON (peer venv interpreter), CHECK_URDF (default: on PATH).
check_urdf comes from Debian's liburdfdom-tools: `sudo bash scripts/setup-peers.sh`.
"""

import argparse
import datetime
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(REPO, "target", "bench-compare")
SECTION = "## Lint vs check_urdf"


def die(msg):
    sys.exit("compare_check_urdf: " + msg)


def peer_python():
    p = os.environ.get("CAPSTAN_PYTHON")
    if p:
        return p
    p = os.path.join(REPO, ".venv", "bin", "python")
    return p if os.path.isfile(p) else None


def run_timed(argv, env=None, cwd=None):
    """(wall seconds, max RSS in bytes, exit code, CPU seconds) of one run."""
    with open(os.devnull, "wb") as null:
        t0 = time.perf_counter()
        proc = subprocess.Popen(argv, stdout=null, stderr=null, env=env, cwd=cwd)
        _, status, ru = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    return wall, ru.ru_maxrss * 1024, proc.returncode, ru.ru_utime + ru.ru_stime


def build():
    cmd = ["nice", "-n", "10", "cargo", "build", "--release", "--quiet",
           "--bin", "capstan", "--example", "gen_robot"]
    print("+ " + " ".join(cmd), file=sys.stderr)
    subprocess.run(cmd, cwd=REPO, check=True)
    rel = os.path.join(REPO, "target", "release")
    return os.path.join(rel, "capstan"), os.path.join(rel, "examples", "gen_robot")


def generate(gen, name, args):
    path = os.path.join(OUT, name + ".urdf")
    with open(path, "wb") as fh:
        subprocess.run([gen] + args, stdout=fh, check=True)
    return path


def erd_inputs(py):
    """[(label, path, packages)] for tiago_dual and the largest ERD URDF."""
    script = os.path.join(REPO, "tools", "peers", "erd_urdfs.py")

    def lines(*args):
        r = subprocess.run([py, script, *args], capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(r.stderr.strip() or "erd_urdfs.py failed")
        return [l for l in r.stdout.splitlines() if l]

    files = lines()
    packages = [l for l in lines("--packages") if "=" in l]
    out = []
    tiago = [f for f in files if os.path.basename(f) == "tiago_dual.urdf"]
    if tiago:
        out.append(("ERD tiago_dual.urdf", tiago[0], packages))
    else:
        print("compare_check_urdf: no tiago_dual.urdf in example-robot-data", file=sys.stderr)
    largest = max(files, key=os.path.getsize)
    if not tiago or largest != tiago[0]:
        out.append(("ERD largest: " + os.path.basename(largest), largest, packages))
    else:
        out[0] = ("ERD tiago_dual.urdf (also the largest ERD file)", largest, packages)
    return out


def links_in(path):
    with open(path, "rb") as fh:
        return fh.read().count(b"<link ")


def fmt_ms(s):
    ms = s * 1000
    return "%.0f" % ms if ms >= 100 else "%.1f" % ms


def load():
    try:
        with open("/proc/loadavg") as fh:
            return " ".join(fh.read().split()[:3])
    except OSError:
        return "?"


def cpu_model():
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "?"


def deb_version(pkg):
    r = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg],
                       capture_output=True, text=True)
    return r.stdout.strip() if r.returncode == 0 else "?"


def git_rev():
    r = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO,
                       capture_output=True, text=True)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                           cwd=REPO, capture_output=True, text=True).stdout.strip()
    return (r.stdout.strip() or "?") + ("+dirty" if dirty else "")


def write_section(md, section=SECTION, who="compare_check_urdf"):
    """Puts `md` in BENCHMARKS.md in place of the `section` heading and
    everything up to the next `## ` heading (appended if absent)."""
    path = os.path.join(REPO, "BENCHMARKS.md")
    if os.path.exists(path):
        with open(path) as fh:
            text = fh.read()
    else:
        text = "# Benchmarks\n\n"
    start = text.find(section + "\n")
    if start < 0:
        text = text.rstrip("\n") + "\n\n" + md
    else:
        nxt = text.find("\n## ", start + len(section))
        text = text[:start] + md + (text[nxt + 1:] if nxt >= 0 else "")
    with open(path, "w") as fh:
        fh.write(text.rstrip("\n") + "\n")
    print("%s: wrote %s" % (who, path), file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=5,
                    help="repetitions per input (at least 15 for files under 1 MB)")
    ap.add_argument("--no-write", action="store_true", help="print only")
    ap.add_argument("--quick", action="store_true",
                    help="small chains only (1,000/2,000 links), for trying the script")
    a = ap.parse_args()

    check_urdf = os.environ.get("CHECK_URDF") or shutil.which("check_urdf")
    if not check_urdf:
        die("check_urdf not found: run `sudo bash scripts/setup-peers.sh` (liburdfdom-tools)")
    capstan, gen = build()
    os.makedirs(os.path.join(OUT, "meshes"), exist_ok=True)
    # The mesh that `gen_robot --mesh` refers to (meshes/link.stl): U028
    # only checks that it exists.
    with open(os.path.join(OUT, "meshes", "link.stl"), "w") as fh:
        fh.write("solid link\nendsolid link\n")

    big = 2_000 if a.quick else 20_000
    chains = [1_000, 2_000] if a.quick else [2_500, 5_000, 10_000, 20_000]
    # (label, path, capstan extra args, part of the linear-growth series)
    cases = []
    py = peer_python()
    if py:
        try:
            for label, path, pk in erd_inputs(py):
                extra = [x for p in pk for x in ("--package", p)]
                cases.append((label, path, extra, False))
        except (OSError, RuntimeError, ValueError) as e:
            print("compare_check_urdf: skipping example-robot-data: %s" % e, file=sys.stderr)
    else:
        print("compare_check_urdf: skipping example-robot-data: no $CAPSTAN_PYTHON "
              "and no <repo>/.venv (scripts/setup-peers.sh)", file=sys.stderr)
    for n in chains:
        cases.append(("chain %s links" % format(n, ","), generate(gen, "chain_%d" % n, ["chain", str(n)]), [], True))
    cases.append(("wide tree %s links (branching 10)" % format(big, ","),
                  generate(gen, "wide10_%d" % big, ["wide", str(big), "10"]), [], False))
    cases.append(("chain %s links, mesh on every visual (U028 stats %s)" % (format(big, ","), format(big, ",")),
                  generate(gen, "chain_%d_mesh" % big, ["chain", str(big), "--mesh"]), [], False))

    load_before = load()
    started = datetime.datetime.now().astimezone()
    rows = []
    for label, path, extra, linear in cases:
        size = os.path.getsize(path)
        reps = a.reps if size >= 1_000_000 else max(a.reps, 15)
        cap_cmd = [capstan, "lint", *extra, path]
        chk_cmd = [check_urdf, path]
        # One untimed run of each warms the page cache.
        run_timed(cap_cmd)
        run_timed(chk_cmd)
        cap, chk = [], []
        for i in range(reps):
            order = [(cap_cmd, cap), (chk_cmd, chk)]
            for cmd, acc in (order if i % 2 == 0 else order[::-1]):
                acc.append(run_timed(cmd))
        med = lambda xs: statistics.median(x[0] for x in xs)
        cpu = lambda xs: statistics.median(x[3] for x in xs)
        rss = lambda xs: max(x[1] for x in xs)
        row = {
            "label": label, "size": size, "links": links_in(path), "reps": reps,
            "cap": med(cap), "chk": med(chk), "cap_rss": rss(cap), "chk_rss": rss(chk),
            "cap_cpu": cpu(cap), "chk_cpu": cpu(chk),
            "cap_exit": cap[-1][2], "chk_exit": chk[-1][2], "linear": linear,
        }
        rows.append(row)
        print("%-60s capstan %8s ms (CPU %s)  check_urdf %8s ms (CPU %s)  x%.1f" % (
            label, fmt_ms(row["cap"]), fmt_ms(row["cap_cpu"]), fmt_ms(row["chk"]),
            fmt_ms(row["chk_cpu"]), row["chk"] / row["cap"]), file=sys.stderr)
    load_after = load()

    mb = lambda r: r["size"] / 1e6
    lines = [
        SECTION,
        "",
        "`capstan lint` against urdfdom's `check_urdf` on the same files, in the",
        "same run, alternating the two tools in each repetition. Times are medians",
        "per process, start to exit, output to /dev/null: wall clock, and CPU",
        "(user + system, from wait4), which the other jobs on the machine disturb",
        "less. Ratio = check_urdf time / capstan time; ms/MB from the wall time.",
        "Max RSS is the largest over the repetitions. Generated inputs come from",
        "`examples/gen_robot` (`bench/testgen/`).",
        "",
        "| input | size (MB) | links | reps | capstan wall (ms) | check_urdf wall (ms) | ratio | capstan CPU (ms) | check_urdf CPU (ms) | CPU ratio | capstan ms/MB | check_urdf ms/MB | max RSS capstan / check_urdf (MB) | exit capstan / check_urdf |",
        "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|:-:|",
    ]
    for r in rows:
        lines.append("| %s | %.2f | %s | %d | %s | %s | **%.1f×** | %s | %s | %.1f× | %.0f | %.0f | %.0f / %.0f | %d / %d |" % (
            r["label"], mb(r), format(r["links"], ","), r["reps"], fmt_ms(r["cap"]), fmt_ms(r["chk"]),
            r["chk"] / r["cap"], fmt_ms(r["cap_cpu"]), fmt_ms(r["chk_cpu"]), r["chk_cpu"] / r["cap_cpu"],
            r["cap"] * 1000 / mb(r), r["chk"] * 1000 / mb(r),
            r["cap_rss"] / 1e6, r["chk_rss"] / 1e6, r["cap_exit"], r["chk_exit"]))
    lin = [r for r in rows if r["linear"]]
    if len(lin) >= 2:
        f, l = lin[0], lin[-1]
        k = mb(l) / mb(f)
        lines += [
            "",
            "Growth over the chains (%s → %s links, %.1f× the bytes): capstan's wall time grew "
            "%.1f× (ms/MB %.0f → %.0f; CPU %.1f×), check_urdf's %.1f× (ms/MB %.0f → %.0f; CPU %.1f×). "
            "ms/MB per chain: capstan %s; check_urdf %s." % (
                format(f["links"], ","), format(l["links"], ","), k,
                l["cap"] / f["cap"], f["cap"] * 1000 / mb(f), l["cap"] * 1000 / mb(l),
                l["cap_cpu"] / f["cap_cpu"],
                l["chk"] / f["chk"], f["chk"] * 1000 / mb(f), l["chk"] * 1000 / mb(l),
                l["chk_cpu"] / f["chk_cpu"],
                " / ".join("%.0f" % (r["cap"] * 1000 / mb(r)) for r in lin),
                " / ".join("%.0f" % (r["chk"] * 1000 / mb(r)) for r in lin)),
        ]
    plain = [r for r in rows if r["label"].startswith("chain %s links" % format(big, ",")) and "mesh" not in r["label"]]
    mesh = [r for r in rows if "mesh on every visual" in r["label"]]
    if plain and mesh:
        p, m = plain[0], mesh[0]
        lines += [
            "",
            "U028 (mesh-not-found) on %s meshes: capstan %s ms wall / %s ms CPU with a mesh on every "
            "visual vs %s / %s ms with cylinders (CPU %+.0f%%; the file is %.0f%% larger too)." % (
                format(m["links"], ","), fmt_ms(m["cap"]), fmt_ms(m["cap_cpu"]),
                fmt_ms(p["cap"]), fmt_ms(p["cap_cpu"]),
                (m["cap_cpu"] / p["cap_cpu"] - 1) * 100, (m["size"] / p["size"] - 1) * 100),
        ]
    erd = [r for r in rows if r["label"].startswith("ERD")]
    if erd:
        lines += ["", "Example-robot-data cases run capstan with `--package NAME=DIR` from "
                  "`tools/peers/erd_urdfs.py --packages`, so U028 resolves and stats every mesh; "
                  "a non-zero capstan exit there means findings, not a failure."]
    lines += [
        "",
        "Machine: %s, `nproc` = %d, load average %s before and %s after the run "
        "(shared with other builds); %s %s; check_urdf from liburdfdom-tools %s; capstan %s." % (
            cpu_model(), os.cpu_count() or 0, load_before, load_after,
            platform.system(), platform.release(), deb_version("liburdfdom-tools"), git_rev()),
        "",
        "Command: `python3 bench/compare_check_urdf.py%s%s` (with `CAPSTAN_PYTHON` set to the "
        "peer venv's interpreter) — %s." % (
            "" if a.reps == 5 else " --reps %d" % a.reps, " --quick" if a.quick else "",
            started.strftime("%Y-%m-%d %H:%M %Z")),
        "",
    ]
    md = "\n".join(lines)
    print(md)
    if not a.no_write and not a.quick:
        write_section(md)


if __name__ == "__main__":
    main()

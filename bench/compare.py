#!/usr/bin/env python3
"""Every row of issue 14's performance table, capstan and its peer in the same run.

Usage: python3 bench/compare.py [--reps N] [--quick] [--write]

Rows (each timed as whole processes, medians of --reps runs, capstan and
the peer alternating so that the load of a shared machine falls on both):

  analyze   n-joint chains with n + 1 open tendons (`gen_robot tendon-chain n`,
            about n²/2 wraps): wall and CPU seconds, peak RSS, and CPU time
            per wrap (flat = linear in wraps). No peer.
  lint      the 20,000-link chain: capstan against urdfdom's check_urdf, and
            against quick-xml only tokenising the same bytes
            (`examples/tokenise`), peak RSS against the file size.
  expand    PR2 (bench/pr2, pr2.urdf.xacro): capstan against the reference
            xacro (tools/peers/xacro.py); outputs compared byte for byte.
  mjcf      the 20,000-link chain to MJCF: capstan against MuJoCo's own URDF
            import (load + compile, which refuses chains this deep).
  meshes    example-robot-data's panda and TwoDofs (COLLADA visuals): a first
            convert into an empty mesh folder, then a second into the same
            folder.

With --write the tables replace the "## Issue 14's table" section of
BENCHMARKS.md. Needs CAPSTAN_PYTHON (the peer venv: mujoco, xacro,
example-robot-data) and check_urdf on PATH; a missing peer leaves its
column empty with a note.
"""

import argparse
import resource
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_check_urdf import (  # noqa: E402
    REPO, cpu_model, git_rev, load, peer_python, run_timed, write_section,
)

SECTION = "## Issue 14's table"
PEER_TIMEOUT = 120


def build():
    cmd = ["nice", "-n", "10", "cargo", "build", "--release", "--quiet",
           "--bin", "capstan", "--example", "gen_robot", "--example", "tokenise"]
    print("+ " + " ".join(cmd), file=sys.stderr)
    subprocess.run(cmd, cwd=REPO, check=True)
    rel = os.path.join(REPO, "target", "release")
    return (os.path.join(rel, "capstan"), os.path.join(rel, "examples", "gen_robot"),
            os.path.join(rel, "examples", "tokenise"))


class Timing:
    """Medians of repeated runs of one command."""

    def __init__(self):
        self.wall, self.cpu, self.rss, self.codes = [], [], [], set()

    def add(self, sample):
        wall, rss, code, cpu = sample
        self.wall.append(wall)
        self.cpu.append(cpu)
        self.rss.append(rss)
        self.codes.add(code)

    def median_wall(self):
        return statistics.median(self.wall) if self.wall else None

    def median_cpu(self):
        return statistics.median(self.cpu) if self.cpu else None

    def peak_mb(self):
        return max(self.rss) / 1e6 if self.rss else None


def alternate(commands, reps, env=None, cwd=None):
    """Runs each argv of `commands` `reps` times, interleaved; one Timing each."""
    out = [Timing() for _ in commands]
    for _ in range(reps):
        for argv, t in zip(commands, out):
            if argv is not None:
                t.add(run_timed(argv, env, cwd))
    return out


def ms(s):
    if s is None:
        return "–"
    v = s * 1000
    return "%.0f" % v if v >= 100 else "%.1f" % v


def ratio(peer, ours):
    if peer is None or ours is None or ours <= 0:
        return "–"
    return "**%.1f×**" % (peer / ours)


def generate(gen, tmp, args):
    path = os.path.join(tmp, "_".join(args) + ".urdf")
    with open(path, "wb") as fh:
        subprocess.run([gen] + args, stdout=fh, check=True)
    return path


def count_in_file(path, pattern):
    """Occurrences of `pattern` in the file, read a megabyte at a time.

    The harness must stay small: on Linux a child's ru_maxrss includes the
    peak RSS of the process that spawned it (subprocess uses vfork, and
    exec keeps the parent's high-water mark), so reading the n = 1000 file
    (54 MB) at once made every later row's peak at least the harness's.
    """
    count, tail = 0, b""
    with open(path, "rb") as fh:
        while True:
            chunk = fh.read(1 << 20)
            if not chunk:
                return count
            block = tail + chunk
            count += block.count(pattern)
            # The last len - 1 bytes may start an occurrence cut in two;
            # they hold no whole one, so none is counted twice.
            tail = block[len(block) - (len(pattern) - 1):]


def harness_peak_mb():
    """The harness's own peak RSS: no child's peak can be read below it."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 / 1e6


def analyze_rows(capstan, gen, tmp, sizes, reps):
    rows = ["| n | wraps | file MB | wall s | CPU s | CPU µs per wrap | max RSS MB | exit |",
            "|--:|--:|--:|--:|--:|--:|--:|:-:|"]
    for n in sizes:
        f = generate(gen, tmp, ["tendon-chain", str(n)])
        wraps = count_in_file(f, b"<capstan:wrap ")
        r = max(1, reps if n < 1000 else min(reps, 3))
        (t,) = alternate([[capstan, "analyze", "--format", "json", f]], r)
        cpu = t.median_cpu()
        rows.append("| %d | %d | %.1f | %.2f | %.2f | %.1f | %.0f | %s |" % (
            n, wraps, os.path.getsize(f) / 1e6, t.median_wall(), cpu,
            cpu / max(wraps, 1) * 1e6, t.peak_mb(), "/".join(map(str, sorted(t.codes)))))
    return rows


def lint_rows(capstan, gen, tokenise, tmp, reps):
    f = generate(gen, tmp, ["chain", "20000"])
    size_mb = os.path.getsize(f) / 1e6
    check = shutil.which("check_urdf")
    cmds = [[capstan, "lint", "--color", "never", f], [tokenise, f],
            [check, f] if check else None]
    cap, tok, peer = alternate(cmds, reps)
    rows = ["| input | file MB | capstan wall ms | quick-xml tokenise ms | capstan / tokenise | check_urdf wall ms | check_urdf / capstan | capstan peak MB (× file) | check_urdf peak MB |",
            "|---|--:|--:|--:|--:|--:|--:|--:|--:|"]
    cw, tw, pw = cap.median_wall(), tok.median_wall(), peer.median_wall()
    rows.append("| chain 20,000 links | %.1f | %s | %s | %s | %s | %s | %.0f (%.1f×) | %s |" % (
        size_mb, ms(cw), ms(tw), "%.1f×" % (cw / tw) if tw else "–", ms(pw), ratio(pw, cw),
        cap.peak_mb(), cap.peak_mb() / size_mb,
        "%.0f" % peer.peak_mb() if peer.peak_mb() else "–"))
    notes = [] if check else ["check_urdf not found: its columns are empty."]
    if cap.peak_mb() and cap.peak_mb() <= harness_peak_mb() * 1.05:
        notes.append("capstan's peak is no more than this harness's own (%.0f MB), which a "
                     "child's ru_maxrss includes: not measured." % harness_peak_mb())
    return rows, notes


def expand_rows(capstan, py, tmp, reps):
    share = os.path.join(REPO, "bench", "pr2", "share")
    top = "pr2_description/robots/pr2.urdf.xacro"
    ref = os.path.join(REPO, "tools", "peers", "xacro.py")
    env = dict(os.environ, CAPSTAN_PACKAGE_PATH=share)
    a = subprocess.run([capstan, "expand", top], cwd=share, capture_output=True).stdout
    same = "–"
    peer_cmd = None
    if py:
        b = subprocess.run([py, ref, top], cwd=share, env=env, capture_output=True).stdout
        same = "yes" if a == b and a else "NO"
        peer_cmd = [py, ref, top]
    # A process that does nothing, timed the same way: the part of every
    # wall time here that is starting and reaping a process on this machine.
    idle = shutil.which("true")
    cap, peer, floor = alternate([[capstan, "expand", top], peer_cmd, [idle] if idle else None],
                                 reps, env=env, cwd=share)
    rows = ["| input | capstan wall ms | capstan CPU ms | reference xacro wall ms | reference / capstan | identical | `true` wall ms |",
            "|---|--:|--:|--:|--:|:-:|--:|",
            "| PR2 (pr2.urdf.xacro) | %s | %s | %s | %s | %s | %s |" % (
                ms(cap.median_wall()), ms(cap.median_cpu()), ms(peer.median_wall()),
                ratio(peer.median_wall(), cap.median_wall()), same, ms(floor.median_wall()))]
    rows += ["", "`true` is a process that does nothing, run and timed the same way: the part of"
             " each wall time that is starting and reaping a process on this machine."]
    return rows


MUJOCO_IMPORT = """
import sys, mujoco
try:
    m = mujoco.MjModel.from_xml_path(sys.argv[1])
except Exception as e:
    print(str(e).splitlines()[0] if str(e) else type(e).__name__)
    sys.exit(1)
"""


def mjcf_rows(capstan, gen, py, tmp, reps):
    # The chain is 20,000 bodies deep, past MuJoCo's XML nesting limit, so
    # capstan refuses it (M001) and the row times the refusal; the wide
    # tree (branching 10, 5 deep) is the conversion MuJoCo could load.
    rows = ["| input | capstan wall ms | capstan CPU ms | capstan peak MB | capstan exit | MuJoCo import wall ms | MuJoCo's import |",
            "|---|--:|--:|--:|:-:|--:|---|"]
    script = os.path.join(tmp, "mujoco_import.py")
    with open(script, "w") as fh:
        fh.write(MUJOCO_IMPORT)
    for label, args in [("chain 20,000 links", ["chain", "20000"]),
                        ("wide tree 20,000 links", ["wide", "20000"])]:
        f = generate(gen, tmp, args)
        out = os.path.join(tmp, "_".join(args) + ".xml")
        # MuJoCo's import of a model this large can run for minutes: it is
        # timed once, under a bound.
        peer = ["timeout", str(PEER_TIMEOUT), py, script, f] if py else None
        (cap,) = alternate([[capstan, "convert", "--to", "mjcf", f, "-o", out]], reps)
        why, mj_wall = "–", None
        if py:
            t0 = time.perf_counter()
            r = subprocess.run(peer, capture_output=True, text=True)
            mj_wall = time.perf_counter() - t0
            if r.returncode == 124:
                why = "did not finish within %d s" % PEER_TIMEOUT
            elif r.returncode == 0:
                why = "loads"
            else:
                why = "refuses: " + r.stdout.strip().replace("|", "/")[:80]
        rows.append("| %s | %s | %s | %.0f | %s | %s | %s |" % (
            label, ms(cap.median_wall()), ms(cap.median_cpu()), cap.peak_mb(),
            "/".join(map(str, sorted(cap.codes))), ms(mj_wall), why))
    return rows


def erd(py):
    script = os.path.join(REPO, "tools", "peers", "erd_urdfs.py")
    files = subprocess.run([py, script], capture_output=True, text=True, check=True).stdout.split()
    pk = subprocess.run([py, script, "--packages"], capture_output=True, text=True, check=True)
    packages = [l for l in pk.stdout.splitlines() if "=" in l]
    return files, packages


def mesh_rows(capstan, py, tmp, reps):
    if not py:
        return ["example-robot-data not available (CAPSTAN_PYTHON unset)."]
    files, packages = erd(py)
    wanted = {"panda": "panda_description/urdf/panda.urdf", "TwoDofs": "TwoDofs.urdf"}
    rows = ["| robot | first convert wall ms | second convert wall ms | second / first | OBJ files written |",
            "|---|--:|--:|--:|--:|"]
    flags = [a for p in packages for a in ("--package", p)]
    for label, suffix in wanted.items():
        hits = [f for f in files if f.endswith(suffix)]
        if not hits:
            rows.append("| %s | not in example-robot-data | | | |" % label)
            continue
        first, second = Timing(), Timing()
        objs = 0
        for i in range(reps):
            d = os.path.join(tmp, "mesh-%s-%d" % (label, i))
            os.makedirs(d)
            argv = [capstan, "convert", "--to", "mjcf", hits[0], "-o", os.path.join(d, "robot.xml")] + flags
            first.add(run_timed(argv))
            # converted meshes go beside the output, in robot_meshes/
            md = os.path.join(d, "robot_meshes")
            objs = len([n for n in os.listdir(md) if n.endswith(".obj")]) if os.path.isdir(md) else 0
            second.add(run_timed(argv))
        a, b = first.median_wall(), second.median_wall()
        rows.append("| %s | %s | %s | %.2f | %d |" % (label, ms(a), ms(b), b / a, objs))
    return rows


SPIN = "x = 0\nfor i in range(2_000_000):\n    x += i\n"


def cores_free():
    """How many cores two CPU-bound processes get at once (2.0 on two idle
    cores, 1.0 when the machine gives them one between them): the second
    thread of lint and expand can only help as far as this allows."""
    def spin(n):
        t = time.perf_counter()
        procs = [subprocess.Popen([sys.executable, "-c", SPIN]) for _ in range(n)]
        for p in procs:
            p.wait()
        return time.perf_counter() - t
    one = min(spin(1) for _ in range(2))
    two = min(spin(2) for _ in range(2))
    return 2 * one / two if two > 0 else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="analyze only up to n = 300")
    ap.add_argument("--write", action="store_true", help="rewrite BENCHMARKS.md's section")
    args = ap.parse_args()
    capstan, gen, tokenise = build()
    py = peer_python()
    before = load()
    free_before = cores_free()
    tmp = tempfile.mkdtemp(prefix="capstan-compare-")
    try:
        sizes = [10, 100, 300] if args.quick else [10, 100, 300, 500, 1000]
        md = [SECTION, "",
              "Every row of issue 14's table in one run: `python3 bench/compare.py --reps %d%s`"
              " (whole processes, medians, capstan and the peer alternating)." % (
                  args.reps, " --quick" if args.quick else ""), "",
              "### analyze: n-joint chains, n + 1 open tendons (goal: n = 1000 in ≤ 2 s, CPU per wrap flat)", ""]
        md += analyze_rows(capstan, gen, tmp, sizes, args.reps)
        md += ["", "### lint (goal: ≥ 100× check_urdf, peak ≤ 4× the file, within 3× of tokenising)", ""]
        rows, notes = lint_rows(capstan, gen, tokenise, tmp, args.reps)
        md += rows + [""] + notes
        md += ["", "### expand (goal: PR2 in ≤ 6 ms)", ""]
        md += expand_rows(capstan, py, tmp, max(args.reps, 10))
        md += ["", "### convert to MJCF (goal: the 20,000-link chain in ≤ 0.4 s)", ""]
        md += mjcf_rows(capstan, gen, py, tmp, args.reps)
        md += ["", "### convert with COLLADA visuals (goal: a second run converts no mesh again)", ""]
        md += mesh_rows(capstan, py, tmp, args.reps)
        md += ["", "Machine: %s, `nproc` = %d, load %s before and %s after; two CPU-bound"
               " processes got %.2f cores between them before the run and %.2f after (2.00 = two"
               " free cores; a second thread gains only when this is above 1); capstan %s; %s." % (
                   cpu_model(), os.cpu_count() or 0, before, load(), free_before, cores_free(),
                   git_rev(), time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())), ""]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    text = "\n".join(md)
    print(text)
    if args.write:
        write_section(text + "\n", SECTION, "compare")


if __name__ == "__main__":
    main()

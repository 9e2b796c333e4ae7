#!/usr/bin/env python3
"""Time `capstan lint FOLDER` on whole repositories against the peers run
one process per file, as a CI job does today, and write the "Linting whole
repositories vs check_urdf per file" section of BENCHMARKS.md.

Usage (from anywhere; Python 3.8+ standard library only):

    python3 bench/lint_repo.py [--reps N] [--no-write] [--quick]

Two repositories:
  1. the ros2_control_demos corpus ($CAPSTAN_SHARED/corpus, else
     <repo>/../shared/corpus): `capstan lint` on the folder (default threads
     and `-j 1`) against, for each top-level robot capstan lints (read from
     its `--format junit` output, which names every file it linted), the
     reference xacro (tools/peers/xacro.py with the package shim, run by
     the peer venv's Python: $CAPSTAN_PYTHON, else <repo>/.venv/bin/python)
     followed by check_urdf on the result, one file after the other; and
     check_urdf alone on files expanded beforehand (so its share is seen);
  2. a generated repository of 500 URDF files (seeded, so the same bytes
     every run) under target/bench-lint-repo/: 25 packages of 20 robots,
     10 to 300 links (arms, trees, legged and mobile robots), some with
     meshes referenced relative to the URDF, some with transmissions, 12
     with one planted defect each, and a `.gitignore`d build/ folder of
     extra (some broken) files that the walk must skip. `capstan lint` on
     the folder (default threads and `-j 1`) against check_urdf per file in
     a shell `for` loop and through `xargs -P 2` (2 cores).
Before timing, the script checks that capstan reports every planted code
in the file it was planted in and nothing in the clean files, that it
linted exactly the 500 files (none from build/), and that check_urdf
accepts the clean files.

Each repetition runs every tool of a repository once, in alternating order;
wall time from time.perf_counter, CPU time from wait4 (the process and its
children: for a loop, the sum). Max RSS comes from the untimed first run
of each tool under GNU time (`%M`: the largest single process of a loop),
because wait4's ru_maxrss of a child of this Python includes Python's own
RSS. Output goes to /dev/null. Medians are printed as a markdown table and
put in BENCHMARKS.md.

Env: CAPSTAN_SHARED, CAPSTAN_PYTHON, CHECK_URDF (default: on PATH).
"""

import argparse
import datetime
import hashlib
import json
import os
import random
import shutil
import statistics
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_check_urdf as cc  # noqa: E402  (shared helpers)

REPO = cc.REPO
OUT = os.path.join(REPO, "target", "bench-lint-repo")
EXPANDED = os.path.join(REPO, "target", "bench-lint-corpus")
SECTION = "## Linting whole repositories vs check_urdf per file"
SEED = 20261213
PACKAGES = 25
IGNORED = 40  # files in the .gitignored build/ folder

# (code, what is planted). One file each.
DEFECTS = [
    ("U004", "a link defined twice"),
    ("U009", "a joint whose parent link does not exist"),
    ("U013", "a joint removed, leaving two root links"),
    ("U015", "a revolute joint with axis 0 0 0"),
    ("U017", "a revolute joint without `<limit>`"),
    ("U018", "a joint limit with lower > upper"),
    ("U024", "an inertia breaking the triangle inequality"),
    ("U025", "a negative mass"),
    ("U027", "a cylinder of radius 0"),
    ("U028", "a mesh file that does not exist"),
    ("U029", "a visual material defined nowhere"),
    ("X001", "the file cut off in the middle"),
]

MATERIALS = [("grey", "0.6 0.6 0.6 1"), ("black", "0.1 0.1 0.1 1"), ("orange", "1 0.45 0 1")]
MESHES = ["base.stl", "link.stl", "wheel.stl", "gripper.stl"]

# What a CI job runs per robot today (dash or bash): the reference xacro
# into a file, then check_urdf on it; a failure is remembered, not fatal.
LOOP_XACRO = r'''
py=$1 xacro=$2 out=$3; export CAPSTAN_PACKAGE_PATH=$4; shift 4
i=0 st=0
for f in "$@"; do
  i=$((i + 1))
  "$py" "$xacro" "$f" -o "$out/ci_$i.urdf" && check_urdf "$out/ci_$i.urdf" || st=1
done
exit $st
'''
LOOP_CHECK = r'''
st=0
for f in "$@"; do check_urdf "$f" || st=1; done
exit $st
'''
# xargs stops at the first command that exits 255, as check_urdf does on a
# bad file, so each batch is a small loop (still one check_urdf per file).
XARGS_CHECK = r'''printf '%s\0' "$@" |
  xargs -0 -n 10 -P 2 sh -c 'st=0; for f; do check_urdf "$f" || st=1; done; exit $st' sh'''


def die(msg):
    sys.exit("lint_repo: " + msg)


def note(msg):
    print("lint_repo: " + msg, file=sys.stderr)


def shared_dir():
    return os.environ.get("CAPSTAN_SHARED") or os.path.join(os.path.dirname(REPO), "shared")


def build():
    cmd = ["nice", "-n", "10", "cargo", "build", "--release", "--quiet", "--bin", "capstan"]
    print("+ " + " ".join(cmd), file=sys.stderr)
    subprocess.run(cmd, cwd=REPO, check=True)
    return os.path.join(REPO, "target", "release", "capstan")


def run(argv, **kw):
    return subprocess.run(argv, capture_output=True, text=True, **kw)


def linted_files(capstan, folder):
    """The files `capstan lint FOLDER` lints, from its JUnit report (one
    testsuite per file, findings or not), as absolute paths."""
    r = run([capstan, "lint", "--format", "junit", folder])
    if r.returncode not in (0, 1):
        die("capstan lint %s exited %d: %s" % (folder, r.returncode, r.stderr.strip()))
    root = ET.fromstring(r.stdout)
    return [os.path.abspath(s.get("name")) for s in root.iter("testsuite")]


def json_findings(capstan, folder):
    """(exit code, summary, {absolute file: [codes]}) of `capstan lint --format json`."""
    r = run([capstan, "lint", "--format", "json", folder])
    d = json.loads(r.stdout)
    by_file = {}
    for diag in d["diagnostics"]:
        by_file.setdefault(os.path.abspath(diag["location"]["file"]), []).append(diag["code"])
    return r.returncode, d["summary"], by_file


# ---- the generated repository ----------------------------------------------

def fnum(x):
    return "%.6g" % x


def box_inertia(m, x, y, z):
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


def cyl_inertia(m, r, l):
    i = m * (3 * r * r + l * l) / 12
    return (i, i, m * r * r / 2)


def make_robot(rng, name, n, shape, meshes, transmissions):
    """A robot as plain data: (links, joints, transmissions)."""
    links, joints = [], []
    legs = rng.choice((4, 6))

    def add_link(k, fixed_frame=False, wheel=False):
        lk = {"name": "base_link" if k == 0 else "link_%d" % k, "material": rng.choice(MATERIALS)[0]}
        if fixed_frame:
            # A sensor or tool frame: a small box, no inertial (its parent has mass).
            lk["visual"] = '<box size="0.02 0.02 0.01"/>'
            lk["collision"] = None
            lk["inertial"] = None
            return lk
        if wheel:
            r, l = rng.uniform(0.05, 0.15), rng.uniform(0.03, 0.08)
            m = rng.uniform(0.5, 3.0)
            geo = '<cylinder radius="%s" length="%s"/>' % (fnum(r), fnum(l))
            inertia = cyl_inertia(m, r, l)
            mesh = "wheel.stl"
        elif k == 0 or rng.random() < 0.4:
            x, y, z = (rng.uniform(0.05, 0.5) for _ in range(3))
            m = rng.uniform(1.0, 20.0) if k == 0 else rng.uniform(0.2, 5.0)
            geo = '<box size="%s %s %s"/>' % (fnum(x), fnum(y), fnum(z))
            inertia = box_inertia(m, x, y, z)
            mesh = "base.stl" if k == 0 else "gripper.stl"
        else:
            r, l = rng.uniform(0.02, 0.08), rng.uniform(0.05, 0.4)
            m = rng.uniform(0.2, 4.0)
            geo = '<cylinder radius="%s" length="%s"/>' % (fnum(r), fnum(l))
            inertia = cyl_inertia(m, r, l)
            mesh = "link.stl"
        lk["collision"] = geo
        lk["visual"] = ('<mesh filename="../meshes/%s" scale="0.001 0.001 0.001"/>' % mesh
                        if meshes and rng.random() < 0.7 else geo)
        lk["inertial"] = {"mass": m, "inertia": inertia, "z": rng.uniform(0, 0.1)}
        return lk

    def add_joint(k, parent, jtype, axis=None):
        j = {"name": "joint_%d" % k, "type": jtype, "parent": links[parent]["name"],
             "child": links[k]["name"],
             "xyz": " ".join(fnum(rng.uniform(-0.2, 0.2)) for _ in range(2)) + " " + fnum(rng.uniform(0.02, 0.3)),
             "rpy": "0 0 %s" % fnum(rng.uniform(-3.14, 3.14)) if rng.random() < 0.3 else None,
             "axis": axis or rng.choice(("0 0 1", "0 1 0", "1 0 0")), "limit": None}
        if jtype == "revolute":
            lo = rng.uniform(0.5, 3.1)
            j["limit"] = (-lo, rng.uniform(0.5, 3.1), rng.uniform(5, 300), rng.uniform(0.5, 6))
        elif jtype == "prismatic":
            j["limit"] = (0.0, rng.uniform(0.05, 0.5), rng.uniform(50, 500), rng.uniform(0.05, 0.5))
        elif jtype == "continuous":
            j["limit"] = (None, None, rng.uniform(5, 50), rng.uniform(5, 20))
        joints.append(j)

    links.append(add_link(0))
    for k in range(1, n):
        if shape == "mobile" and k <= 4:
            links.append(add_link(k, wheel=True))
            add_joint(k, 0, "continuous", axis="0 1 0")
            continue
        frame = rng.random() < 0.08 or k == n - 1
        links.append(add_link(k, fixed_frame=frame))
        if shape == "arm" or shape == "mobile":
            parent = k - 1 if shape == "arm" or k > 5 else 0
        elif shape == "tree":
            parent = rng.randrange(max(0, k - 5), k)
        else:  # legged: round robin over the legs, each leg a chain from the base
            parent = k - legs if k > legs else 0
        # A frame never carries the rest of a chain: a moving body on a
        # massless frame would be a (real) U025 finding.
        while links[parent]["inertial"] is None:
            parent = [j for j in joints if j["child"] == links[parent]["name"]][0]["parent"]
            parent = [i for i, lk in enumerate(links) if lk["name"] == parent][0]
        if frame:
            jtype = "fixed"
        else:
            jtype = "prismatic" if rng.random() < 0.08 else "revolute"
        add_joint(k, parent, jtype)
    trans = [j["name"] for j in joints if j["type"] in ("revolute", "prismatic")] if transmissions else []
    return links, joints, trans


def plant(rng, code, links, joints):
    """Puts one defect in the robot data; returns a text transform for the
    defects that are easier on the text."""
    moving = [j for j in joints if j["type"] == "revolute"]
    massive = [lk for lk in links[1:] if lk["inertial"]]
    if code == "U004":
        links.append(dict(massive[0]))
    elif code == "U009":
        rng.choice(joints)["parent"] = "link_missing"
    elif code == "U013":
        joints.remove(rng.choice([j for j in joints if j["type"] != "fixed"]))
    elif code == "U015":
        rng.choice(moving)["axis"] = "0 0 0"
    elif code == "U017":
        rng.choice(moving)["limit"] = None
    elif code == "U018":
        j = rng.choice(moving)
        lo, up, e, v = j["limit"]
        j["limit"] = (abs(up) + 0.5, -abs(lo), e, v)
    elif code == "U024":
        lk = rng.choice(massive)
        ixx, iyy, izz = lk["inertial"]["inertia"]
        lk["inertial"] = dict(lk["inertial"], inertia=(ixx, iyy, 3 * (ixx + iyy)))
    elif code == "U025":
        lk = rng.choice(massive)
        lk["inertial"] = dict(lk["inertial"], mass=-lk["inertial"]["mass"])
    elif code == "U027":
        rng.choice(massive)["collision"] = '<cylinder radius="0" length="0.2"/>'
    elif code == "U028":
        rng.choice(massive)["visual"] = '<mesh filename="../meshes/forearm_v2.stl"/>'
    elif code == "U029":
        rng.choice(massive)["material"] = "chrome"
    elif code == "X001":
        return lambda text: text[: len(text) * 2 // 3]
    return lambda text: text


def urdf_text(name, links, joints, trans):
    out = ['<?xml version="1.0"?>', '<robot name="%s">' % name]
    for m, rgba in MATERIALS:
        out.append(' <material name="%s">\n  <color rgba="%s"/>\n </material>' % (m, rgba))
    for lk in links:
        out.append(' <link name="%s">' % lk["name"])
        inr = lk["inertial"]
        if inr:
            ixx, iyy, izz = inr["inertia"]
            out.append('  <inertial>\n   <origin xyz="0 0 %s"/>\n   <mass value="%s"/>\n'
                       '   <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>\n  </inertial>'
                       % (fnum(inr["z"]), fnum(inr["mass"]), fnum(ixx), fnum(iyy), fnum(izz)))
        out.append('  <visual>\n   <origin xyz="0 0 0"/>\n   <geometry>%s</geometry>\n'
                   '   <material name="%s"/>\n  </visual>' % (lk["visual"], lk["material"]))
        if lk["collision"]:
            out.append('  <collision>\n   <geometry>%s</geometry>\n  </collision>' % lk["collision"])
        out.append(' </link>')
    for j in joints:
        out.append(' <joint name="%s" type="%s">' % (j["name"], j["type"]))
        out.append('  <parent link="%s"/>\n  <child link="%s"/>' % (j["parent"], j["child"]))
        out.append('  <origin xyz="%s"%s/>' % (j["xyz"], ' rpy="%s"' % j["rpy"] if j["rpy"] else ""))
        if j["type"] != "fixed":
            out.append('  <axis xyz="%s"/>' % j["axis"])
        if j["limit"]:
            lo, up, e, v = j["limit"]
            pos = '' if lo is None else 'lower="%s" upper="%s" ' % (fnum(lo), fnum(up))
            out.append('  <limit %seffort="%s" velocity="%s"/>' % (pos, fnum(e), fnum(v)))
        out.append(' </joint>')
    for jn in trans:
        out.append(' <transmission name="%s_trans">\n  <type>transmission_interface/SimpleTransmission</type>\n'
                   '  <joint name="%s">\n   <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>\n'
                   '  </joint>\n  <actuator name="%s_motor">\n   <mechanicalReduction>50</mechanicalReduction>\n'
                   '  </actuator>\n </transmission>' % (jn, jn, jn))
    out.append('</robot>\n')
    return "\n".join(out)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(text)


def generate(count):
    """Writes the repository; returns (robot files, {file: planted code},
    content digest)."""
    rng = random.Random(SEED)
    if os.path.isdir(OUT):
        shutil.rmtree(OUT)
    write(os.path.join(OUT, ".gitignore"), "# build output, not sources\nbuild/\n")
    write(os.path.join(OUT, "README.md"), "Generated by bench/lint_repo.py (seed %d).\n" % SEED)
    stl = "solid m\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n" \
          "   vertex 0 1 0\n  endloop\n endfacet\nendsolid m\n"
    packages = min(PACKAGES, count)
    for p in range(packages):
        for m in MESHES:
            write(os.path.join(OUT, "pkg_%02d_description" % p, "meshes", m), stl)
    defective = dict(zip(sorted(rng.sample(range(count), len(DEFECTS))), DEFECTS))
    files, planted = [], {}
    texts = []
    for i in range(count):
        # 10 to 300 links, log-uniform: mostly small robots, a few large ones.
        n = int(round(10 * 30 ** rng.random()))
        shape = rng.choice(("arm", "arm", "tree", "legged", "mobile"))
        meshes = rng.random() < 0.35
        name = "robot_%03d" % i
        links, joints, trans = make_robot(rng, name, n, shape, meshes, rng.random() < 0.2)
        fix = lambda t: t
        if i in defective:
            fix = plant(rng, defective[i][0], links, joints)
        text = fix(urdf_text(name, links, joints, trans))
        path = os.path.join(OUT, "pkg_%02d_description" % (i % packages), "urdf", name + ".urdf")
        write(path, text)
        files.append(path)
        texts.append(text)
        if i in defective:
            planted[path] = defective[i][0]
    # Extra files that .gitignore leaves out: copies, some broken.
    for k in range(IGNORED):
        t = texts[k % len(texts)]
        write(os.path.join(OUT, "build", "robot_%03d.urdf" % k), t if k % 4 else t[: len(t) // 2])
    h = hashlib.sha256()
    for dirpath, dirnames, names in sorted(os.walk(OUT)):
        dirnames.sort()
        for nm in sorted(names):
            p = os.path.join(dirpath, nm)
            h.update(os.path.relpath(p, OUT).encode() + b"\0")
            with open(p, "rb") as fh:
                h.update(fh.read())
    return files, planted, h.hexdigest()[:12]


def check_generated(capstan, check_urdf, files, planted):
    """Dies unless capstan finds exactly the planted defects in the 500
    files; returns per planted file (code, capstan's codes, check_urdf exit)."""
    linted = linted_files(capstan, OUT)
    if sorted(linted) != sorted(files):
        extra = sorted(set(linted) - set(files))[:5]
        die("capstan linted %d files, expected %d (extra: %s)" % (len(linted), len(files), extra))
    code, summary, by_file = json_findings(capstan, OUT)
    if code != 1:
        die("capstan lint on the generated repository exited %d, expected 1" % code)
    if summary["files"] != len(files):
        die("JSON summary says %d files, expected %d" % (summary["files"], len(files)))
    for f, c in sorted(planted.items()):
        if c not in by_file.get(f, []):
            die("%s: planted %s, capstan reported %s" % (f, c, by_file.get(f, [])))
    noisy = {f: cs for f, cs in by_file.items() if f not in planted}
    if noisy:
        die("findings in files without a planted defect: %s" % dict(list(noisy.items())[:5]))
    chk = {}
    for f in files:
        chk[f] = subprocess.run([check_urdf, f], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL).returncode
    bad = [f for f in files if f not in planted and chk[f] != 0]
    if bad:
        die("check_urdf rejects %d clean generated files, e.g. %s" % (len(bad), bad[0]))
    note("generated repository: %d files linted, %d findings in the %d planted files, none elsewhere"
         % (len(linted), summary["errors"] + summary["warnings"], len(planted)))
    return [(f, c, sorted(set(by_file[f])), chk[f]) for f, c in sorted(planted.items(), key=lambda x: x[1])]


# ---- the corpus --------------------------------------------------------------

def prepare_corpus(capstan, check_urdf, py, corpus):
    """The top-level robots capstan lints, expanded once with the reference
    xacro into target/bench-lint-corpus/ (for check_urdf alone)."""
    robots = linted_files(capstan, corpus)
    if not robots:
        die("capstan found no robots in %s" % corpus)
    if os.path.isdir(EXPANDED):
        shutil.rmtree(EXPANDED)
    os.makedirs(EXPANDED)
    env = dict(os.environ, CAPSTAN_PACKAGE_PATH=corpus)
    xacro = os.path.join(REPO, "tools", "peers", "xacro.py")
    expanded = []
    for i, f in enumerate(robots):
        out = os.path.join(EXPANDED, "%02d_%s" % (i, os.path.basename(f).replace(".xacro", "")))
        r = run([py, xacro, f, "-o", out], env=env)
        if r.returncode != 0:
            die("reference xacro failed on %s: %s" % (f, r.stderr.strip()[-400:]))
        if subprocess.run([check_urdf, out], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode != 0:
            die("check_urdf rejects the reference expansion of %s" % f)
        expanded.append(out)
    code, summary, by_file = json_findings(capstan, corpus)
    codes = sorted({c for cs in by_file.values() for c in cs})
    return robots, expanded, code, summary, codes


def count_robot_files(folder):
    n = 0
    for _, _, names in os.walk(folder):
        n += sum(1 for x in names if x.endswith((".xacro", ".urdf")))
    return n


# ---- timing ------------------------------------------------------------------

def gnu_time():
    """GNU time, if installed: its `%M` is the child's own peak RSS."""
    t = shutil.which("time") or ("/usr/bin/time" if os.path.exists("/usr/bin/time") else None)
    if t and "GNU" in run([t, "--version"]).stdout + run([t, "--version"]).stderr:
        return t
    return None


def peak_rss(argv, time_bin):
    """Max RSS (bytes) of one run. wait4's ru_maxrss of a child Python
    spawned includes Python's own RSS (exec keeps the old memory map's peak
    in the process's maxrss; here 16 MB or more), so it comes from a run
    under GNU time, which forks from a small process; without GNU time
    wait4's value is used."""
    if not time_bin:
        return cc.run_timed(argv)[1]
    out = os.path.join(REPO, "target", "lint_repo.rss")
    with open(os.devnull, "wb") as null:
        subprocess.run([time_bin, "-f", "%M", "-o", out, *argv], stdout=null, stderr=null)
    with open(out) as fh:
        last = [l for l in fh.read().splitlines() if l.strip()][-1]
    os.remove(out)
    return int(last) * 1024


def measure(tools, reps, time_bin):
    """tools: [(label, argv)]; returns [(label, [(wall, rss, exit, cpu)], peak RSS)].
    The untimed first run of each tool (it warms the page cache) gives the RSS."""
    rss = [peak_rss(argv, time_bin) for _, argv in tools]
    acc = [[] for _ in tools]
    for i in range(reps):
        order = list(range(len(tools)))
        for t in (order if i % 2 == 0 else order[::-1]):
            acc[t].append(cc.run_timed(tools[t][1]))
    return [(label, xs, m) for (label, _), xs, m in zip(tools, acc, rss)]


def summarize(results, files):
    rows = []
    for label, xs, rss in results:
        wall = statistics.median(x[0] for x in xs)
        rows.append({"label": label, "wall": wall, "cpu": statistics.median(x[3] for x in xs),
                     "rss": rss, "exit": xs[-1][2], "files": files,
                     "reps": len(xs), "rate": files / wall})
        r = rows[-1]
        note("%-45s %8s ms wall  %8s ms CPU  %6.1f MB  exit %d" % (
            label, cc.fmt_ms(r["wall"]), cc.fmt_ms(r["cpu"]), r["rss"] / 1e6, r["exit"]))
    return rows


def table(repo_rows):
    lines = [
        "| repository | tool | files | wall (ms) | CPU (ms) | max RSS (MB) | files/s | exit | wall ratio | CPU ratio |",
        "|---|---|--:|--:|--:|--:|--:|:-:|--:|--:|",
    ]
    for repo, rows in repo_rows:
        base = rows[0]
        for r in rows:
            peer = not r["label"].startswith("`capstan")
            lines.append("| %s | %s | %d | %s | %s | %.0f | %s | %d | %s | %s |" % (
                repo, r["label"], r["files"], cc.fmt_ms(r["wall"]), cc.fmt_ms(r["cpu"]),
                r["rss"] / 1e6, "%.0f" % r["rate"] if r["rate"] >= 10 else "%.1f" % r["rate"],
                r["exit"],
                "**%.1f×**" % (r["wall"] / base["wall"]) if peer else "",
                "%.1f×" % (r["cpu"] / base["cpu"]) if peer else ""))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=5, help="repetitions per tool (default 5)")
    ap.add_argument("--no-write", action="store_true", help="print only")
    ap.add_argument("--quick", action="store_true",
                    help="50 generated files instead of 500, for trying the script (never written)")
    a = ap.parse_args()
    if a.reps < 1:
        die("--reps must be at least 1")

    check_urdf = os.environ.get("CHECK_URDF") or shutil.which("check_urdf")
    if not check_urdf:
        die("check_urdf not found: run `sudo bash scripts/setup-peers.sh` (liburdfdom-tools)")
    py = cc.peer_python()
    if not py:
        die("no peer Python: set CAPSTAN_PYTHON or run scripts/setup-peers.sh (<repo>/.venv)")
    corpus = os.path.abspath(os.path.join(shared_dir(), "corpus", "ros2_control_demos"))
    if not os.path.isdir(corpus):
        die("no corpus at %s (set CAPSTAN_SHARED)" % corpus)
    capstan = build()
    time_bin = gnu_time()
    if not time_bin:
        note("no GNU time: max RSS from wait4 includes this Python's own RSS")
    sh = shutil.which("sh") or "/bin/sh"
    xacro = os.path.join(REPO, "tools", "peers", "xacro.py")
    n_gen = 50 if a.quick else 500

    robots, expanded, corpus_exit, corpus_summary, corpus_codes = prepare_corpus(capstan, check_urdf, py, corpus)
    note("corpus: %d top-level robots (of %d xacro/URDF files)" % (len(robots), count_robot_files(corpus)))
    files, planted, digest = generate(n_gen)
    defects = check_generated(capstan, check_urdf, files, planted)
    gen_bytes = sum(os.path.getsize(f) for f in files)
    gen_links = 0
    for f in files:
        with open(f, "rb") as fh:
            gen_links += fh.read().count(b"<link ")

    load_before = cc.load()
    started = datetime.datetime.now().astimezone()
    corpus_tools = [
        ("`capstan lint` (2 threads)", [capstan, "lint", corpus]),
        ("`capstan lint -j 1`", [capstan, "lint", "-j", "1", corpus]),
        ("reference xacro + check_urdf, per file", [sh, "-c", LOOP_XACRO, "sh", py, xacro, EXPANDED, corpus, *robots]),
        ("check_urdf alone, per pre-expanded file", [sh, "-c", LOOP_CHECK, "sh", *expanded]),
    ]
    gen_tools = [
        ("`capstan lint` (2 threads)", [capstan, "lint", OUT]),
        ("`capstan lint -j 1`", [capstan, "lint", "-j", "1", OUT]),
        ("check_urdf per file, `for` loop", [sh, "-c", LOOP_CHECK, "sh", *files]),
        ("check_urdf per file, `xargs -P 2`", [sh, "-c", XARGS_CHECK, "sh", *files]),
    ]
    note("timing the corpus (%d reps)" % a.reps)
    corpus_rows = summarize(measure(corpus_tools, a.reps, time_bin), len(robots))
    note("timing the generated repository (%d reps)" % a.reps)
    gen_rows = summarize(measure(gen_tools, a.reps, time_bin), len(files))
    load_after = cc.load()

    ccap, ccap1 = corpus_rows[0], corpus_rows[1]
    cx, cchk = corpus_rows[2], corpus_rows[3]
    gcap, gcap1, gloop, gx = gen_rows
    n_rules = len([l for l in run([capstan, "rule"]).stdout.splitlines() if l.strip()])
    caught = [d for d in defects if d[3] != 0]
    r = lambda x, y: x["wall"] / y["wall"]
    rc = lambda x, y: x["cpu"] / y["cpu"]
    corpus_rel = os.path.relpath(corpus, REPO)
    lines = [
        SECTION,
        "",
        "What a CI job pays to check every robot of a repository: one `capstan lint",
        "FOLDER` (it walks the folder honouring `.gitignore`, expands each top-level",
        "xacro robot itself and lints the files it includes through it, on 2 threads",
        "by default), against the peers one process per file, one after the other",
        "as a shell `for` loop runs them, and `xargs -P 2` for check_urdf on the 2",
        "cores. The peers are handed the file list, so finding the files costs them",
        "nothing. Same run, the tools alternated in each repetition; medians of %d"
        % a.reps,
        "repetitions; CPU is user + system of the process and its children (wait4),",
        "max RSS the largest single process, %s; output to" % (
            "from GNU time's `%M` on an untimed\nwarm-up run" if time_bin else
            "from wait4 (it includes the harness's\nown Python, about 16 MB)"),
        "/dev/null. Ratio = that row's time / `capstan lint`'s (the first row of its",
        "repository).",
        "",
    ] + table([("ros2_control_demos (%d robots)" % len(robots), corpus_rows),
               ("generated, %d files (%.1f MB, %s links)" % (len(files), gen_bytes / 1e6, format(gen_links, ",")),
                gen_rows)]) + [
        "",
        "Ratios. Corpus: reference xacro + check_urdf per robot takes **%.1f×** the wall"
        " time of `capstan lint` on the folder (%.1f× its CPU; %.1f× the wall time of"
        " `capstan lint -j 1`); check_urdf alone on the already-expanded files %.1f× "
        "(CPU %.1f×), so %.0f%% of the peers' time is the reference xacro (one Python process"
        " per robot). Generated repository: the `for` loop of check_urdf takes **%.1f×**"
        " the wall time of `capstan lint` (CPU %.1f×; %.1f× `capstan lint -j 1`), and"
        " `xargs -P 2` %.1f× (CPU %.1f×). capstan lints %.0f files/s on the generated"
        " repository (%.0f with `-j 1`), check_urdf %.0f files/s in a loop and %.0f with"
        " `xargs -P 2`." % (
            r(cx, ccap), rc(cx, ccap), r(cx, ccap1), r(cchk, ccap), rc(cchk, ccap),
            100 * (1 - cchk["wall"] / cx["wall"]),
            r(gloop, gcap), rc(gloop, gcap), r(gloop, gcap1), r(gx, gcap), rc(gx, gcap),
            gcap["rate"], gcap1["rate"], gloop["rate"], gx["rate"]),
        "",
        "Per file: check_urdf spends %.1f ms of CPU per generated file, of which about"
        " %.1f ms is its per-process floor (what it spends on a small expanded corpus file);"
        " capstan spends %.1f ms per generated file (%.0f ms per MB) in one process. Threads:"
        " `capstan lint` on 2 threads took %.2f× the wall time of `-j 1` on the generated"
        " repository and `xargs -P 2` %.2f× the `for` loop's%s" % (
            1000 * gloop["cpu"] / len(files), 1000 * cchk["cpu"] / len(robots),
            1000 * gcap["cpu"] / len(files), 1000 * gcap["cpu"] / (gen_bytes / 1e6),
            r(gcap, gcap1), r(gx, gloop),
            ": the other jobs on the machine held the cores, so neither tool gained much"
            " from the second one, and the CPU ratios are the steadier comparison."
            if min(r(gcap, gcap1), r(gx, gloop)) > 0.8 else "."),
        "",
        "### What is compared",
        "",
        "- **Not the same work.** check_urdf reads one URDF into urdfdom's model, which"
        " rejects broken XML, missing required elements (such as a revolute joint's"
        " `<limit>`), duplicate names, joints naming unknown links and more than one root,"
        " and prints the tree; it reads no xacro, so the corpus needs the reference xacro"
        " first, and it accepts the physics, geometry, mesh and material defects below."
        " `capstan lint` runs its %d rules on every file (inertia, mass, limits, axes,"
        " geometry, meshes exist on disk, materials, transmissions and ros2_control,"
        " xacro arguments), expands xacro in-process and reports findings at their line"
        " in the included xacro file, and finds the files itself. The ratios are the"
        " cost of a CI job, not of equal checks: capstan does more per file." % n_rules,
        "- **Corpus.** `capstan lint %s` finds %d top-level robots among the folder's %d"
        " `.xacro`/`.urdf` files (the rest are included by them) and exits %d (%d errors,"
        " %d warnings: %s). The peer loop runs `tools/peers/xacro.py ROBOT -o OUT` (the"
        " reference xacro with the `$(find)` shim, `CAPSTAN_PACKAGE_PATH` set to the corpus)"
        " then `check_urdf OUT` for each of those robots; both accept all %d." % (
            corpus_rel, len(robots), count_robot_files(corpus), corpus_exit,
            corpus_summary["errors"], corpus_summary["warnings"], ", ".join(corpus_codes), len(robots)),
        "- **Generated repository** (`target/bench-lint-repo/`, seed %d, content digest"
        " `%s`): %d packages; %d URDFs of 10–300 links (log-uniform), arms, trees, legged"
        " and mobile robots with revolute, prismatic, continuous and fixed joints, about"
        " a third with visuals as meshes relative to the URDF (`../meshes/*.stl`, so U028"
        " stats them), a fifth with transmissions; a `.gitignore`d `build/` folder of %d"
        " extra copies, a quarter of them truncated, which the walk skips (checked: capstan"
        " lints exactly the %d files). Before timing the script checks that capstan reports"
        " each planted code in its file and nothing in the other %d, and that check_urdf"
        " accepts those %d; both tools exit non-zero on the repository (xargs says 123"
        " when any check_urdf failed)." % (
            SEED, digest, min(PACKAGES, len(files)), len(files), IGNORED, len(files),
            len(files) - len(planted), len(files) - len(planted)),
        "",
        "Planted defects, one per file: check_urdf rejects %d of the %d." % (len(caught), len(defects)),
        "",
        "| planted | code | capstan reports | check_urdf exit |",
        "|---|---|---|:-:|",
    ]
    what = dict(DEFECTS)
    for f, code, got, chk in defects:
        lines.append("| %s | %s | %s | %d |" % (what[code], code, ", ".join(got), chk))
    lines += [
        "",
        "Machine: %s, `nproc` = %d, shared with other builds and fuzzers (noisy: wall"
        " times stretch, CPU times less), load average %s before and %s after the timing;"
        " %s; check_urdf from liburdfdom-tools %s; reference xacro from the peer venv;"
        " capstan %s." % (
            cc.cpu_model(), os.cpu_count() or 0, load_before, load_after,
            " ".join(os.uname()[i] for i in (0, 2)), cc.deb_version("liburdfdom-tools"), cc.git_rev()),
        "",
        "Command: `python3 bench/lint_repo.py --reps %d%s` (with `CAPSTAN_PYTHON` set to the peer"
        " venv's interpreter, the corpus under `$CAPSTAN_SHARED` or `../shared`) — %s." % (
            a.reps, " --quick" if a.quick else "",
            started.strftime("%Y-%m-%d %H:%M %Z")),
        "",
    ]
    md = "\n".join(lines)
    print(md)
    if not a.no_write and not a.quick:
        cc.write_section(md, SECTION, "lint_repo")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Load files with MuJoCo's own loader and report what it built.

Usage: python tools/peers/mujoco_load.py [--summary] [--package NAME=DIR]... FILE...

For each FILE (MJCF, or URDF through MuJoCo's built-in URDF importer) runs
``mujoco.MjModel.from_xml_path(FILE)`` in a child process (so a crash or a
hang in one file cannot take the others down) and prints one JSON line:

  {"file": abs path, "ok": bool, "error": str|null, "mujoco": version,
   "nbody": int, "njnt": int, "ngeom": int, "ntendon": int, "neq": int,
   "nu": int, "mass": total body mass, "warnings": [MUJOCO_LOG.TXT lines]}

The counts are null when the load failed. Exit code: 0 when every file
loaded, 1 when any failed, 2 on bad usage.
--package NAME=DIR: load a copy of each file (in a scratch folder) with every
``package://NAME/`` replaced by ``DIR/`` -- MuJoCo itself does not resolve
package:// URIs. Only for files whose other paths are absolute (or absent).
--summary: also print to stderr how many loaded and the failures grouped by
their message with paths, names and numbers blanked out.
"""

import json
import os
import re
import subprocess
import sys
import tempfile

TIMEOUT = 300

ONE = r"""
import json, sys
import mujoco
path = sys.argv[1]
out = {"file": path, "ok": False, "error": None, "mujoco": mujoco.__version__,
       "nbody": None, "njnt": None, "ngeom": None, "ntendon": None, "neq": None,
       "nu": None, "mass": None}
try:
    m = mujoco.MjModel.from_xml_path(path)
except Exception as e:
    out["error"] = " ".join(str(e).split()) or type(e).__name__
else:
    out.update(ok=True, nbody=int(m.nbody), njnt=int(m.njnt), ngeom=int(m.ngeom),
               ntendon=int(m.ntendon), neq=int(m.neq), nu=int(m.nu),
               mass=float(m.body_mass.sum()))
print(json.dumps(out, sort_keys=True))
"""


def read_warnings(log):
    """The messages in a MUJOCO_LOG.TXT, without their time stamps."""
    try:
        with open(log, encoding="utf-8", errors="replace") as fh:
            text = fh.read()
    except OSError:
        return []
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line:
            out.append(re.sub(r"^(\w+) [^:]*\d\d:\d\d:\d\d \d{4}: ", r"\1: ", line))
    return out


def rewrite(path, packages, tmp):
    """A copy of path in tmp with package://NAME/ replaced by DIR/."""
    with open(path, encoding="utf-8", errors="surrogateescape") as fh:
        text = fh.read()
    for name, folder in packages.items():
        text = text.replace("package://%s/" % name, os.path.abspath(folder).rstrip("/") + "/")
    copy = os.path.join(tmp, "rewritten", os.path.basename(path))
    os.makedirs(os.path.dirname(copy), exist_ok=True)
    with open(copy, "w", encoding="utf-8", errors="surrogateescape") as fh:
        fh.write(text)
    return copy


def load(path, packages=None):
    path = os.path.abspath(path)
    blank = {"file": path, "ok": False, "error": None, "mujoco": None, "warnings": []}
    if not os.path.isfile(path):
        blank["error"] = "no such file: %s" % path
        return blank
    # MuJoCo appends its warnings to MUJOCO_LOG.TXT in the cwd: run in a
    # scratch folder and hand them back instead of littering the caller's.
    with tempfile.TemporaryDirectory(prefix="mujoco_load.") as tmp:
        target = rewrite(path, packages, tmp) if packages else path
        try:
            p = subprocess.run(
                [sys.executable, "-c", ONE, target],
                cwd=tmp,
                stdin=subprocess.DEVNULL,
                capture_output=True,
                timeout=TIMEOUT,
            )
        except subprocess.TimeoutExpired:
            blank["error"] = "timeout after %ds" % TIMEOUT
            return blank
        warnings = read_warnings(os.path.join(tmp, "MUJOCO_LOG.TXT"))
    blank["warnings"] = warnings
    lines = p.stdout.decode("utf-8", "replace").strip().splitlines()
    if p.returncode == 0 and lines:
        try:
            out = json.loads(lines[-1])
            out["file"] = path
            out["warnings"] = warnings
            return out
        except ValueError:
            pass
    err = " ".join(p.stderr.decode("utf-8", "replace").split())[-500:]
    blank["error"] = "loader process exited %d: %s" % (p.returncode, err)
    return blank


def reason(error):
    """A failure message with the specifics blanked, for grouping."""
    s = re.sub(r"'[^']*'", "'…'", error)
    s = re.sub(r"/\S+", "<path>", s)
    s = re.sub(r"\b(line|column|Element|Object)\s+(name\s+)?'?\S+'?", r"\1 …", s)
    s = re.sub(r"\d+", "N", s)
    return s


def main(argv):
    summary, packages, files = False, {}, []
    usage = "usage: mujoco_load.py [--summary] [--package NAME=DIR]... FILE..."
    args = iter(argv)
    for a in args:
        if a == "--summary":
            summary = True
        elif a == "--package" or a.startswith("--package="):
            spec = a.split("=", 1)[1] if a.startswith("--package=") else next(args, "")
            name, sep, folder = spec.partition("=")
            if not sep or not name or not folder:
                print(usage, file=sys.stderr)
                return 2
            packages[name] = folder
        elif a.startswith("-"):
            print(usage, file=sys.stderr)
            return 2
        else:
            files.append(a)
    if not files:
        print(usage, file=sys.stderr)
        return 2
    results = []
    for path in files:
        r = load(path, packages)
        results.append(r)
        print(json.dumps(r, sort_keys=True), flush=True)
    failed = [r for r in results if not r["ok"]]
    if summary:
        groups = {}
        for r in failed:
            groups.setdefault(reason(r["error"] or ""), []).append(r["file"])
        print("mujoco_load: %d of %d loaded" % (len(results) - len(failed), len(results)), file=sys.stderr)
        for msg, files in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
            print("  %3d  %s" % (len(files), msg), file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
"""urdfdom's view of a URDF's link/joint tree, as JSON (the tree oracle).

Usage: python tools/peers/urdfdom_tree.py FILE

Prints one JSON object:
  {"ok": bool, "robot": name|null, "links": [sorted names],
   "joints": [{"name", "parent", "child"} sorted by name], "error": str|null}

- ok / robot / links come from ``check_urdf`` (its exit code, its
  "robot name is:" line and the link tree it prints);
- joints come from ``urdf_to_graphviz FILE OUT`` (``urdf_to_graphiz`` on older
  urdfdom), run in a temporary folder: its .gv has one ``"parent" -> "joint"
  [label=...]`` edge followed by one ``"joint" -> "child"`` edge per joint.
  (It also tries to run ``dot`` for a PDF; that failing is harmless.)
Exit code: 0 when the JSON was printed (whatever "ok" says), 2 on bad usage or
a missing tool.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

TIMEOUT = 120
ROBOT = re.compile(r"^robot name is: (.*)$")
ROOT = re.compile(r"^root Link: (.*) has \d+ child\(ren\)$")
CHILD = re.compile(r"^\s*child\(\d+\):  (.*)$")
EDGE = re.compile(r'^"(.*)" -> "(.*?)"( \[label=.*\])?;?$')


def run(cmd, cwd=None):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=TIMEOUT)
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def error_text(out, err):
    lines = [ln.strip() for ln in (err + "\n" + out).splitlines()]
    lines = [ln for ln in lines if ln and not ln.startswith("WARNING: The executable")]
    picked = [ln for ln in lines if re.match(r"(?i)^(error|\[error\])", ln)] or lines
    return "\n".join(picked) or "failed without a message"


def parse_check_urdf(out):
    robot, links = None, []
    for line in out.splitlines():
        m = ROBOT.match(line)
        if m:
            robot = m.group(1)
            continue
        m = ROOT.match(line)
        if m:
            links.append(m.group(1))
            continue
        m = CHILD.match(line)
        if m:
            links.append(m.group(1))
    return robot, links


def parse_gv(text):
    """Return [(joint, parent, child)] from urdfdom's graphviz output."""
    joints, pending = [], None
    for line in text.splitlines():
        m = EDGE.match(line.strip())
        if not m:
            continue
        src, dst, label = m.groups()
        if label is not None:  # parent link -> joint, carries the origin label
            pending = (dst, src)
        elif pending is not None and pending[0] == src:  # joint -> child link
            joints.append((src, pending[1], dst))
            pending = None
    return joints


def tree(path):
    result = {"ok": False, "robot": None, "links": [], "joints": [], "error": None}
    check = shutil.which("check_urdf")
    graph = shutil.which("urdf_to_graphviz") or shutil.which("urdf_to_graphiz")
    if not check or not graph:
        raise FileNotFoundError("check_urdf / urdf_to_graphviz not on PATH (install liburdfdom-tools)")
    path = os.path.abspath(path)
    if not os.path.isfile(path):
        result["error"] = "no such file: %s" % path
        return result

    with tempfile.TemporaryDirectory(prefix="urdfdom_tree.") as tmp:
        rc, out, err = run([check, path], cwd=tmp)
        robot, links = parse_check_urdf(out)
        result["robot"] = robot
        result["links"] = sorted(links)
        if rc != 0:
            result["error"] = error_text(out, err)
            result["links"] = []
            return result

        cmd = [graph, path]
        if os.path.basename(graph) == "urdf_to_graphviz":
            cmd.append(os.path.join(tmp, "tree"))
        rc, out, err = run(cmd, cwd=tmp)
        gvs = sorted(f for f in os.listdir(tmp) if f.endswith(".gv"))
        if not gvs:
            result["error"] = "urdf_to_graphviz wrote no .gv: " + error_text(out, err)
            return result
        with open(os.path.join(tmp, gvs[0]), encoding="utf-8", errors="replace") as fh:
            joints = parse_gv(fh.read())

    result["joints"] = [
        {"name": n, "parent": p, "child": c} for n, p, c in sorted(joints)
    ]
    if len(joints) != max(len(links) - 1, 0):
        result["error"] = "tree has %d links but %d joints were read from the .gv" % (
            len(links),
            len(joints),
        )
        return result
    result["ok"] = True
    return result


def main(argv):
    if len(argv) != 1 or argv[0].startswith("-"):
        print("usage: urdfdom_tree.py FILE", file=sys.stderr)
        return 2
    try:
        result = tree(argv[0])
    except FileNotFoundError as e:
        print("urdfdom_tree: %s" % e, file=sys.stderr)
        return 2
    except subprocess.TimeoutExpired as e:
        result = {"ok": False, "robot": None, "links": [], "joints": [], "error": "timeout: %s" % e}
    print(json.dumps(result, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
"""The mesh cache of `convert --to mjcf` (issue 14 item 4), binaries side by side.

Usage: python3 bench/mesh_cache.py BIN[,BIN...] [REPS]

For example-robot-data's panda and TwoDofs (COLLADA visuals): a first convert
into an empty folder, then a second into the same folder, per binary, the
binaries alternating; medians of wall and CPU (user + sys) time, the OBJ files
the first run wrote and how many of them the second rewrote (inode changed).
Needs CAPSTAN_PYTHON (the peer venv with example-robot-data).
"""

import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WANTED = {"panda": "panda_description/urdf/panda.urdf", "TwoDofs": "TwoDofs.urdf"}


def timed(argv):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(argv, capture_output=True, check=False)
    wall = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def objs(d):
    m = os.path.join(d, "robot_meshes")
    if not os.path.isdir(m):
        return {}
    return {n: os.stat(os.path.join(m, n)).st_ino for n in os.listdir(m) if n.endswith(".obj")}


def main():
    py = os.environ.get("CAPSTAN_PYTHON")
    if not py or len(sys.argv) < 2:
        sys.exit(__doc__)
    bins = sys.argv[1].split(",")
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 9
    script = os.path.join(REPO, "tools", "peers", "erd_urdfs.py")
    files = subprocess.run([py, script], capture_output=True, text=True, check=True).stdout.split()
    pk = subprocess.run([py, script, "--packages"], capture_output=True, text=True, check=True)
    flags = [a for l in pk.stdout.splitlines() if "=" in l for a in ("--package", l)]
    res, counts = {}, {}
    for _ in range(reps):
        for label, suffix in WANTED.items():
            f = [x for x in files if x.endswith(suffix)][0]
            for b in bins:
                d = tempfile.mkdtemp(prefix="capstan-mesh-cache-")
                argv = [b, "convert", "--to", "mjcf", f, "-o", os.path.join(d, "robot.xml")] + flags
                res.setdefault((label, b, "first"), []).append(timed(argv))
                before = objs(d)
                res.setdefault((label, b, "second"), []).append(timed(argv))
                after = objs(d)
                counts[(label, b)] = (len(before), sum(1 for n in before if after.get(n) != before[n]))
                shutil.rmtree(d)
    print("| robot | binary | first wall ms | first CPU ms | second wall ms | second CPU ms | OBJ written | rewritten by the second |")
    print("|---|---|--:|--:|--:|--:|--:|--:|")
    for label in WANTED:
        for b in bins:
            med = lambda run, k: 1000 * statistics.median(x[k] for x in res[(label, b, run)])
            n, again = counts[(label, b)]
            print("| %s | %s | %.0f | %.0f | %.0f | %.0f | %d | %d |" % (
                label, b, med("first", 0), med("first", 1), med("second", 0), med("second", 1), n, again))
    print("\nload %s, nproc %d, %d reps" % (" ".join("%.2f" % x for x in os.getloadavg()), os.cpu_count() or 0, reps))


if __name__ == "__main__":
    main()

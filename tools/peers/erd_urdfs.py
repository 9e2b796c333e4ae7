#!/usr/bin/env python3
"""List the URDF files shipped by the ``example-robot-data`` Python package.

Usage:
  python tools/peers/erd_urdfs.py              absolute URDF paths, sorted, one a line
  python tools/peers/erd_urdfs.py --packages   NAME=DIR lines that resolve every
                                               package://NAME/... URI in them
  python tools/peers/erd_urdfs.py --prefix     the install prefix (for AMENT_PREFIX_PATH)

The wheel (built with cmeel) installs the robots under
``<site-packages>/cmeel.prefix/share/example-robot-data/robots/``, with one
``package.xml`` at ``share/example-robot-data/`` whose <name> is
``example_robot_descriptions`` -- not the ``example-robot-data`` that the
URDFs' URIs use, so an upward package.xml search does not resolve them; the
ament index entry ``share/ament_index/resource_index/packages/example-robot-data``
does (AMENT_PREFIX_PATH=<prefix>).

``--packages`` derives the mapping from the URIs actually used: a name is
mapped to ``share/NAME`` or ``share/example-robot-data/robots/NAME`` when that
folder exists.  URIs with an empty package name (``package:///...``) or a name
that cannot be mapped are reported on stderr.
Run it with the peer venv's interpreter (CAPSTAN_PYTHON).
"""

import os
import re
import sys
from importlib.metadata import PackageNotFoundError, distribution

DIST = "example-robot-data"
URI = re.compile(r"""package://([^/"'\s]*)/""")


def share_dir():
    try:
        dist = distribution(DIST)
    except PackageNotFoundError:
        sys.exit("erd_urdfs: the %s Python package is not installed" % DIST)
    for f in dist.files or ():
        parts = f.parts
        if parts[-1] == "package.xml" and len(parts) >= 2 and parts[-2] == DIST:
            return os.path.dirname(os.path.abspath(f.locate()))
    sys.exit("erd_urdfs: no share/%s/package.xml in the %s distribution" % (DIST, DIST))


def urdfs(share):
    dist = distribution(DIST)
    out = set()
    for f in dist.files or ():
        if str(f).endswith(".urdf"):
            p = os.path.abspath(f.locate())
            if p.startswith(share + os.sep) and os.path.isfile(p):
                out.add(p)
    return sorted(out)


def packages(share, files):
    robots = os.path.join(share, "robots")
    shares = os.path.dirname(share)
    used = {}
    for path in files:
        with open(path, encoding="utf-8", errors="replace") as fh:
            for name in URI.findall(fh.read()):
                used.setdefault(name, path)
    mapping = {}
    for name in sorted(used):
        if not name:
            print("erd_urdfs: empty package name (package:///...) in %s" % used[name], file=sys.stderr)
            continue
        for cand in (os.path.join(shares, name), os.path.join(robots, name)):
            if os.path.isdir(cand):
                mapping[name] = cand
                break
        else:
            print("erd_urdfs: cannot map package '%s' (used in %s)" % (name, used[name]), file=sys.stderr)
    return mapping


def main(argv):
    if len(argv) > 1 or (argv and argv[0] not in ("--packages", "--prefix")):
        print("usage: erd_urdfs.py [--packages | --prefix]", file=sys.stderr)
        return 2
    share = share_dir()
    if argv == ["--prefix"]:
        print(os.path.dirname(os.path.dirname(share)))
        return 0
    files = urdfs(share)
    if argv == ["--packages"]:
        for name, folder in packages(share, files).items():
            print("%s=%s" % (name, folder))
    else:
        for p in files:
            print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

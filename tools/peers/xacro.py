#!/usr/bin/env python3
"""Run the reference xacro (PyPI ``xacro``) with the ament_index_python shim.

Usage: python tools/peers/xacro.py FILE [name:=value ...] -o OUT
       (any other xacro option works too)

``$(find pkg)`` is resolved by tools/xacro_shim/ament_index_python: package
folders are found by scanning CAPSTAN_PACKAGE_PATH (colon-separated) for
package.xml, then ROS_PACKAGE_PATH, then AMENT_PREFIX_PATH.
Run it with the peer venv's interpreter (CAPSTAN_PYTHON).
"""

import os
import sys

_here = os.path.dirname(os.path.abspath(__file__))
_shim = os.path.join(os.path.dirname(_here), "xacro_shim")

# This file is called xacro.py: drop its own folder from the path so that
# ``import xacro`` finds the real package, and put the shim first.
sys.path[:] = [p for p in sys.path if os.path.abspath(p or os.curdir) != _here]
sys.path.insert(0, _shim)

import xacro  # noqa: E402

if __name__ == "__main__":
    sys.argv[0] = "xacro"
    sys.exit(xacro.main())

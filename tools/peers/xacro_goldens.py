#!/usr/bin/env python3
"""Regenerate the golden outputs of tests/xacro/*.xacro with the reference xacro.

Usage (from the repository root, with the peer venv's Python):
    python tools/peers/xacro_goldens.py

For each tests/xacro/NAME.xacro (with optional NAME.args, one NAME:=VALUE per
line) it writes NAME.urdf (the reference's output) or, when the reference
fails, NAME.err (its exit status, then its stderr). The environment is fixed:
CAPSTAN_XT_VAR=envval, and CAPSTAN_PACKAGE_PATH=tests/xacro/inc for $(find).
"""

import os as _os
import os
import subprocess
import sys

REPO_ABS = _os.path.abspath(_os.path.join(_os.path.dirname(__file__), '..', '..'))

here = os.path.dirname(os.path.abspath(__file__))
xacro = os.path.join(here, "xacro.py")
tests = os.path.join("tests", "xacro")

env = dict(os.environ, CAPSTAN_XT_VAR="envval", CAPSTAN_PACKAGE_PATH=os.path.join(tests, "inc"))
env.pop("CAPSTAN_XT_NOPE", None)
for name in sorted(os.listdir(tests)):
    if not name.endswith(".xacro"):
        continue
    base = os.path.join(tests, name[: -len(".xacro")])
    args = []
    if os.path.exists(base + ".args"):
        args = [l.strip() for l in open(base + ".args") if l.strip()]
    p = subprocess.run([sys.executable, xacro, os.path.join(tests, name)] + args,
                       capture_output=True, text=True, env=env)
    for ext in (".urdf", ".err"):
        if os.path.exists(base + ext):
            os.remove(base + ext)
    if p.returncode == 0:
        # Absolute paths of this checkout become <REPO>, so goldens do not
        # depend on where the repository is cloned.
        open(base + ".urdf", "w").write(p.stdout.replace(REPO_ABS, "<REPO>"))
    else:
        open(base + ".err", "w").write(f"{p.returncode}\n{p.stderr}".replace(REPO_ABS, "<REPO>"))

# The Shadow Hand (tests/xacro/shadow): one golden per line of cases.txt,
# expanded from share/ (where $(find sr_description) resolves), with
# PYTHONHASHSEED=0 because the files build sets of strings.
shadow = os.path.join(tests, "shadow")
share = os.path.join(shadow, "share")
expected = os.path.join(shadow, "expected")
os.makedirs(expected, exist_ok=True)
shadow_env = dict(env, CAPSTAN_PACKAGE_PATH=".", PYTHONHASHSEED="0")
for line in open(os.path.join(shadow, "cases.txt")):
    words = line.split()
    if not words or words[0].startswith("#"):
        continue
    name, file, args = words[0], words[1], words[2:]
    p = subprocess.run([sys.executable, os.path.abspath(xacro), file] + args,
                       capture_output=True, text=True, env=shadow_env, cwd=share)
    if p.returncode != 0:
        sys.exit(f"reference xacro failed on shadow case {name}:\n{p.stderr}")
    open(os.path.join(expected, name + ".urdf"), "w").write(p.stdout)


#!/usr/bin/env bash
# Install the peer tools that judge capstan's output:
#   - Debian: liburdfdom-tools (check_urdf, urdf_to_graphiz), libxml2-utils (xmllint),
#     chromium (headless screenshots of the HTML report and SVG pictures),
#     time (/usr/bin/time -v: peak memory of the limit tests)
#   - a Python venv with the pins in tools/peers/requirements.txt
#     (mujoco, xacro, example-robot-data, jsonschema, pyyaml, trimesh, pycollada, Pillow)
#
# Idempotent: work already done is skipped, so a re-run takes about a second.
# Env:
#   CAPSTAN_VENV   where the venv goes (default: <repo>/.venv)
#   PYTHON3        interpreter used to create the venv (default: python3)
# Prints the installed versions at the end; everything else only on failure.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${CAPSTAN_VENV:-$REPO/.venv}"
REQ="$REPO/tools/peers/requirements.txt"
PYTHON3="${PYTHON3:-python3}"
STAMP="$VENV/.capstan-peers.stamp"

log="$(mktemp)"
trap 'rm -f "$log"' EXIT

fail() {
    echo "setup-peers: $*" >&2
    if [ -s "$log" ]; then
        echo "---- log ----" >&2
        tail -n 60 "$log" >&2
    fi
    exit 1
}

as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    elif command -v sudo >/dev/null 2>&1; then
        sudo "$@"
    else
        fail "need root (or sudo) to run: $*"
    fi
}

# ---- Debian packages -------------------------------------------------------
apt_pkgs=()
for tool in check_urdf urdf_to_graphiz; do
    command -v "$tool" >/dev/null 2>&1 || { apt_pkgs+=(liburdfdom-tools); break; }
done
command -v xmllint >/dev/null 2>&1 || apt_pkgs+=(libxml2-utils)
command -v chromium >/dev/null 2>&1 || apt_pkgs+=(chromium)
[ -x /usr/bin/time ] || apt_pkgs+=(time)
if ! command -v "$PYTHON3" >/dev/null 2>&1; then
    apt_pkgs+=(python3 python3-venv)
    PYTHON3=python3
elif [ ! -x "$VENV/bin/python" ] && ! "$PYTHON3" -c 'import venv, ensurepip' >/dev/null 2>&1; then
    apt_pkgs+=(python3-venv)
fi

if [ "${#apt_pkgs[@]}" -gt 0 ]; then
    command -v apt-get >/dev/null 2>&1 || fail "missing ${apt_pkgs[*]} and no apt-get"
    as_root apt-get update -qq >"$log" 2>&1 || fail "apt-get update failed"
    as_root env DEBIAN_FRONTEND=noninteractive \
        apt-get install -y -qq --no-install-recommends "${apt_pkgs[@]}" >>"$log" 2>&1 \
        || fail "apt-get install ${apt_pkgs[*]} failed"
    : >"$log"
fi
[ -x /usr/bin/time ] || fail "/usr/bin/time still missing after apt-get install"
for tool in check_urdf urdf_to_graphiz xmllint chromium; do
    command -v "$tool" >/dev/null 2>&1 || fail "$tool still missing after apt-get install"
done

# ---- Python venv -----------------------------------------------------------
[ -f "$REQ" ] || fail "missing $REQ"
want="$( { sha256sum "$REQ" | cut -d' ' -f1; "$PYTHON3" -c 'import sys; print(sys.version)'; } 2>/dev/null || true)"
if [ -x "$VENV/bin/python" ] && [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$want" ] \
    && "$VENV/bin/python" -c 'import mujoco, xacro, jsonschema, yaml, trimesh, collada, PIL' >/dev/null 2>&1; then
    : # already done
else
    if [ ! -x "$VENV/bin/python" ]; then
        "$PYTHON3" -m venv "$VENV" >"$log" 2>&1 || fail "python3 -m venv $VENV failed"
    fi
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r "$REQ" >>"$log" 2>&1 \
        || fail "pip install -r $REQ failed"
    "$VENV/bin/python" -c 'import mujoco, xacro, jsonschema, yaml, trimesh, collada, PIL' >>"$log" 2>&1 \
        || fail "venv installed but imports fail"
    printf '%s\n' "$want" >"$STAMP"
    : >"$log"
fi

# ---- versions --------------------------------------------------------------
deb_version() { dpkg-query -W -f='${Version}' "$1" 2>/dev/null || echo "?"; }
echo "peers: liburdfdom-tools $(deb_version liburdfdom-tools), libxml2-utils $(deb_version libxml2-utils), chromium $(deb_version chromium)"
# `chromium --version` from a fresh profile: a first run writes into the
# user-data folder, which must not be the user's.
chromium_profile="$(mktemp -d)"
echo "peers: $(chromium --headless --no-sandbox --user-data-dir="$chromium_profile" --version 2>/dev/null || echo 'chromium --version failed')"
rm -rf "$chromium_profile"
"$VENV/bin/python" - <<'EOF'
import sys
from importlib.metadata import version
names = ["mujoco", "xacro", "example-robot-data", "jsonschema", "PyYAML", "trimesh", "pycollada", "pillow"]
print("peers: python %s at %s" % (sys.version.split()[0], sys.prefix))
print("peers: " + ", ".join("%s %s" % (n, version(n)) for n in names))
EOF

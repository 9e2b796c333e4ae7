#!/bin/sh
# Rebuilds fuzz/seeds/ (see seed.py). CORPUS: the real-robot folder
# (optional), e.g. the ros2_control demos.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
if [ -n "${CORPUS:-}" ]; then
    exec python3 "$here/seed.py" --corpus "$CORPUS" "$@"
fi
exec python3 "$here/seed.py" "$@"

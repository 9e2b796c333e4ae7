#!/usr/bin/env bash
# The project's test command: every test target, release profile (the
# corpus and peer tests are heavy in debug), all failures reported rather
# than stopping at the first failing test binary. Extra arguments go to
# cargo test.
# Peer-backed tests find their tools through CAPSTAN_PYTHON, CAPSTAN_SHARED
# and PATH; with CAPSTAN_REQUIRE_PEERS=1 a missing peer is a failure, not a skip
# (see tools/peers/README.md).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
exec cargo test --release --no-fail-fast "$@"

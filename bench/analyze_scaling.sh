#!/usr/bin/env bash
# capstan lint and analyze on n-joint chains with n + 1 open tendons (tendon
# k reaching axis k over its own idlers: about n²/2 wraps), whole process:
# wall time, CPU time (user + system, which other jobs on a shared machine
# disturb less) and peak RSS from GNU time. With BASELINE=path/to/capstan the
# baseline build runs each command right after this one, on the same file.
# Then the in-process phase times of the analysis core. Prints markdown.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
cd "$repo"
cargo build --release --quiet --example gen_robot --example coupling_bench
cargo build --release --quiet
bin=target/release/capstan
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
measure() { # prints "wall cpu rss_mb" for one run of "$@" (stdout discarded)
  /usr/bin/time -f '%e %U %S %M' -o "$tmp/time" "$@" > /dev/null 2>&1 || true
  awk '{printf "%.2f %.2f %d\n", $1, $2 + $3, $4 / 1024}' "$tmp/time"
}
header="| n | wraps | file MB | command | wall s | CPU s | max RSS MB |"
[ -n "${BASELINE:-}" ] && header="$header baseline wall s | baseline CPU s | baseline max RSS MB |"
echo "$header"
echo "$header" | sed 's/[^|][^|]*/--:/g'
for n in ${SIZES:-10 100 300 500 1000}; do
  f="$tmp/chain$n.urdf"
  target/release/examples/gen_robot tendon-chain "$n" > "$f"
  wraps=$(grep -o '<capstan:wrap ' "$f" | wc -l)
  mb=$(awk -v b="$(stat -c %s "$f")" 'BEGIN{printf "%.1f", b/1e6}')
  for cmd in "lint" "analyze --format json"; do
    read -r w c m < <(measure "$bin" $cmd "$f")
    row="| $n | $wraps | $mb | \`$cmd\` | $w | $c | $m |"
    if [ -n "${BASELINE:-}" ]; then
      read -r bw bc bm < <(measure timeout "${BASELINE_TIMEOUT:-300}" "$BASELINE" $cmd "$f")
      row="$row $bw | $bc | $bm |"
    fi
    echo "$row"
  done
done
echo
echo "Analysis core in-process (\`cargo run --release --example coupling_bench\`):"
echo
echo '```'
target/release/examples/coupling_bench ${SIZES:-10 100 300 500 1000}
echo '```'
echo
echo "$(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%Y-%m-%d)."

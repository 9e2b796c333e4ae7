#!/usr/bin/env bash
# capstan analyze on n-joint chains with n + 1 open tendons (tendon k
# reaching axis k: about n²/2 wraps), whole process, plus the in-process
# phase times of the analysis core. Prints markdown.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
cd "$repo"
cargo build --release --quiet --example gen_robot --example coupling_bench
cargo build --release --quiet
bin=target/release/capstan
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| n | wraps | file MB | lint s | lint max RSS MB | analyze --format json s | analyze max RSS MB | JSON MB |"
echo "|--:|--:|--:|--:|--:|--:|--:|--:|"
for n in ${SIZES:-10 100 300 1000}; do
  f="$tmp/chain$n.urdf"
  target/release/examples/gen_robot tendon-chain "$n" > "$f"
  wraps=$(grep -o '<capstan:wrap ' "$f" | wc -l)
  mb=$(awk -v b="$(stat -c %s "$f")" 'BEGIN{printf "%.1f", b/1e6}')
  read -r lt lm < <(/usr/bin/time -f '%e %M' "$bin" lint "$f" 2>&1 >/dev/null | tail -n 1)
  read -r at am < <(/usr/bin/time -f '%e %M' "$bin" analyze "$f" --format json 2>&1 >"$tmp/out.json" | tail -n 1)
  jmb=$(awk -v b="$(stat -c %s "$tmp/out.json")" 'BEGIN{printf "%.1f", b/1e6}')
  echo "| $n | $wraps | $mb | $lt | $((lm / 1024)) | $at | $((am / 1024)) | $jmb |"
done
echo
echo "Analysis core in-process (\`cargo run --release --example coupling_bench\`):"
echo
echo '```'
target/release/examples/coupling_bench ${SIZES:-10 100 300 1000}
echo '```'
echo
echo "$(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%Y-%m-%d)."

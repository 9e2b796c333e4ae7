#!/usr/bin/env bash
# Time and peak memory of every analysis output (analyze json/yaml/text/html,
# convert --to json/yaml/urdf/mjcf, graph dot/svg) and of lint, on the n-joint chain with
# n + 1 open tendons (about n²/2 wraps), for capstan and, when BASELINE names
# another capstan binary (an older build), for it in the same run,
# alternating the two. Prints markdown.
#   bash bench/analyze_outputs.sh [N]            (default N = 1000)
#   BASELINE=/path/to/old/capstan bash bench/analyze_outputs.sh 1000
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
cd "$repo"
n=${1:-1000}
cargo build --release --quiet --example gen_robot
cargo build --release --quiet
bin=$repo/target/release/capstan
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
f="$tmp/chain$n.urdf"
target/release/examples/gen_robot tendon-chain "$n" > "$f"
wraps=$(grep -o '<capstan:wrap ' "$f" | wc -l)
mb=$(awk -v b="$(stat -c %s "$f")" 'BEGIN{printf "%.1f", b/1e6}')
measure() { # BIN ARGS... -> "seconds MB output-MB"
  local b=$1; shift
  local r
  r=$(/usr/bin/time -f '%e %M' "$b" "$@" 2>&1 >"$tmp/out" | tail -n 1)
  read -r s kb <<<"$r"
  echo "$s $((kb / 1024)) $(awk -v b="$(stat -c %s "$tmp/out")" 'BEGIN{printf "%.1f", b/1e6}')"
}
echo "n = $n: $wraps wraps, $mb MB file"
echo
if [ -n "${BASELINE:-}" ]; then
  echo "| command | output MB | baseline s | baseline max RSS MB | capstan s | capstan max RSS MB | time ratio | memory ratio |"
  echo "|---|--:|--:|--:|--:|--:|--:|--:|"
else
  echo "| command | output MB | s | max RSS MB |"
  echo "|---|--:|--:|--:|"
fi
while IFS= read -r cmd; do
  # shellcheck disable=SC2086
  read -r s m o < <(measure "$bin" $cmd)
  if [ -n "${BASELINE:-}" ]; then
    # shellcheck disable=SC2086
    read -r bs bm _ < <(measure "$BASELINE" $cmd)
    rt=$(awk -v a="$bs" -v b="$s" 'BEGIN{printf "%.1f×", (b > 0 ? a / b : 0)}')
    rm_=$(awk -v a="$bm" -v b="$m" 'BEGIN{printf "%.1f×", (b > 0 ? a / b : 0)}')
    echo "| \`capstan ${cmd/$f/FILE}\` | $o | $bs | $bm | $s | $m | $rt | $rm_ |"
  else
    echo "| \`capstan ${cmd/$f/FILE}\` | $o | $s | $m |"
  fi
done <<CMDS
lint $f
analyze $f --format json
analyze $f --format yaml
analyze $f --format text
analyze $f --format html
convert $f --to json -o -
convert $f --to yaml -o -
convert $f --to urdf -o -
convert $f --to mjcf -o -
graph $f --format dot
graph $f --format svg
CMDS
echo
echo "$(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%Y-%m-%d)."

#!/usr/bin/env bash
# Time and peak memory of `capstan lint` on every file in tests/bad/
# (the issue's bound: none over a second or 100 MB). Prints a markdown table.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
cd "$repo"
cargo build --release --quiet
bin="$repo/target/release/capstan"
timer=/usr/bin/time
[ -x "$timer" ] || { echo "GNU time is missing: apt-get install -y time" >&2; exit 2; }
echo "| file | exit | wall s | max RSS MB |"
echo "|---|---|---|---|"
worst_t=0; worst_m=0
for f in tests/bad/*.urdf; do
  log=$(mktemp)
  set +e
  "$timer" -f '%e %M' -o "$log" "$bin" lint "$f" > /dev/null 2>&1
  rc=$?
  set -e
  read -r wall kb < <(tail -n 1 "$log"); rm -f "$log"
  mb=$(awk -v k="$kb" 'BEGIN{printf "%.1f", k/1024}')
  echo "| $(basename "$f") | $rc | $wall | $mb |"
  worst_t=$(awk -v a="$worst_t" -v b="$wall" 'BEGIN{print (b>a)?b:a}')
  worst_m=$(awk -v a="$worst_m" -v b="$mb" 'BEGIN{print (b>a)?b:a}')
done
echo
echo "Worst: ${worst_t} s, ${worst_m} MB ($(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg))."

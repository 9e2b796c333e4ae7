#!/usr/bin/env bash
# `capstan expand` against the reference xacro 2.1.1 (tools/peers/xacro.py):
# PR2 (bench/pr2: pr2.urdf.xacro, 50 includes), the corpus file with the
# largest output (ros2_control_demos example_13) and a generated file with N
# macro calls (default 5000). Checks that the
# outputs are byte-identical and prints mean wall times (process start
# included) and the ratio. Needs CAPSTAN_PYTHON (the peer venv) and ../shared.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
py=${CAPSTAN_PYTHON:?set CAPSTAN_PYTHON to the peer venv python}
corpus=${CAPSTAN_SHARED:-$repo/../shared}/corpus/ros2_control_demos
n=${1:-5000}
cd "$repo" && cargo build --release --quiet
bin="$repo/target/release/capstan"
tmp=$(mktemp -d)
"$py" - "$n" > "$tmp/gen.urdf.xacro" <<'PY'
import sys
n = int(sys.argv[1])
print('<?xml version="1.0"?>\n<robot name="gen" xmlns:xacro="http://www.ros.org/wiki/xacro">')
print('<xacro:property name="r" value="0.05"/>')
print('<xacro:macro name="seg" params="i parent *origin">')
print('<link name="l${i}"><visual><geometry><cylinder radius="${r}" length="${0.1*i}"/></geometry></visual>'
      '<inertial><mass value="${1.0/(i+1)}"/><inertia ixx="${r*r}" ixy="0" ixz="0" iyy="${r*r}" iyz="0" izz="${r*r/2}"/></inertial></link>')
print('<joint name="j${i}" type="revolute"><parent link="${parent}"/><child link="l${i}"/>'
      '<xacro:insert_block name="origin"/><limit lower="${-pi}" upper="${pi}" effort="1" velocity="1"/></joint>')
print('</xacro:macro>\n<link name="l0"/>')
for i in range(1, n + 1):
    print(f'<xacro:seg i="{i}" parent="l{i-1}"><origin xyz="0 0 ${{0.1*{i}}}" rpy="0 0 0"/></xacro:seg>')
print('</robot>')
PY
mean() { # mean wall seconds of "$@" over $RUNS runs
  local s e; s=$(date +%s.%N)
  for _ in $(seq "$RUNS"); do "$@" > /dev/null 2>&1; done
  e=$(date +%s.%N); echo "scale=4; ($e - $s) / $RUNS" | bc
}
row() { # name dir file runs_capstan runs_ref
  local name=$1 dir=$2 file=$3
  cd "$dir"
  "$bin" expand "$file" > "$tmp/a" 2> /dev/null
  CAPSTAN_PACKAGE_PATH=$dir "$py" "$repo/tools/peers/xacro.py" "$file" > "$tmp/b"
  cmp -s "$tmp/a" "$tmp/b" && same=yes || same=NO
  RUNS=$4 tc=$(RUNS=$4 mean "$bin" expand "$file")
  tr=$(RUNS=$5 CAPSTAN_PACKAGE_PATH=$dir mean "$py" "$repo/tools/peers/xacro.py" "$file")
  echo "| $name | $tc | $tr | $(echo "scale=1; $tr / $tc" | bc)x | $same |"
}
echo "| input | capstan s | reference s | ratio | identical |"
echo "|---|---|---|---|---|"
row "PR2 (pr2.urdf.xacro, 50 includes)" "$repo/bench/pr2/share" pr2_description/robots/pr2.urdf.xacro 100 10
row "ros2_control_demos example_13 (three_robots)" "$corpus" example_13/urdf/three_robots.urdf.xacro 50 5
row "generated, $n macro calls" "$tmp" gen.urdf.xacro 5 2
rm -rf "$tmp"

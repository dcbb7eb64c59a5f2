#!/usr/bin/env bash
# Runs a pipeline with a simulated world for 3 steps, writing every frame, and checks the
# ParaView series: frame 0 is the world before any action (t = 0, zero displacement), then
# one frame per step at t = 0.01, 0.02, 0.03 s.
set -euo pipefail
cli=$1
config=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/softafford-frames-XXXXXX")
trap 'rm -rf "$out"' EXIT
status=0
"$cli" run "$config" --set max_steps=3 --set output.frames_every=1 --out "$out" >/dev/null ||
  status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 1 ]; then
  echo "run of $config exited with status $status" >&2
  exit 1
fi
series="$out/frames/world_mesh.pvd"
times=$(grep -o 'timestep="[^"]*"' "$series" | cut -d'"' -f2 | tr '\n' ' ')
expected="0 0.01 0.02 0.03 "
if [ "$times" != "$expected" ]; then
  echo "$series lists timesteps '$times', expected '$expected'" >&2
  exit 1
fi
first="$out/frames/world/mesh_000000.vtu"
test -s "$first" || { echo "missing $first" >&2; exit 1; }
# Non-zero displacement values in a frame's DataArray.
nonzero() {
  awk '/Name="displacement"/{f=1;next} f&&/<\/DataArray>/{exit} f' "$1" |
    tr -s ' \t' '\n' | grep -cvE '^(-?0(\.0*)?(e[+-]?0+)?)?$' || true
}
# Frame 0 is the rest state; by frame 3 the tools have moved the tissue.
if [ "$(nonzero "$first")" -ne 0 ]; then
  echo "frame 0 has $(nonzero "$first") non-zero displacement values" >&2
  exit 1
fi
if [ "$(nonzero "$out/frames/world/mesh_000003.vtu")" -eq 0 ]; then
  echo "frame 3 shows no displacement" >&2
  exit 1
fi

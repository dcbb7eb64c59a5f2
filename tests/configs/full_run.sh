#!/usr/bin/env bash
# Runs a pipeline to its end; passes only when the task is achieved (exit status 0) and the
# summary's marker RMSE (where the task defines target positions) is below BOUND m.
set -uo pipefail
cli=$1
config=$2
bound=$3
out=$(mktemp -d "${TMPDIR:-/tmp}/softafford-full-XXXXXX")
trap 'rm -rf "$out"' EXIT
"$cli" run "$config" --out "$out" || { echo "$config: task not achieved" >&2; exit 1; }
rmse=$(grep '"marker_rmse_m"' "$out/summary.json" | sed 's/.*: *\([^,]*\),*/\1/')
echo "marker_rmse_m = $rmse (bound $bound)"
awk -v x="$rmse" -v b="$bound" 'BEGIN { exit !(x >= 0 && x < b) }' ||
  { echo "marker RMSE $rmse is not below $bound" >&2; exit 1; }

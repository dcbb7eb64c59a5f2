#!/usr/bin/env bash
# Runs a pipeline for at most 20 steps; passes when it ran and its summary says what its exit
# status says: 0 = a stop criterion was met (converged, not max_steps) within 20 steps,
# 1 = not achieved after exactly 20 steps (stop_reason max_steps); log.csv has a row per step.
# Exit 2 (configuration error) or 3 (runtime fault) fails.
set -uo pipefail
cli=$1
config=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/softafford-smoke-XXXXXX")
trap 'rm -rf "$out"' EXIT
"$cli" run "$config" --set max_steps=20 --out "$out"
status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 1 ]; then
  echo "smoke run of $config exited with status $status" >&2
  exit 1
fi
test -s "$out/summary.json" && test -s "$out/log.csv" && test -s "$out/config.resolved.yaml" ||
  { echo "a run output is missing" >&2; exit 1; }
field() { grep -m1 "^  \"$1\"" "$out/summary.json" | sed 's/.*: *\([^,]*\),*/\1/'; }
steps=$(field steps)
reason=$(field stop_reason)
converged=$(field converged)
rows=$(($(wc -l < "$out/log.csv") - 1))
echo "exit $status, steps $steps, stop_reason $reason, converged $converged, log rows $rows"
[ "$rows" -eq "$steps" ] || { echo "log.csv has $rows rows for $steps steps" >&2; exit 1; }
if [ "$status" -eq 1 ]; then
  [ "$steps" -eq 20 ] && [ "$reason" = '"max_steps"' ] && [ "$converged" = false ] ||
    { echo "exit 1 but not 20 steps ending at max_steps" >&2; exit 1; }
else
  [ "$steps" -le 20 ] && [ "$reason" != '"max_steps"' ] && [ "$converged" = true ] ||
    { echo "exit 0 but the summary does not say converged" >&2; exit 1; }
fi

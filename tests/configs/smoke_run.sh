#!/usr/bin/env bash
# Runs a pipeline for 20 steps; passes when it ran (exit 0: achieved, 1: not yet achieved)
# and wrote a summary. Exit 2 (configuration error) or 3 (runtime fault) fails.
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
test -s "$out/summary.json" && test -s "$out/log.csv" && test -s "$out/config.resolved.yaml"

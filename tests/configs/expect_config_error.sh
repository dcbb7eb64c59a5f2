#!/usr/bin/env bash
# Usage: expect_config_error.sh CLI CONFIG EXPECTED [ARGS...]
# Runs `CLI validate CONFIG ARGS...` and passes when it exits with status 2 (configuration
# error) and its stderr contains EXPECTED (a location, key and explanation).
set -uo pipefail
cli=$1
config=$2
expected=$3
shift 3
err=$("$cli" validate "$config" "$@" 2>&1 >/dev/null)
status=$?
if [ "$status" -ne 2 ]; then
  echo "expected exit status 2, got $status; stderr: $err" >&2
  exit 1
fi
case "$err" in
  *"$expected"*) ;;
  *) echo "stderr lacks '$expected': $err" >&2; exit 1 ;;
esac

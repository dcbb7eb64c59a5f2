#!/usr/bin/env bash
# Usage: expect_config_error.sh CLI CONFIG EXPECTED [ARGS...]
# Runs `CLI validate CONFIG ARGS...` and `CLI run CONFIG ARGS...` and passes when both exit
# with status 2 (configuration error) with the same diagnostics, which contain EXPECTED (a
# location, key and explanation): a pipeline `validate` rejects never starts a run, and one
# it accepts never fails `run` with a configuration error.
set -uo pipefail
cli=$1
config=$2
expected=$3
shift 3
out=$(mktemp -d "${TMPDIR:-/tmp}/softafford-error-XXXXXX")
trap 'rm -rf "$out"' EXIT
err=$("$cli" validate "$config" "$@" 2>&1 >/dev/null)
status=$?
run_err=$("$cli" run "$config" "$@" --out "$out/run" 2>&1 >/dev/null)
run_status=$?
if [ "$status" -ne 2 ] || [ "$run_status" -ne 2 ]; then
  echo "expected exit status 2 from validate and run, got $status and $run_status;" \
    "stderr: $err / $run_err" >&2
  exit 1
fi
if [ "$err" != "$run_err" ]; then
  echo "validate and run differ: '$err' vs '$run_err'" >&2
  exit 1
fi
case "$err" in
  *"$expected"*) ;;
  *) echo "stderr lacks '$expected': $err" >&2; exit 1 ;;
esac

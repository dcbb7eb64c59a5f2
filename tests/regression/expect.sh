#!/usr/bin/env bash
# Usage: expect.sh STATUS EXPECTED COMMAND [ARGS...]
# Runs COMMAND (with a temporary --out folder where it has "@OUT@") and passes when it exits
# with STATUS, its stderr contains EXPECTED, and every "error:" line of stderr starts with a
# location: FILE:LINE:COL with LINE >= 1, or "--set #N:1:COL".
set -uo pipefail
status_expected=$1
expected=$2
shift 2
out=$(mktemp -d "${TMPDIR:-/tmp}/softafford-regression-XXXXXX")
trap 'rm -rf "$out"' EXIT
args=()
for a in "$@"; do args+=("${a//@OUT@/$out/run}"); done
"${args[@]}" >"$out/stdout" 2>"$out/stderr"
status=$?
err=$(head -c 20000 "$out/stderr")
if [ "$status" -ne "$status_expected" ]; then
  echo "expected exit status $status_expected, got $status; stderr: $err" >&2
  exit 1
fi
if [ -n "$expected" ] && ! grep -qF -- "$expected" "$out/stderr"; then
  echo "stderr lacks '$expected': $err" >&2
  exit 1
fi
unlocated=$(grep -E ': error: ' "$out/stderr" |
  grep -vE '^([^: ]([^:]*[^: ])?:[1-9][0-9]*:[1-9][0-9]*|--set #[1-9][0-9]*:1:[1-9][0-9]*): error: ' || true)
if [ -n "$unlocated" ]; then
  echo "errors without a location:" >&2
  echo "$unlocated" | head -5 >&2
  exit 1
fi
long=$(awk 'length($0) > 8192 { print NR; exit }' "$out/stderr")
if [ -n "$long" ]; then
  echo "stderr line $long is longer than 8192 bytes" >&2
  exit 1
fi

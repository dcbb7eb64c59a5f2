#!/usr/bin/env bash
# Usage: many_keys.sh CLI N: validates a pipeline whose `output` map has N unknown keys
# (written to a temporary file); passes when that is exit status 2 with N errors counted, the
# first located at its key (a ctest timeout bounds the time: the loader was quadratic).
set -uo pipefail
cli=$1
n=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/softafford-keys-XXXXXX")
trap 'rm -rf "$dir"' EXIT
file="$dir/many_keys.yaml"
{
  echo "name: many_keys"
  echo "output:"
  seq 0 $((n - 1)) | sed 's/.*/  key&: 1/'
} >"$file"
"$cli" validate "$file" >/dev/null 2>"$dir/stderr"
status=$?
[ "$status" -eq 2 ] || { echo "expected exit status 2, got $status" >&2; head -5 "$dir/stderr" >&2; exit 1; }
# The CLI lists the first 200 errors and counts them all (n unknown keys + missing keys).
grep -q "^$file:3:3: error: output.key0 (pipeline): unknown key 'key0'" "$dir/stderr" ||
  { echo "the first unknown key is not reported at $file:3:3" >&2; head -5 "$dir/stderr" >&2; exit 1; }
listed=$(grep -c "^$file:[0-9]*:[0-9]*: error: " "$dir/stderr")
[ "$listed" -eq 200 ] || { echo "expected 200 listed errors, got $listed" >&2; exit 1; }
total=$(sed -n 's/^softafford: \([0-9]*\) configuration errors (the first 200 listed)$/\1/p' "$dir/stderr")
[ -n "$total" ] && [ "$total" -ge "$n" ] && [ "$total" -le $((n + 10)) ] ||
  { echo "expected about $n errors counted, got '$total'" >&2; tail -2 "$dir/stderr" >&2; exit 1; }

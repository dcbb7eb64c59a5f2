#!/usr/bin/env bash
# Usage: readme_examples.sh CLI SOURCE_DIR
# Runs every `softafford ...` command of SOURCE_DIR/README.md (lines of its code blocks that
# start with `softafford` or `build/bin/softafford`, and inline code spans that do) with CLI,
# from a scratch directory where configs/ and examples/ are the repository's, and fails
# unless each exits 0 (a run achieves its task, check-model passes, validate validates).
set -uo pipefail
cli=$(realpath "$1")
src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/softafford-readme-XXXXXX")
trap 'rm -rf "$work"' EXIT
ln -s "$src/configs" "$work/configs"
ln -s "$src/examples" "$work/examples"
mapfile -t commands < <(
  {
    grep -E '^(build/bin/)?softafford ' "$src/README.md"
    grep -oE '`(build/bin/)?softafford [^`]*`' "$src/README.md" | tr -d '`'
  } | sed -E 's/[[:space:]]+#.*$//' | awk '!seen[$0]++')
echo "${#commands[@]} commands in README.md"
# plugins, plugins distance, plugins pd, check-model, two runs, validate.
if [ "${#commands[@]}" -lt 7 ]; then
  echo "expected at least 7 softafford commands in README.md, found ${#commands[@]}" >&2
  exit 1
fi
failed=0
for command in "${commands[@]}"; do
  args=${command#build/bin/}
  args=${args#softafford }
  start=$(date +%s)
  (cd "$work" && eval "\"$cli\" $args" >"$work/output.txt" 2>&1)
  status=$?
  echo "exit $status in $(($(date +%s) - start)) s: $command"
  if [ "$status" -ne 0 ]; then
    echo "README example failed (exit status $status): $command" >&2
    tail -n 20 "$work/output.txt" >&2
    failed=1
  fi
done
exit $failed

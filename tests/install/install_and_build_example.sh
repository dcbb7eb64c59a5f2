#!/usr/bin/env bash
# Installs the SDK, CLI and plugins from BUILD_DIR into a temporary prefix, builds the
# out-of-tree example plugin against that prefix only (not the source tree), and runs its
# pipeline through the installed CLI with --plugin-path.
# usage: install_and_build_example.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/softafford-install-XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
test -x "$prefix/bin/softafford"
test -f "$prefix/include/softafford/plugin.hpp"
ls "$prefix"/lib*/cmake/SoftAfford/SoftAffordConfig.cmake >/dev/null

# The example sees only the installed prefix.
cmake -S "$source_dir/examples/custom_feature" -B "$work/example" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
cmake --build "$work/example" -j2 >"$work/build.log"
plugin="$work/example/softafford_polygon_area.so"
test -f "$plugin"
if grep -q "$source_dir/sdk/include" "$work/example/CMakeCache.txt" \
    "$work/example/CMakeFiles"/*/flags.make 2>/dev/null; then
  echo "example was configured against the source tree" >&2
  exit 1
fi

"$prefix/bin/softafford" plugins --plugin-path "$work/example" | grep "polygon_area" >/dev/null
"$prefix/bin/softafford" plugins pd | grep "youngs_modulus" >/dev/null
set +e
"$prefix/bin/softafford" run "$source_dir/examples/custom_feature/polygon_area.yaml" \
  --plugin-path "$work/example" --out "$work/run"
status=$?
set -e
cat "$work/run/summary.json"
if [ "$status" -ne 0 ]; then
  echo "example pipeline exited with status $status (0 = task achieved)" >&2
  exit 1
fi
grep -q '"converged": true' "$work/run/summary.json"
grep -q '"features\[0\]": "polygon_area"' "$work/run/summary.json"
echo "install + out-of-tree example: OK"

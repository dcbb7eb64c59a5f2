#!/usr/bin/env bash
# Installs the SDK, CLI and plugins from BUILD_DIR into a temporary prefix, builds the
# out-of-tree example plugins (examples/custom_feature, examples/custom_controller) against
# that prefix only (not the source tree), runs the controller's unit test (which creates the
# installed plugins by name through SoftAfford::testing) and both pipelines through the
# installed CLI with --plugin-path, checking the controller run's outcome figures.
# usage: install_and_build_example.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/softafford-install-XXXXXX")
trap 'rm -rf "$work"' EXIT
# On a failing step, show the tail of every log written so far (they are deleted on exit).
trap 'echo "install test: failed at line $LINENO: $BASH_COMMAND" >&2
      for f in "$work"/*.log; do [ -f "$f" ] && { echo "== $f" >&2; tail -n 40 "$f" >&2; }; done' ERR
prefix="$work/prefix"

cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
test -x "$prefix/bin/softafford"
test -f "$prefix/include/softafford/plugin.hpp"
test -f "$prefix/include/softafford/testing/plugin_loader.hpp"
ls "$prefix"/lib*/libsoftafford_testing.so >/dev/null
config=$(ls "$prefix"/lib*/cmake/SoftAfford/SoftAffordConfig.cmake)
# configure_package_config_file's prologue exactly once (a comment spelling its placeholder
# once made it appear twice).
prologues=$(grep -c "Expanded from @PACKAGE_INIT@" "$config")
if [ "$prologues" -ne 1 ]; then
  echo "$config holds the @PACKAGE_INIT@ prologue $prologues times, expected once" >&2
  exit 1
fi
# Only the installed prefix: no plugin directory of the build tree leaks in.
unset SOFTAFFORD_PLUGIN_PATH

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
# `softafford plot` finds its script in the installed prefix (share/softafford).
test -f "$prefix/share/softafford/plot_runs.py"
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  "$prefix/bin/softafford" plot "$work/run" --out "$work/plots" >"$work/plot.log"
  test "$(head -c 4 "$work/plots/loss.png" | od -An -c | tr -d ' ')" = '211PNG'
fi
"$prefix/bin/softafford" compare "$work/run" --json | grep "\"name\": \"custom_feature_polygon_area\"" >/dev/null

# The controller example: plugin, unit test, and its pipeline's figures.
cmake -S "$source_dir/examples/custom_controller" -B "$work/controller" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure-controller.log"
cmake --build "$work/controller" -j2 >"$work/build-controller.log"
test -f "$work/controller/softafford_damped_least_squares.so"
test -x "$work/controller/damped_least_squares_test"
if grep -q "$source_dir/sdk/include\|$build_dir" "$work/controller/CMakeCache.txt" \
    "$work/controller/CMakeFiles"/*/flags.make "$work/controller/CMakeFiles"/*/link.txt; then
  echo "controller example was configured against the source or build tree" >&2
  exit 1
fi
# The test links the installed libsoftafford_testing, which finds the installed plugins.
ldd "$work/controller/damped_least_squares_test" | grep "$prefix/lib.*/libsoftafford_testing.so" >/dev/null
ctest --test-dir "$work/controller" --output-on-failure >"$work/ctest-controller.log" || {
  cat "$work/ctest-controller.log" >&2
  exit 1
}
grep -q "100% tests passed" "$work/ctest-controller.log"
"$prefix/bin/softafford" plugins damped_least_squares --plugin-path "$work/controller" |
  grep "damping" >/dev/null
set +e
"$prefix/bin/softafford" run "$source_dir/examples/custom_controller/pretension_dls.yaml" \
  --plugin-path "$work/controller" --out "$work/run-controller" >"$work/run-controller.log" 2>&1
status=$?
set -e
if [ "$status" -ne 0 ]; then
  cat "$work/run-controller.log" "$work/run-controller/summary.json" >&2
  echo "controller example pipeline exited with status $status (0 = task achieved)" >&2
  exit 1
fi
summary="$work/run-controller/summary.json"
number() { sed -n "s/^  \"$1\": \([-0-9.e+]*\),\{0,1\}$/\1/p" "$summary"; }
steps=$(number steps)
final_loss=$(number final_loss)
echo "damped_least_squares on the pre-tension: $steps steps, final loss $final_loss"
grep -q '"controller": "damped_least_squares"' "$summary"
grep -q '"stop_reason": "feature_error_below"' "$summary"
# The figures of tests/examples/example_outcome_test.cpp (measured 133 steps, final loss
# 2.2e-10): the out-of-tree build behaves as the one in the tree.
awk -v s="$steps" -v l="$final_loss" 'BEGIN { exit !(s >= 125 && s <= 145 && l < 1e-9) }' || {
  echo "outcome figures out of bounds: steps $steps (125-145), final loss $final_loss (< 1e-9)" >&2
  exit 1
}
echo "install + out-of-tree examples: OK"

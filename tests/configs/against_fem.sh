#!/usr/bin/env bash
# PD vs FEM on a pipeline's model (paper Fig. 6a) through `check-model --against fem`: the
# model and the fem plugin on the same mesh, material and base, both at equilibrium under the
# load the extra arguments give (--displacement, --set model.gravity=...; default: the
# contacts pushed by [0.025, 0, 0] m), the solvers set to converge tightly.
#   against_fem.sh CLI CONFIG below MEAN MAX [ARGS...]  passes when nmse_mean < MEAN and
#                                                      nmse_max < MAX (the measured agreement)
#   against_fem.sh CLI CONFIG above MEAN MAX [ARGS...]  a negative control: passes when the
#                                                      comparison ran and nmse_mean > MEAN
# Either way nmse.csv must have a row per node.
set -uo pipefail
cli=$1
config=$2
mode=$3
mean_bound=$4
max_bound=$5
shift 5
out=$(mktemp -d "${TMPDIR:-/tmp}/softafford-against-XXXXXX")
trap 'rm -rf "$out"' EXIT
"$cli" check-model "$config" --against fem --out "$out" \
  --set 'model.step={solver: newton, iterations: 200, tolerance: 1.0e-12}' \
  --set 'model.static={solver: newton, iterations: 200, tolerance: 1.0e-12}' \
  --set 'model.jacobian={solver: krylov, tolerance: 1.0e-12, max_iterations: 2000}' "$@"
status=$?
# Exit 1 is a failed Jacobian check or an unconverged solve; the comparison needs converged
# solves (check.json says which).
[ -s "$out/check.json" ] || { echo "check-model wrote no check.json (exit $status)" >&2; exit 1; }
field() { grep "\"$1\"" "$out/check.json" | head -1 | sed 's/.*: *\([^,]*\),*/\1/'; }
[ "$(field model_converged)" = true ] && [ "$(field reference_converged)" = true ] ||
  { echo "a static solve did not converge (exit $status)" >&2; exit 1; }
nmse_mean=$(field nmse_mean)
nmse_max=$(field nmse_max)
nodes=$(field nodes)
rows=$(($(wc -l < "$out/nmse.csv") - 1))
echo "nmse_mean = $nmse_mean, nmse_max = $nmse_max ($mode $mean_bound / $max_bound), nodes = $nodes, nmse.csv rows = $rows"
[ "$rows" -eq "$nodes" ] || { echo "nmse.csv has $rows rows for $nodes nodes" >&2; exit 1; }
case "$mode" in
  below)
    awk -v x="$nmse_mean" -v y="$nmse_max" -v a="$mean_bound" -v b="$max_bound" \
      'BEGIN { exit !(x >= 0 && x < a && y >= 0 && y < b) }' ||
      { echo "nmse_mean $nmse_mean / nmse_max $nmse_max not below $mean_bound / $max_bound" >&2; exit 1; }
    [ "$status" -eq 0 ] || { echo "check-model exited with $status" >&2; exit 1; } ;;
  above)
    awk -v x="$nmse_mean" -v a="$mean_bound" 'BEGIN { exit !(x > a) }' ||
      { echo "negative control: nmse_mean $nmse_mean is not above $mean_bound" >&2; exit 1; } ;;
  *) echo "mode must be below or above, got $mode" >&2; exit 2 ;;
esac

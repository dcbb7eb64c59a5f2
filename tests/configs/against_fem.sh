#!/usr/bin/env bash
# PD vs FEM on the shipped liver (paper Fig. 6a) through the CLI: the liver pipeline's model
# and the fem plugin on the same mesh, material and base, the tool node pushed by
# [0.025, 0, 0] m, both at equilibrium. Asserts nmse_mean below BOUND (the tests/fem
# measurement was 3.8e-4 to 7.2e-4: PD's projective energy is not FEM's hyperelastic one, so
# the fields differ by a few percent in the relative L2 norm) and that nmse.csv has a row
# per node.
set -uo pipefail
cli=$1
config=$2
bound=$3
out=$(mktemp -d "${TMPDIR:-/tmp}/softafford-against-XXXXXX")
trap 'rm -rf "$out"' EXIT
"$cli" check-model "$config" --against fem --out "$out" \
  --set 'model.step={solver: newton, iterations: 200, tolerance: 1.0e-12}' \
  --set 'model.static={solver: newton, iterations: 200, tolerance: 1.0e-12}' \
  --set 'model.jacobian={solver: krylov, tolerance: 1.0e-12, max_iterations: 2000}' ||
  { echo "check-model --against fem failed" >&2; exit 1; }
nmse=$(grep '"nmse_mean"' "$out/check.json" | sed 's/.*: *\([^,]*\),*/\1/')
nodes=$(grep -m1 '"nodes"' "$out/check.json" | sed 's/.*: *\([0-9]*\).*/\1/')
rows=$(($(wc -l < "$out/nmse.csv") - 1))
echo "nmse_mean = $nmse (bound $bound), nodes = $nodes, nmse.csv rows = $rows"
[ "$rows" -eq "$nodes" ] || { echo "nmse.csv has $rows rows for $nodes nodes" >&2; exit 1; }
awk -v x="$nmse" -v b="$bound" 'BEGIN { exit !(x >= 0 && x < b) }' ||
  { echo "nmse_mean $nmse is not below $bound" >&2; exit 1; }

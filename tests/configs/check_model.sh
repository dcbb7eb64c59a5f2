#!/usr/bin/env bash
# `softafford check-model` on a pipeline: exit 0 (every check within tolerance) and the keys
# of check.json.
set -uo pipefail
cli=$1
config=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/softafford-check-XXXXXX")
trap 'rm -rf "$out"' EXIT
# FD needs converged forward maps; the pipelines' own step solver runs a fixed 10 PD
# iterations (the authors' setting), so the check converges it (every model here is `pd`).
"$cli" check-model "$config" --out "$out" \
  --set 'model.step={solver: newton, iterations: 200, tolerance: 1.0e-12}' \
  --set 'model.static={solver: newton, iterations: 200, tolerance: 1.0e-12}' \
  --set 'model.jacobian={solver: krylov, tolerance: 1.0e-12, max_iterations: 2000}' || { echo "check-model failed on $config" >&2; exit 1; }
for key in jacobian_fd_max_rel_error vjp_rel_error solver_iterations timing_ms nodes elements; do
  grep "\"$key\"" "$out/check.json" >/dev/null || { echo "check.json lacks $key" >&2; exit 1; }
done

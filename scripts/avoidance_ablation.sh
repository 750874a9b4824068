#!/usr/bin/env bash
# The ablation of the avoidance experiment (docs/planner_extensions.md) through the closed loop
# (orchard_nav_closed_loop: the same core libraries as the nodes, in one process without DDS,
# deterministic): every variant of params/scenarios/orchard_avoidance_ablation.yaml, TRIALS
# trials each, one line per trial with the Table 1 metrics and both spans, into OUT/<variant>.log.
#   scripts/avoidance_ablation.sh [BUILD_DIR] [TRIALS] [OUT]    (defaults: build 2 ablation)
# The same rows over Fast DDS, with the report's "Variants side by side" table (slower):
#   ROS_DOMAIN_ID=61 build/src/apps/orchard_nav run params/scenarios/orchard_avoidance_ablation.yaml
set -euo pipefail
build=${1:-build}
trials=${2:-2}
out=${3:-ablation}
scenario=params/scenarios/orchard_avoidance_ablation.yaml
tool=$build/src/closed_loop/orchard_nav_closed_loop
mkdir -p "$out"
for variant in $(sed -n 's/^  - name: \([a-z0-9_]*\).*/\1/p' "$scenario"); do
  # A row that fails the done criteria is a result here, not an error.
  "$tool" "$scenario" --variant "$variant" --trials "$trials" >"$out/$variant.log" 2>&1 || true
  echo "== $variant"
  grep '^trial' "$out/$variant.log"
done

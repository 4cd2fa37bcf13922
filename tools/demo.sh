#!/usr/bin/env bash
# The demo itself, given the plan-solve binary: perceive → plan (asking the arms) → both arms' motions and timed
# trajectories → execute with a disturbance → replan.
set -euo pipefail
cd "$(dirname "$0")/.."
plan_solve=${1:-build/tools/plan-solve}
out=${ARTIPLAN_DEMO_OUT:-demo-output}
if "$plan_solve" run --help >/dev/null 2>&1; then
  "$plan_solve" run --image data/demo/scene.png --object data/demo/object.json --camera data/demo/camera.json \
    --scene data/demo/scene.json --goal-angles 90,90,90,0,270,270,270 --model conditional --granularity 90 \
    --workspace -0.35,0.15,-0.65,0.65 --disturb 3:7:-90 --motions --out "$out"
else
  # Built without the robot-side modules: plan on the bundled conditional problem instead.
  "$plan_solve" solve domains/articulated/conditional-domain.pddl domains/articulated/conditional-3joints-90.pddl
fi

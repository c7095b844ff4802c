#!/usr/bin/env bash
# scripts/check_layers.py passes a tree whose includes go down, and fails, naming the file and line, on an include
# that goes up a layer, on one between peers (a backend including a policy, the old motion arrow) and on a file in
# no layer, and on a banned header (<regex>).
# Usage: layering_check_test.sh SOURCE_DIR
set -euo pipefail
check="$1/scripts/check_layers.py"
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree"/{core,inference,env/motion,env/mujoco,planners,benchmark}
echo '#include <vector>' > "$tree/core/box.h"
echo '#include "core/box.h"' > "$tree/inference/catalog.h"
echo '#include "inference/catalog.h"' > "$tree/env/world.h"
printf '#include "env/world.h"\n#include "env/motion/arm_chain.h"\n' > "$tree/env/mujoco/mujoco_world.cc"
echo '#include "core/box.h"' > "$tree/env/motion/arm_chain.h"
echo '#include "env/world.h"' > "$tree/planners/policy.h"
echo '#include "planners/policy.h"' > "$tree/benchmark/trial.cc"
python3 "$check" "$tree" >/dev/null || { echo "a tree whose includes all go down was refused"; exit 1; }

expect_refused() {  # file line-in-message
  if out=$(python3 "$check" "$tree" 2>&1); then echo "not refused: $2"; exit 1; fi
  grep -qF "$2" <<<"$out" || { echo "the refusal does not say '$2':"; echo "$out"; exit 1; }
}
echo '#include "env/mujoco/mujoco_world.h"' >> "$tree/inference/catalog.h"
expect_refused inference "inference/catalog.h:2: inference includes env/mujoco/mujoco_world.h of env/mujoco, a higher layer"
sed -i '2d' "$tree/inference/catalog.h"
echo '#include "planners/motion/joint_space_planner.h"' >> "$tree/env/mujoco/mujoco_world.cc"
expect_refused peer "env/mujoco/mujoco_world.cc:3: env/mujoco includes planners/motion/joint_space_planner.h of planners, a peer of its layer"
sed -i '3d' "$tree/env/mujoco/mujoco_world.cc"
echo '#include "env/world.h"' >> "$tree/env/motion/arm_chain.h"
expect_refused motion "env/motion/arm_chain.h:2: env/motion includes env/world.h of env, a higher layer"
sed -i '2d' "$tree/env/motion/arm_chain.h"
mkdir -p "$tree/elsewhere" && echo 'int x;' > "$tree/elsewhere/thing.cc"
expect_refused nowhere "elsewhere/thing.cc: in no layer"
rm -r "$tree/elsewhere"
echo '#include <regex>' >> "$tree/benchmark/trial.cc"
expect_refused regex "benchmark/trial.cc:2: includes <regex>"
sed -i '2d' "$tree/benchmark/trial.cc"
python3 "$check" "$tree" >/dev/null || { echo "the mended tree was refused"; exit 1; }
echo "layering check: 5 refusals and 2 passes as expected"

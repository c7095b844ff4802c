#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (as root), builds Rummage and runs the main job on the built-in defaults:
# the paper's Section IV benchmark (1000 domains x 2 targets x 6 policies) and its report, plus the Fig. 2 demo and
# the PR2 demonstration (Figs. 6-7).
# Usage: bash scripts/main.sh [results directory, default results/]   (rerunning resumes an interrupted run)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-results}"
bash scripts/install-deps.sh
cmake --preset default
cmake --build --preset default -j "$(nproc)" --target rummage
rummage=build/default/bin/rummage
"$rummage" bench run benchmark/suites/paper-fig4.json -o "$out/fig4"
"$rummage" bench report "$out/fig4"
"$rummage" demo cups-cans -o "$out/cups-cans"
"$rummage" demo pr2 -o "$out/pr2-demo"
echo "report: $out/fig4/report.md (figures beside it); Fig. 2 demo: $out/cups-cans/; PR2 demo (Figs. 6-7): $out/pr2-demo/"

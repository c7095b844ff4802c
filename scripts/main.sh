#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (as root), builds Rummage and runs the main job on the built-in defaults.
# Usage: bash scripts/main.sh [output directory, default out/]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
bash scripts/install-deps.sh
cmake --preset default
cmake --build --preset default -j "$(nproc)" --target rummage
rummage=build/default/cli/rummage
"$rummage" demo cups-cans -o "$out/cups-cans"

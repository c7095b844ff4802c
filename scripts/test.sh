#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (as root), builds Rummage and runs every test with ctest.
# Usage: bash scripts/test.sh [ctest arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset default
cmake --build --preset default -j "$(nproc)"
ctest --preset default -j "$(nproc)" "$@"

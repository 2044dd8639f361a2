#!/usr/bin/env bash
# Release build of everything for the host, warnings as errors.
set -euo pipefail
cd "$BOOMRT_ROOT"
scripts/install-deps.sh host can platform
cmake --preset release >/dev/null
cmake --build --preset release -j "$BOOMRT_JOBS"
echo "stage: host build ok"

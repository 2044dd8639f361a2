#!/usr/bin/env bash
# Every ctest test of the host build: unit, property, cross-check and HIL labels.
set -euo pipefail
cd "$BOOMRT_ROOT"
ctest --preset release -j "$BOOMRT_JOBS"

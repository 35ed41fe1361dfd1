#!/usr/bin/env bash
# Configures and builds chladni in ./build (Release), warnings as errors (CHLADNI_WERROR), so that
# CI fails on a new warning.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHLADNI_WERROR=ON > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build

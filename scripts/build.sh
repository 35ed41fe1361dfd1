#!/usr/bin/env bash
# Configures and builds chladni in ./build (Release), warnings as errors (CHLADNI_WERROR), so that
# CI fails on a new warning. Compiles through ccache when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHLADNI_WERROR=ON "${launcher[@]}" \
  > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build

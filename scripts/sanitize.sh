#!/usr/bin/env bash
# The whole test suite under ASan + LSan + UBSan (clang; CMakePresets.json "asan"), in
# ./build-asan, at -O1 with assertions on. Leak detection stays on; tests/sanitizers/lsan.supp
# names the one known leak (fontconfig's). The slepc backend and MPI are left out: MPI and PETSc
# keep their own allocations and are tested by the plain build. Warnings are errors here too (the
# preset's CHLADNI_WERROR). Compiles through ccache when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake --preset asan "${launcher[@]}" > build-asan.log 2>&1 || { cat build-asan.log; exit 1; }
cmake --build --preset asan
ctest --preset asan -j "$(nproc)" --timeout 900

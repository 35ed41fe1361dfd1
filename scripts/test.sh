#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: install, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
# Robustness (docs/reliability.md): the suite again under ASan + LSan + UBSan, then the saved
# fuzz regressions and a one-minute fuzz pass of the scenario loader, both in ./build-asan.
bash scripts/sanitize.sh
bash tests/fuzz/run.sh --ci

#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: install, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
# The sanitizer run of the whole suite (bash scripts/sanitize.sh) and the fuzz pass
# (bash tests/fuzz/run.sh --ci) are separate commands for now: they landed in the last minutes
# of a session and had not yet been timed within CI's budget (docs/reliability.md).

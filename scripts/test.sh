#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: install, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/format-check.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
# The same suite under ASan + LSan + UBSan with assertions on, then a one-minute fuzz pass of the
# scenario loader after replaying every saved crash (docs/reliability.md: about 15 of CI's 20
# minutes on 2 cores). `bash scripts/test.sh --quick` stops after the plain suite.
if [[ "${1:-}" != "--quick" ]]; then
  bash scripts/sanitize.sh
  bash tests/fuzz/run.sh --ci
fi

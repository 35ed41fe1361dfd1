#!/usr/bin/env bash
# Builds and runs the scenario-loader fuzzer (clang, libFuzzer, ASan + UBSan) in ./build-asan
# (the CMakePresets.json "asan" build, which scripts/sanitize.sh also uses).
#   bash tests/fuzz/run.sh            the reliability bar: 10^6 executions (docs/reliability.md)
#   bash tests/fuzz/run.sh --ci       replay tests/fuzz/regressions, then fuzz for 60 s
#   bash tests/fuzz/run.sh ARGS...    any other libFuzzer arguments
# Crashes are written to build-asan/fuzz-artifacts/; after fixing one, copy it to
# tests/fuzz/regressions/ so that it replays in every test run.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --preset asan > build-asan.log 2>&1 || { cat build-asan.log; exit 1; }
cmake --build --preset asan --target fuzz_scenario_loader
fuzzer=build-asan/tests/fuzz/fuzz_scenario_loader
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp"
mkdir -p build-asan/fuzz-corpus build-asan/fuzz-artifacts
limits=(-timeout=1 -rss_limit_mb=2048 -max_len=4096 -artifact_prefix=build-asan/fuzz-artifacts/)
seeds=(build-asan/fuzz-corpus scenarios/seed tests/bad_inputs)
mapfile -t regressions < <(find tests/fuzz/regressions -type f ! -name '*.md' | sort)
if ((${#regressions[@]})); then
  "$fuzzer" "${limits[@]}" "${regressions[@]}"
fi
case "${1:-}" in
  --ci) "$fuzzer" "${limits[@]}" -max_total_time=60 -print_final_stats=1 "${seeds[@]}" ;;
  "") "$fuzzer" "${limits[@]}" -runs=1000000 -print_final_stats=1 "${seeds[@]}" ;;
  *) "$fuzzer" "${limits[@]}" "$@" "${seeds[@]}" ;;
esac

#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted as .clang-format says (CI runs it; fix with
# `bash scripts/format-check.sh --fix`, or clang-format -i on the files you changed).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.inc' '*.h')
if [[ "${1:-}" == "--fix" ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
if ! clang-format --dry-run --Werror "${files[@]}" 2> format-check.log; then
  grep -o '^[^:]*:[0-9]*:[0-9]*' format-check.log | cut -d: -f1 | sort -u | sed 's/^/not formatted: /'
  echo "run: bash scripts/format-check.sh --fix" >&2
  rm -f format-check.log
  exit 1
fi
rm -f format-check.log
echo "format check: ${#files[@]} files formatted as .clang-format says"

#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted as .clang-format says (CI runs it; fix with
# `bash scripts/format-check.sh --fix`, or clang-format -i on the files you changed).
set -euo pipefail
cd "$(dirname "$0")/.."
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.inc' '*.h')
else  # an unpacked archive: the same folders git would list
  echo "format check: not a git checkout, checking the C++ files under framework plugins tests examples bench" >&2
  mapfile -t files < <(find framework plugins tests examples bench -name '*.cpp' -o -name '*.hpp' -o -name '*.inc' -o -name '*.h' | sort)
fi
if ((${#files[@]} == 0)); then
  echo "format check: no C++ files found" >&2
  exit 1
fi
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

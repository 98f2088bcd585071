#!/usr/bin/env bash
# Every tracked C++ file follows .clang-format (`make format` applies it).
set -euo pipefail
cd "$1"
command -v clang-format-14 >/dev/null || { echo "format_check: clang-format-14 is not installed (scripts/install-deps.sh test)" >&2; exit 1; }
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "format_check: $1 is not a git checkout; skipped (it lists the tracked files)" >&2
  exit 77
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
[ "${#files[@]}" -gt 0 ] || { echo "format_check: no C++ files listed" >&2; exit 1; }
if ! clang-format-14 --dry-run -Werror "${files[@]}"; then
  echo "format_check: the files above differ from .clang-format; run make format" >&2
  exit 1
fi
echo "format_check: ${#files[@]} files follow .clang-format"

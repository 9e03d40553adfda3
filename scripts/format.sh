#!/usr/bin/env bash
# Formats vpf's C++ sources with clang-format (the repository's .clang-format).
#   scripts/format.sh           formats every tracked .cc/.h file in place
#   scripts/format.sh --check   changes nothing; lists the files that differ, exit 1 if any
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "scripts/format.sh: clang-format is not installed (apt-get install clang-format)" >&2; exit 1; }
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [[ ${1:-} == --check ]]; then
  differ=0
  for f in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
      echo "not formatted: $f (scripts/format.sh formats it)"
      differ=$((differ + 1))
    fi
  done
  if ((differ > 0)); then echo "$differ of ${#files[@]} files are not clang-formatted"; exit 1; fi
  echo "all ${#files[@]} C++ files are clang-formatted"
  exit 0
fi
[[ $# -eq 0 ]] || { echo "usage: scripts/format.sh [--check]" >&2; exit 2; }
clang-format -i "${files[@]}"
echo "formatted ${#files[@]} files"

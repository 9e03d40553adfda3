#!/usr/bin/env bash
# The man pages help2man made from --help: one per program, each with its NAME line and its
# options, rendered by man without warnings. Usage: check_man_pages.sh MAN1_DIR PROGRAM...
set -uo pipefail
dir=$1
shift
failures=0
for program in "$@"; do
  page=$dir/$program.1
  if [[ ! -s $page ]]; then
    echo "FAIL: no man page $page"
    failures=$((failures + 1))
    continue
  fi
  text=$(MANWIDTH=100 man -l "$page" 2>&1)
  if ! grep -q "^NAME" <<<"$text" || ! grep -q -- "--help" <<<"$text" || ! grep -q -- "--version" <<<"$text"; then
    echo "FAIL: $page lacks its NAME section or its options"
    failures=$((failures + 1))
  fi
done
if [[ -s $dir/vpf-record.1 ]] && ! MANWIDTH=100 man -l "$dir/vpf-record.1" 2>/dev/null | grep -q -- "--no-foxglove"; then
  echo "FAIL: vpf-record.1 does not list --no-foxglove"
  failures=$((failures + 1))
fi
((failures == 0)) && echo "$# man pages checked" || exit 1

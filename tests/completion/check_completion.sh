#!/usr/bin/env bash
# bash completion of vpf (cli/completion/vpf.bash), as bash calls it: COMP_WORDS / COMP_CWORD
# in, COMPREPLY out. Usage: check_completion.sh VPF_BINARY COMPLETION_SCRIPT
set -uo pipefail
vpf_bin=$1
# shellcheck source=/dev/null
source "$2"
failures=0

# Completes the words of "WORD... -- NAME" as bash would (the last WORD is the one under the
# cursor), leaving the offers in COMPREPLY and NAME in $name.
complete_words() {
  local words=()
  while [[ $1 != -- ]]; do words+=("$1"); shift; done
  name=$2
  line="vpf ${words[*]}"
  COMP_WORDS=("$vpf_bin" "${words[@]}")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMPREPLY=()
  _vpf
}
offered() { printf '%s\n' "${COMPREPLY[@]}" | grep -qx -- "$name"; }

# expect WORD... -- NAME: completing must offer NAME; unexpected: must not.
expect() {
  complete_words "$@"
  if offered; then
    echo "ok: $line -> $name"
  else
    echo "FAIL: $line offered: ${COMPREPLY[*]:-nothing}; expected $name"
    failures=$((failures + 1))
  fi
}
unexpected() {
  complete_words "$@"
  if offered; then
    echo "FAIL: $line offered $name"
    failures=$((failures + 1))
  fi
}

expect rec -- record
expect brid -- bridge
expect record --no-f -- --no-foxglove
expect record --conf -- --config
expect train s -- sl
expect train sl --epo -- --epochs
expect train ppo --buffer -- --buffer-size
expect eval comp -- compare
expect eval compare --na -- --names
expect eval --runs -- --runs
unexpected eval --mo -- --mode
expect bag i -- info
expect bridge --po -- --port
[[ $(type -t _vpf) == function ]] && complete -p vpf >/dev/null || { echo "FAIL: no completion registered"; failures=$((failures + 1)); }
if ((failures > 0)); then
  echo "$failures completion check(s) failed"
  exit 1
fi
echo "all completion checks passed"

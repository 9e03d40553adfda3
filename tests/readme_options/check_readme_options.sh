#!/usr/bin/env bash
# Every option the README shows exists: for each command line in the README's ```bash, ```sh
# and plain ``` code blocks that runs `vpf ...` (or `build/bin/vpf ...`), take the subcommand
# words (`vpf train sl`, `vpf eval compare`, `vpf bag info`) and every `--option` on the line,
# and check that the option appears in `vpf SUBCOMMAND... --help`.
#
#   check_readme_options.sh VPF_BINARY README.md    one line per missing option; exit 1 if any
#   check_readme_options.sh --self-test VPF_BINARY  checks that a made-up option is caught
#
# What counts as a command line: a line of such a block (lines ending in `\` are joined), split
# at `|`, `&&`, `||`, `;` and `&`, whose piece starts with `vpf ` or `build/bin/vpf ` after
# optional `VAR=value` assignments and a `$ ` prompt. Quoted strings are skipped (the options in
# `vpf demo --ppo-args "--noise-m 0.005"` are vpf train ppo's), and so is everything after ` #`
# and after a lone `--`. A word after the command is a subcommand when `vpf CMD WORD --help`
# succeeds and prints another help than `vpf CMD --help`. `vpf train hybrid` passes the options
# it does not know on to SL and PPO (its --help says so), so its options are looked up in
# `vpf train sl --help` and `vpf train ppo --help` as well.
set -uo pipefail

usage() {
  echo "usage: $0 VPF_BINARY README.md | $0 --self-test VPF_BINARY" >&2
  exit 2
}

if [[ ${1:-} == --self-test ]]; then
  [[ $# -eq 2 ]] || usage
  vpf_bin=$2
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  # shellcheck disable=SC2016  # backticks are Markdown here, not command substitution
  printf '# t\n\n```sh\nvpf sim --mode expert --path test\n```\n' >"$tmp/good.md"
  # shellcheck disable=SC2016
  printf '# t\n\n```bash\nvpf sim --mode expert \\\n  --no-such-option-xyz 3\nvpf eval compare --names A,B a.json b.json\n```\n' >"$tmp/bad.md"
  if ! out=$("$0" "$vpf_bin" "$tmp/good.md"); then
    echo "self-test FAILED: a README with valid options was refused:"; echo "$out"; exit 1
  fi
  if out=$("$0" "$vpf_bin" "$tmp/bad.md"); then
    echo "self-test FAILED: a README with --no-such-option-xyz passed:"; echo "$out"; exit 1
  fi
  if ! grep -q 'bad.md:4: .*--no-such-option-xyz' <<<"$out"; then
    echo "self-test FAILED: the missing option was not reported with its line:"; echo "$out"; exit 1
  fi
  echo "self-test passed: a made-up option is reported with its README line and exit 1"
  exit 0
fi

[[ $# -eq 2 ]] || usage
vpf_bin=$1
readme=$2
[[ -x $vpf_bin ]] || { echo "$0: '$vpf_bin' is not an executable" >&2; exit 2; }
[[ -r $readme ]] || { echo "$0: cannot read '$readme'" >&2; exit 2; }

cache=$(mktemp -d)
trap 'rm -rf "$cache"' EXIT

# help WORDS...: `vpf WORDS --help` into a cached file; prints the file name, fails if the
# command fails.
help_file() {
  local key="${*:-_top}"
  key=${key// /_}
  local file="$cache/$key.help"
  if [[ ! -e $file && ! -e $file.failed ]]; then
    if "$vpf_bin" "$@" --help >"$file" 2>&1; then :; else mv "$file" "$file.failed"; fi
  fi
  [[ -e $file ]] && echo "$file"
}

# The code blocks' lines, continuation lines joined: "LINE<TAB>TEXT".
extract() {
  awk '
    /^[[:space:]]*```/ {
      if (!inblock) {
        lang = $0; sub(/^[[:space:]]*```[[:space:]]*/, "", lang); sub(/[[:space:]].*$/, "", lang)
        inblock = 1
        checked = (lang == "" || lang == "bash" || lang == "sh" || lang == "shell" || lang == "console")
      } else {
        inblock = 0
      }
      pending = ""; next
    }
    inblock && checked {
      line = $0
      if (pending == "") start = NR
      if (line ~ /\\[[:space:]]*$/) { sub(/\\[[:space:]]*$/, " ", line); pending = pending line; next }
      print start "\t" pending line
      pending = ""
    }
  ' "$1"
}

missing=0
pairs=0
lines=0
while IFS=$'\t' read -r lineno text; do
  # Comments, quoted strings, a prompt.
  text=$(sed -E 's/(^|[[:space:]])#.*$//; s/"[^"]*"//g; s/'"'"'[^'"'"']*'"'"'//g' <<<"$text")
  # Pieces of a shell line.
  pieces=$(sed -E 's/\|\||&&|\||;|&/\n/g' <<<"$text")
  while IFS= read -r piece; do
    read -r -a words <<<"$piece"
    i=0
    [[ ${words[0]:-} == '$' ]] && i=1
    while [[ ${words[i]:-} =~ ^[A-Za-z_][A-Za-z0-9_]*= ]]; do i=$((i + 1)); done
    [[ ${words[i]:-} == vpf || ${words[i]:-} == build/bin/vpf ]] || continue
    i=$((i + 1))
    lines=$((lines + 1))
    sub=()
    if [[ ${words[i]:-} =~ ^[a-z][a-z0-9-]*$ ]]; then
      sub=("${words[i]}")
      i=$((i + 1))
      base=$(help_file "${sub[@]}") || base=""
      while [[ -n $base && ${words[i]:-} =~ ^[a-z][a-z0-9-]*$ ]]; do
        cand=$(help_file "${sub[@]}" "${words[i]}") || break
        cmp -s "$base" "$cand" && break
        sub+=("${words[i]}")
        base=$cand
        i=$((i + 1))
      done
    fi
    name="vpf${sub[*]:+ ${sub[*]}}"
    helps=()
    if f=$(help_file "${sub[@]}"); then helps+=("$f"); fi
    if [[ "${sub[*]}" == "train hybrid" ]]; then
      for extra in "train sl" "train ppo"; do
        # shellcheck disable=SC2086
        if f=$(help_file $extra); then helps+=("$f"); fi
      done
    fi
    if [[ ${#helps[@]} -eq 0 ]]; then
      echo "$readme:$lineno: '$name --help' fails: no such command"
      missing=$((missing + 1))
      continue
    fi
    for ((; i < ${#words[@]}; i++)); do
      w=${words[i]}
      [[ $w == -- ]] && break
      [[ $w =~ ^--[A-Za-z0-9][A-Za-z0-9-]*(=.*)?$ ]] || continue
      opt=${w%%=*}
      pairs=$((pairs + 1))
      if ! grep -qE -- "(^|[^A-Za-z0-9-])${opt}([^A-Za-z0-9-]|\$)" "${helps[@]}"; then
        echo "$readme:$lineno: $opt is not in '$name --help'"
        missing=$((missing + 1))
      fi
    done
  done <<<"$pieces"
done < <(extract "$readme")

if [[ $lines -eq 0 ]]; then
  echo "$readme: no vpf command line found in its code blocks"
  exit 1
fi
echo "checked $pairs (command, option) pairs on $lines vpf command lines of $readme: $missing missing"
[[ $missing -eq 0 ]]

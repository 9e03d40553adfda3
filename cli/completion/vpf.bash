# bash completion for vpf. Commands come from `vpf --help`, options from the command's own
# `--help` (so they are always those of the installed binaries); values complete as files.
# Installed to share/bash-completion/completions/vpf; or: source cli/completion/vpf.bash

# The subcommands of the commands that have them (the second word of `vpf train sl`).
_vpf_subcommands() {
  case $1 in
    train) echo "sl ppo hybrid" ;;
    eval) echo "compare table seeds" ;;
    bag) echo "info recover" ;;
    export) echo "krl" ;;
  esac
}

_vpf() {
  local cur=${COMP_WORDS[COMP_CWORD]}
  local vpf=${COMP_WORDS[0]}
  if ((COMP_CWORD == 1)); then
    local commands
    commands=$("$vpf" --help 2>/dev/null | awk '/^commands:/ { listing = 1; next } listing && /^  [a-z]/ { print $1 }')
    mapfile -t COMPREPLY < <(compgen -W "$commands --help --version" -- "$cur")
    return
  fi
  local command=("${COMP_WORDS[1]}")
  local subcommands
  subcommands=$(_vpf_subcommands "${COMP_WORDS[1]}")
  if ((COMP_CWORD == 2)) && [[ -n $subcommands && $cur != -* ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$subcommands" -- "$cur")
    return
  fi
  if [[ -n $subcommands && " $subcommands " == *" ${COMP_WORDS[2]} "* ]]; then
    command+=("${COMP_WORDS[2]}")
  fi
  if [[ $cur == -* ]]; then
    local options
    # The option list of the help: lines "  -o, --output <FILE>  ..." (not options named in a text).
    options=$("$vpf" "${command[@]}" --help 2>/dev/null | grep -oE -- '^  (-[A-Za-z], )?--[a-z0-9-]+(, --[a-z0-9-]+)*' |
      grep -oE -- '--[a-z0-9-]+' | sort -u)
    mapfile -t COMPREPLY < <(compgen -W "$options" -- "$cur")
    return
  fi
  mapfile -t COMPREPLY < <(compgen -f -- "$cur")
}

complete -o filenames -F _vpf vpf

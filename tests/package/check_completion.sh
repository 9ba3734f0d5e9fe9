#!/bin/bash
# The bash completion orient writes, loaded in bash and asked as bash asks it.
#   check_completion.sh ORIENT
set -eu
orient=$1
source <("$orient" completions bash)
complete -p orient | grep -q -- "-F _orient orient" || { echo "complete -p: $(complete -p orient)"; exit 1; }
ask() {  # the words typed, the last one being completed: prints the completions
  COMP_WORDS=("$@")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMPREPLY=()
  _orient
  echo "${COMPREPLY[*]}"
}
expect() {  # words... -- expected completions
  local args=() want
  while [ "$1" != "--" ]; do args+=("$1"); shift; done
  shift
  want="$*"
  got=$(ask "${args[@]}")
  [ "$got" = "$want" ] || { echo "orient ${args[*]}<TAB>: got '$got', want '$want'"; exit 1; }
}
expect orient quat2e -- quat2euler
expect orient rotvec2 -- rotvec2euler rotvec2quat rotvec2mat rotvec2axis rotvec2mrp
expect orient convert --ord -- --order
expect orient convert --order ZY -- ZYX ZYZ
expect orient euler2quat --preset un -- unity unreal
expect orient interp --method sq -- squad
expect orient check --gi -- --given
expect orient convert --output-format j -- jsonl json
# Every command orient --help lists is offered.
for c in $("$orient" --help | sed -n '/^Subcommands:/,/^$/p' | awk '/^  [a-z]/ {print $1}'); do
  case " $(ask orient "") " in *" $c "*) ;; *) echo "command $c is not completed"; exit 1 ;; esac
done
# Every option each command's --help defines is offered for it, and the value kinds are.
for c in $("$orient" --help | sed -n '/^Subcommands:/,/^$/p' | awk '/^  [a-z]/ {print $1}'); do
  offered=" $(ask orient "$c" --) "
  for o in $("$orient" "$c" --help | grep -oE '^ +(-[a-z],)?--[a-z0-9-]+( |$)' | sed 's/.*,//; s/^ *//; s/ $//'); do
    case "$offered" in *" $o "*) ;; *) echo "orient $c: $o is not completed"; exit 1 ;; esac
  done
done
expect orient convert --frame FR -- FRD FRU
expect orient interp --time-unit m -- ms
expect orient delta --time-unit n -- ns
expect orient mean --from m -- mat mrp
"$orient" completions zsh | head -1 | grep -q '#compdef orient'
"$orient" completions fish | grep -q "complete -c orient -n '__fish_seen_subcommand_from interp' -l method -x -a 'slerp"
echo "bash completes commands, options and their values; zsh and fish scripts are made"

#!/bin/sh
# The README's list of commands is orient's: every command `orient --help` lists (but
# help) is named in it as `name`, and every name in it is a command orient runs.
set -eu
readme=$1 orient=$2
# The bullets after the paragraph "The commands (...", to the blank line that ends them.
listed=$(awk '/^The commands \(/ { at = 1; next } at == 1 && /^$/ { at = 2; next } at == 2 && /^$/ { exit } at == 2' "$readme" |
  grep -o '`[a-z][a-z0-9-]*`' | tr -d '`' | sort -u)
[ -n "$listed" ] || { echo "README has no list of commands after 'The commands ('"; exit 1; }
commands=$("$orient" --help | sed -n '/^Subcommands:/,/^$/p' | awk '/^  [a-z]/ && $1 != "help" {print $1}' | sort -u)
status=0
for c in $commands; do
  echo "$listed" | grep -qx -- "$c" || { echo "README does not list the command $c"; status=1; }
done
for c in $listed; do
  "$orient" help "$c" >/dev/null 2>&1 || { echo "README lists $c, which is no command of orient's"; status=1; }
done
exit $status

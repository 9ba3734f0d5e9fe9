#!/bin/sh
# Renders the man page (tables by tbl) with every groff warning on (groff exits 0 on warnings: any
# output is a failure), checks that it is the page the binary makes from the template (the
# option table's entries put in, no marker left), then that every command and option of
# `orient --help` is documented.
#   check_man.sh PAGE ORIENT TEMPLATE
set -eu
man=$1 orient=$2 template=$3
if ! "$orient" completions man < "$template" | cmp -s - "$man"; then
  echo "$man is not what '$orient completions man < $template' makes"
  exit 1
fi
if grep -n '^\.\\" orient: options ' "$man"; then
  echo "markers of the template are left in $man"
  exit 1
fi
warnings=$(groff -t -man -ww -z "$man" 2>&1)
if [ -n "$warnings" ]; then
  echo "$warnings"
  exit 1
fi
plain=$(sed 's/\\-/-/g' "$man")
commands=$("$orient" --help | sed -n '/^Subcommands:/,/^$/p' | awk '/^  [a-z]/ {print $1}')
[ -n "$commands" ] || { echo "no commands found in orient --help"; exit 1; }
status=0
for cmd in $commands; do
  if ! printf '%s' "$plain" | grep -q -w -- "$cmd"; then
    echo "man page does not mention the command $cmd"
    status=1
  fi
  for opt in $("$orient" "$cmd" --help | grep -o -- '--[a-z0-9-]*' | sort -u); do
    if ! printf '%s' "$plain" | grep -q -- "$opt"; then
      echo "man page does not mention $opt of $cmd"
      status=1
    fi
  done
done
exit $status

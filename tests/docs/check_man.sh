#!/bin/sh
# Renders the man page (tables by tbl) with every groff warning on (groff exits 0 on warnings: any
# output is a failure), then checks that every command and option of `orient --help`
# is documented.
set -eu
man=$1 orient=$2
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

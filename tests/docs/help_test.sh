#!/bin/bash
# Every command's --help, down to the last subcommand, ends with an example
# of that command: a line "Example: ... maniac COMMAND ...". Usage: help_test.sh MANIAC
set -u
maniac=$1
failed=0 seen=0
walk() {
  local path=$1 help subs
  help=$("$maniac" $path --help) || { echo "maniac $path --help failed"; failed=1; return; }
  if [ -n "$path" ]; then
    seen=$((seen + 1))
    if ! grep -Eq "^Example: .*maniac $path( |$)" <<< "$help"; then
      echo "maniac $path --help gives no example of itself"; failed=1
    fi
  fi
  subs=$(sed -n '/^Subcommands:/,/^$/p' <<< "$help" | awk 'NR > 1 && NF { print $1 }')
  for s in $subs; do walk "${path:+$path }$s"; done
}
walk ""
[ $seen -ge 10 ] || { echo "only $seen commands found: has the help's layout changed?"; failed=1; }
[ $failed = 0 ] && echo "$seen commands, each --help with its example"
exit $failed

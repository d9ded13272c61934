#!/bin/bash
# Every command's --help, down to the last subcommand, ends with an example
# of that command: a line "Example: ... maniac COMMAND ...". The commands are
# the program's own: those its --help lists under "Subcommands:", walked
# down, and at the top those it names when given an unknown command (a
# second list from the program, so one missing from the help is seen too).
# Usage: help_test.sh MANIAC
set -u
maniac=$1
failed=0 seen=0
walk() {
  local path=$1 help subs
  help=$("$maniac" $path --help) || { echo "maniac $path --help failed"; failed=1; return; }
  seen=$((seen + 1))
  if ! grep -Eq "^Example: .*maniac ${path:+$path( |$)}" <<< "$help"; then
    echo "maniac ${path:+$path }--help gives no example of itself"; failed=1
  fi
  subs=$(sed -n '/^Subcommands:/,/^$/p' <<< "$help" | awk 'NR > 1 && NF { print $1 }')
  [ -z "$path" ] && top=$(sort <<< "$subs")
  for s in $subs; do walk "${path:+$path }$s"; done
}
top=""
walk ""
# The program's list of commands as its unknown-command message gives it.
named=$("$maniac" no-such-command 2>&1 >/dev/null | sed -n 's/.*expected one of: \([^;]*\);.*/\1/p' | tr -d ' ' | tr ',' '\n' | sort)
[ -n "$named" ] || { echo "maniac no-such-command names no commands: has its message changed?"; failed=1; }
if [ "$named" != "$top" ]; then
  echo "the commands --help lists differ from those the program knows:"
  diff <(echo "$top") <(echo "$named")
  failed=1
fi
[ $seen -ge 10 ] || { echo "only $seen commands found: has the help's layout changed?"; failed=1; }
[ $failed = 0 ] && echo "$seen commands (maniac itself included), each --help with its example"
exit $failed

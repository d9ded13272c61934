#!/bin/bash
# `maniac printout` on a real run of the Jacobian program, whose final dump
# is unmarked (two bare words a row, as its cycle lines are): without --points
# it refuses (exit 2, saying why) rather than read the 256 positions as cycles
# 3..258; with --points it reads two cycles and the dump. Usage: printout_cli_test.sh MANIAC
set -u
maniac=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
"$maniac" asm "$MANIAC_HOME/asm/programs/jacobian.mas" -o jac.img > /dev/null || fail "asm"
"$maniac" tape --scene jacobian --cycles 2 -o jac.tape || fail "tape"
"$maniac" run jac.img --tape jac.tape --printer-out jac.out 2> /dev/null || fail "run"
"$maniac" printout jac.img jac.out > out.txt 2> err.txt
code=$?
[ $code = 2 ] || fail "printout without --points exited $code, expected 2: $(head -3 out.txt)"
grep -q "the program's dump is not marked" err.txt || fail "no reason given: $(cat err.txt)"
[ -s out.txt ] && fail "printed a table anyway"
"$maniac" printout jac.img jac.out --points 256 > out.txt || fail "printout --points 256"
grep -q "^# 2 cycle lines" out.txt || fail "expected 2 cycle lines: $(head -2 out.txt)"
grep -q "256 rows" out.txt || fail "expected a dump of 256 rows: $(grep dump out.txt)"
# The neighbour program marks its dump: no --points needed.
"$maniac" printout --program neighbour /dev/null > /dev/null 2> err.txt
grep -q "not marked" err.txt && fail "the neighbour program was asked for --points"
echo "ok"

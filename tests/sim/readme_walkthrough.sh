#!/usr/bin/env bash
# Runs README.md's walk-through ("Your own scene: ParaView files and a
# report") as a newcomer would, from a folder laid out like a fresh clone,
# and checks what it promises: the ParaView series, the CSV, and a report
# with the scene's pictures and their numbers.
# Usage: readme_walkthrough.sh MANIAC_BINARY SOURCE_DIR
set -euo pipefail
maniac=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/build"
ln -s "$src/sim" "$work/sim"
ln -s "$src/docs" "$work/docs"
ln -s "$maniac" "$work/build/maniac"
# The block between the walk-through's markers, less its comments.
script=$(awk '/<!-- walkthrough: begin -->/{on=1; next} /<!-- walkthrough: end -->/{on=0} on' "$src/README.md" | sed -n '/^```sh$/,/^```$/p' | grep -v '^```')
[ -n "$script" ] || { echo "README.md has no walk-through block"; exit 1; }
cd "$work"
echo "$script"
bash -euo pipefail -c "$script"

fail() { echo "FAIL: $*"; exit 1; }
[ -s snap/mine.pvd ] || fail "no snap/mine.pvd"
listed=$(grep -c '<DataSet ' snap/mine.pvd)
[ "$listed" -eq "$(ls snap/mine_*.vtp | wc -l)" ] || fail "snap/mine.pvd lists $listed files, the folder has others"
for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' snap/mine.pvd); do [ -s "snap/$f" ] || fail "snap/$f listed but missing"; done
head -1 snap/mine.csv | grep -qx 'cycle,time,point,x,y,vx,vy' || fail "snap/mine.csv header"
[ -s mine-report/report.html ] || fail "no report"
[ -s mine-report/gas-mine.png ] && [ -s mine-report/gas-mine.csv ] || fail "no picture of the scene, or its numbers"
grep -q 'gas-mine.csv' mine-report/report.md || fail "the report does not link the picture's numbers"
ls mine-snap/mine-*.pvd > /dev/null || fail "no snapshots of the report's run of the scene"
echo "walk-through: every step ran and made what README says"

#!/bin/bash
# Runs a recipe as the docs write it and checks every command's output
# against the output shown. The recipe is the text between the lines
# "<!-- recipe: begin -->" and "<!-- recipe: end -->" of DOC: a line "$ CMD"
# is a command (run from a scratch folder holding build/maniac and asm/ as a
# fresh clone has them), the lines after it up to the next command are what it
# prints (stdout and stderr as a terminal shows them), "..." standing for any
# number of lines. Usage: recipe_test.sh DOC MANIAC SOURCE WORKDIR
set -u
doc=$1 maniac=$2 top=$3 work=$4
rm -rf "$work" && mkdir -p "$work/build" || exit 1
ln -s "$maniac" "$work/build/maniac" && ln -s "$top/asm" "$work/asm" || exit 1
cd "$work" || exit 1
awk '/<!-- recipe: begin -->/ { on = 1; next } /<!-- recipe: end -->/ { on = 0 } on && !/^```/' "$doc" > recipe.txt
# Split into cmd.N (the command) and want.N (what it prints).
awk '/^\$ / { n++; print substr($0, 3) > ("cmd." n); printf "" > ("want." n); next }
     n > 0 { print > ("want." n) }' recipe.txt
count=$(ls cmd.* 2> /dev/null | wc -l)
[ "$count" -gt 0 ] || { echo "$doc: no recipe found"; exit 1; }
failed=0
for ((i = 1; i <= count; i++)); do
  cmd=$(cat "cmd.$i")
  sh -c "$cmd" > "got.$i" 2>&1
  code=$?
  # Blank lines at the end of a shown output are the doc's spacing.
  sed -i -e :a -e '/^\n*$/{$d;N;ba' -e '}' "want.$i"
  if [ $code != 0 ]; then
    echo "$doc: '$cmd' exited $code:"; cat "got.$i"; failed=1; continue
  fi
  # Every shown line in order; "..." skips any number of lines.
  if ! awk -v want="want.$i" '
      BEGIN { n = 0; while ((getline l < want) > 0) w[++n] = l }
      { g[++m] = $0 }
      END {
        k = 1; skip = 0
        for (j = 1; j <= n; j++) {
          if (w[j] == "...") { skip = 1; continue }
          while (skip && k <= m && g[k] != w[j]) k++
          if (k > m || g[k] != w[j]) { printf "expected line %d: %s\n   got: %s\n", j, w[j], (k <= m ? g[k] : "(end of output)"); exit 1 }
          k++; skip = 0
        }
        if (!skip && k <= m) { printf "unexpected line after the shown output: %s\n", g[k]; exit 1 }
      }' "got.$i"; then
    echo "$doc: the output of '$cmd' is not the one shown; it printed:"; cat "got.$i"; failed=1
  fi
done
[ $failed = 0 ] && echo "$doc: $count commands, each printed what the recipe shows"
exit $failed

# The fault catalogue (docs/reliability.md, "Faults"): each function is one
# case, run by run_case.sh in a fresh folder under `timeout -s KILL` and,
# where it says so, `ulimit`. $maniac is the binary, $cli the small images of
# tests/emulator/cli, $catalogue the bad-input catalogue. Each names the
# defect of issue #20 it would have caught.

# ---- unwritable stderr and stdout (D3, D12) ----

case_stderr_full_bad_input() {  # D3: the error message cannot be written; the exit code still says why
  run 1 "$maniac" run "$cli/bad.img" 2>/dev/full
}
case_stderr_full_native() {  # D3: "terminate called" (exit 134) before
  "$maniac" native --scene no-such-scene.toml 2>/dev/full
  [ $? = 1 ] || fail "exit $?, expected 1"
}
case_stderr_full_usage() {  # D3: a usage error with stderr full
  "$maniac" run "$cli/sum.img" --max-orders x 2>/dev/full
  [ $? = 2 ] || fail "expected 2"
}
case_stdout_full_disasm() {  # D12: exited 0 having written nothing
  run 0 "$maniac" disasm "$cli/sum.img"
  "$maniac" disasm "$cli/sum.img" > /dev/full 2> err.txt
  [ $? = 1 ] || fail "exit $?, expected 1"
  stderr_is "maniac: cannot write the standard output: No space left on device"
}
case_stdout_full_run() {  # D12: a run's printout to a full stdout (its report goes to stderr)
  "$maniac" run "$cli/sum.img" > /dev/full 2> err.txt
  [ $? = 1 ] || fail "exit $?, expected 1"
  [ "$(tail -n 1 err.txt)" = "maniac: cannot write the standard output: No space left on device" ] ||
    fail "stderr does not end with the full stdout's message"
  stderr_has "machine time:"
}
case_stdout_full_help() {  # D12: even --help
  "$maniac" --help > /dev/full 2> err.txt
  [ $? = 1 ] || fail "exit $?, expected 1"
}
# Every command, on a success and on a failure, with stderr unwritable: no
# abort, and the exit code it gives with a writable stderr (a note on stderr,
# such as native's "N cycles in S s", once made a finished run exit 1).
case_stderr_full_every_command() {  # D3, for every command
  local mon=$top/tests/emulator/monitor tiny=$catalogue/good/tiny.toml
  mkdir in && echo '{"x":1}' > in/a.jsonl
  printf 'maniac bench jobs merge in --out jobs/1.jsonl\n' > list.txt
  "$maniac" disasm "$cli/sum.img" -o sum.mas 2> /dev/null || fail "disasm"
  echo "a file" > taken
  local line
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    eval "$line" > /dev/null 2> err.txt
    local want=$?
    eval "$line" > /dev/null 2> /dev/full
    local got=$?
    [ "$got" = "$want" ] || fail "exit $got with stderr full, $want with it writable: $line"
    [ "$got" -lt 128 ] || fail "ended by a signal ($got): $line"
  done <<EOF2
"\$maniac" --version
"\$maniac" --help
"\$maniac" rnu
"\$maniac" run "\$cli/sum.img"
"\$maniac" run "\$cli/bad.img"
"\$maniac" run "\$cli/sum.img" --max-orders x
"\$maniac" run "\$cli/endless.img" --max-orders 1000
"\$maniac" monitor "\$mon/sum.img" --script "\$mon/session.mon"
"\$maniac" monitor "\$mon/sum.img" --script "\$mon/fails.mon"
"\$maniac" monitor "\$mon/sum.img" --script "\$mon/bad_command.mon"
"\$maniac" asm sum.mas -o sum.img
"\$maniac" asm "\$top/tests/asm/bad/missing_comma.mas" -o bad.img
"\$maniac" disasm "\$cli/sum.img"
"\$maniac" disasm "\$cli/bad.img"
"\$maniac" native --scene "\$tiny" --cycles 2
"\$maniac" native --scene no-such-scene.toml
"\$maniac" precision --scene "\$tiny" --cycles 1
"\$maniac" precision --scene no-such-scene.toml
"\$maniac" tape --scene problem1 -o t.tape
"\$maniac" tape --scene problem1 -o taken/t.tape
"\$maniac" compare --scene problem1 --cycles 1 --profile ias -q
"\$maniac" compare --scene no-such-scene.toml
"\$maniac" reproduce -o taken/out
"\$maniac" bench jobs run list.txt
"\$maniac" bench jobs merge in --out m.jsonl
"\$maniac" bench jobs merge taken --out m.jsonl
"\$maniac" bench accuracy run --scene "\$tiny" --reference none -o r.jsonl
"\$maniac" bench accuracy run --scene no-such-scene.toml -o r.jsonl
"\$maniac" bench accuracy --dir taken/a
"\$maniac" bench stability --quick -o taken/s
"\$maniac" bench robustness --quick --out taken/r
"\$maniac" bench skip --rounds 0
"\$maniac" bench speed --scene no-such-scene.toml
EOF2
}

# ---- signals (D4) ----

case_native_sigterm_without_checkpoint() {  # D4: "cannot rename a temporary file onto :", exit 1
  "$maniac" native --scene problem1 --cycles 1000000 --quiet --csv c.csv > out.txt 2> err.txt &
  local pid=$!
  sleep 1
  kill -TERM $pid
  wait $pid
  local got=$?
  [ $got = 130 ] || fail "exit $got, expected 130"
  stderr_has "problem1: interrupted after cycle"
  absent c.csv
}
case_native_sigint_without_checkpoint() {  # D4, by Ctrl-C's signal
  "$maniac" native --scene problem1 --cycles 1000000 --quiet > out.txt 2> err.txt &
  local pid=$!
  sleep 1
  kill -INT $pid
  wait $pid
  local got=$?
  [ $got = 130 ] || fail "exit $got, expected 130"
  stderr_has "problem1: interrupted after cycle"
}
case_run_sigterm_saves_whole_state() {  # SIGTERM stops a run between orders; the state is whole and resumes
  "$maniac" run "$cli/endless.img" --max-orders 0 --save-state s.state -q > out.txt 2> err.txt &
  local pid=$!
  sleep 0.5
  kill -TERM $pid
  wait $pid
  local got=$?
  [ $got = 130 ] || fail "exit $got, expected 130"
  run 20 "$maniac" run --resume s.state --max-orders 1 -q
}
case_run_sigkill_leaves_old_outputs() {  # a kill during a run leaves the old files whole
  echo old > s.state
  echo old > t.txt
  "$maniac" run "$cli/endless.img" --max-orders 0 --save-state s.state --trace t.txt -q > out.txt 2> err.txt &
  local pid=$!
  sleep 0.5
  kill -KILL $pid
  wait $pid
  same s.state old
  same t.txt old
}

# ---- runs that always end (D1, D6) ----

case_buffered_order_254_ends() {  # D1: spun for ever at 100 % CPU, deaf to SIGTERM
  run 1 "$maniac" run --resume "$catalogue/states/buffered_op_254.state" --max-orders 1000
  stderr_has "operation 254 with address 0 is no decoded order"
}
case_bad_output_refused_before_the_run() {  # D6: ran all its orders, then failed on the printer file
  run 1 "$maniac" run "$cli/endless.img" --max-orders 0 --printer-out nodir/p.txt --save-state s.state
  stderr_is "maniac: cannot write nodir/p.txt: the folder nodir does not exist"
  absent s.state
}

# ---- endless inputs, memory limits (D7, D8, D2) ----

case_endless_inputs_refused_at_once() {  # D8: read until memory ran out (25-45 s under 4 GB)
  ulimit -v 1000000
  for dev in /dev/zero /dev/urandom; do
    run 1 "$maniac" run "$dev"
    run 1 "$maniac" run "$cli/sum.img" --tape "$dev"
    run 1 "$maniac" run "$cli/sum.img" --profile "$dev"
    run 1 "$maniac" run --resume "$dev"
    run 1 "$maniac" native --scene "$dev"
    run 1 "$maniac" disasm "$dev"
    printf 'load %s\n' "$dev" > load.mon
    run 1 "$maniac" monitor "$cli/sum.img" --script load.mon
  done
  stderr_has "it is not a regular file"
}
case_pipe_refused_at_once() {  # D8: a pipe that never ends
  run 1 "$maniac" run <(yes 0000)
  stderr_has "it is not a regular file"
}
case_trace_streams_to_its_file() {  # D7: the whole trace was kept in memory (114 M orders ran out of it)
  ulimit -v 80000  # 80 MB: the trace below is 42 MB, kept whole it needs twice that
  run 20 "$maniac" run "$cli/endless.img" --max-orders 600000 --trace t.txt --save-state s.state -q
  [ "$(wc -l < t.txt)" = 600000 ] || fail "the trace has $(wc -l < t.txt) lines, expected 600000"
  [ -s s.state ] || fail "no state"
}
case_threads_that_cannot_be_made() {  # D2: aborted (exit 134, "terminate called without an active exception")
  ulimit -v 2000000
  run 0 "$maniac" native --scene modern --threads 256 --cycles 1 --quiet
}

# ---- full disk, file-size limit: all outputs or none ----

case_full_disk_takes_every_output() {  # outputs are renamed together: one that fails takes the others with it
  run 1 "$maniac" run "$cli/sum.img" --printer-out p.txt --drum-out d.drum --save-state /dev/full
  stderr_is "maniac: cannot write /dev/full: No space left on device"
  absent p.txt d.drum
}
case_file_size_limit_takes_every_output() {  # a write that fails part-way (EFBIG, as ENOSPC would)
  echo old > s.state
  trap '' XFSZ
  ulimit -f 8
  run 1 "$maniac" run "$cli/endless.img" --max-orders 2000 --trace t.txt --printer-out p.txt --save-state s.state
  stderr_is "maniac: cannot write t.txt: File too large"
  absent t.txt p.txt
  same s.state old
}
case_asm_full_disk_writes_nothing() {  # D19: the image was written, then the listing failed
  "$maniac" disasm "$cli/sum.img" -o sum.mas 2> err.txt || fail "disasm"
  run 1 "$maniac" asm sum.mas -o sum.img --listing /dev/full
  stderr_is "maniac asm: cannot write /dev/full: No space left on device"
  absent sum.img
}

# ---- the local job pool (D15, D16) ----

case_jobs_crlf_list() {  # D16: a CRLF list made result files named "x.jsonl\r", and merge took 0 bytes
  mkdir in && echo '{"x":1}' > in/a.jsonl
  printf 'maniac bench jobs merge in --out out/1.jsonl\r\nmaniac bench jobs merge in --out out/2.jsonl\r\n' > list.txt
  run 0 "$maniac" bench jobs run list.txt
  [ -f out/1.jsonl ] && [ -f out/2.jsonl ] || fail "the result files are not out/1.jsonl and out/2.jsonl: $(ls out | od -c | head -3)"
  run 0 "$maniac" bench jobs merge out --out all.jsonl
  [ "$(cat all.jsonl)" = "$(printf '{"x":1}\n{"x":1}')" ] || fail "merged: $(cat all.jsonl)"
  mkdir empty
  run 1 "$maniac" bench jobs merge empty --out none.jsonl
  stderr_is "maniac bench jobs merge: no result files (*.jsonl) in empty: nothing to merge"
  absent none.jsonl
}
case_jobs_folder_that_cannot_be_made() {  # D15: the jobs before it ran on, orphaned, when a later job's folder failed
  mkdir in && echo '{"x":1}' > in/a.jsonl && echo "a file" > taken
  printf 'maniac bench jobs merge in --out out/1.jsonl\nmaniac bench jobs merge in --out taken/2.jsonl\n' > list.txt
  run 1 "$maniac" bench jobs run list.txt
  stderr_has "line 2: cannot make the folder taken of taken/2.jsonl"
  absent out/1.jsonl
}
case_jobs_sigint_to_the_pool_alone() {  # D15: a SIGINT to the pool alone left its jobs running
  local tag="fault-orphan-$$"
  # Jobs long enough to be stopped: the modern scene's native runs take
  # minutes (problem 1's emulated runs, which the case once used, now end
  # within the 0.7 s).
  printf 'maniac bench accuracy run --scene modern --engine native --reference none --label %s --out r/1.jsonl\n' "$tag" > list.txt
  printf 'maniac bench accuracy run --scene modern --engine native --reference none --label %s --out r/2.jsonl\n' "$tag" >> list.txt
  "$maniac" bench jobs run list.txt -j 2 > out.txt 2> err.txt &
  local pool=$!
  sleep 0.7
  kill -INT $pool
  wait $pool
  local got=$?
  [ $got = 130 ] || fail "exit $got, expected 130"
  # The pool has reaped its jobs before it exits; a loaded machine may still
  # be tearing the processes down: look for up to 3 s.
  local i
  for i in $(seq 30); do
    ps -eo args | grep -v grep | grep -q -- "$tag" || break
    sleep 0.1
  done
  if ps -eo args | grep -v grep | grep -q -- "$tag"; then
    ps -eo pid,args | grep -v grep | grep -- "$tag" | awk '{print $1}' | xargs -r kill -KILL
    fail "a job outlived its pool"
  fi
  stderr_has "interrupted: the running jobs were stopped"
}

case_stability_outputs_all_or_none() {  # the plots were written, then the report failed: new plots beside no report
  mkdir -p st/stability.md
  run 1 "$maniac" bench stability --quick --cases symmetry -o st
  stderr_is "maniac bench stability: cannot write st/stability.md: it is a folder"
  [ "$(ls st)" = stability.md ] || fail "a plot was written: $(ls st)"
  rmdir st/stability.md && echo old > st/stability.md
  trap '' XFSZ
  ulimit -f 4  # 2 KB: the report fits, its plot (26 KB) does not
  run 1 "$maniac" bench stability --quick --cases symmetry -o st
  stderr_has "File too large"
  [ "$(ls st)" = stability.md ] || fail "a plot was left: $(ls st)"
  same st/stability.md old
}

case_accuracy_report_outputs_all_or_none() {  # the CSV was written, then report.md failed
  run 0 "$maniac" bench accuracy run --scene "$catalogue/good/tiny.toml" --reference none -o r/1.jsonl
  run 0 "$maniac" bench jobs merge r --out m.jsonl
  mkdir -p d/report.md
  run 1 "$maniac" bench accuracy report m.jsonl --dir d
  stderr_is "maniac bench accuracy report: cannot write d/report.md: it is a folder"
  [ "$(ls d)" = report.md ] || fail "a file was written: $(ls d)"
}

# ---- a report folder replaced whole ----

# out/ holds a new report, whole: report.html, every picture report.md names,
# and nothing of the old report (its picture old.png).
new_report_whole() {
  [ ! -e out/old.png ] || fail "the old report's picture is beside the new report"
  [ -s out/report.html ] || fail "no report.html"
  local png
  for png in $(grep -o '([a-z0-9-]*\.png)' out/report.md | tr -d '()' | sort -u); do
    [ -s "out/$png" ] || fail "the new report names $png, which is not in out/"
  done
}
case_reproduce_killed_while_writing() {  # the old report or the new one, whole, never a mix
  mkdir out && echo old > out/report.md && echo old > out/old.png
  "$maniac" reproduce --cycles 1 --profile ias -o out > out.txt 2> err.txt &
  local pid=$!
  # Its writing window opens with the new folder beside the old one: killed
  # as soon as that is seen, while it fills the new folder.
  until compgen -G 'out.new.*' > /dev/null; do
    kill -0 $pid 2> /dev/null || fail "reproduce ended before it wrote: $(cat err.txt)"
  done
  kill -KILL $pid
  wait $pid
  if [ "$(cat out/report.md)" = old ]; then
    [ "$(cd out && ls | tr '\n' ' ')" = "old.png report.md " ] || fail "the old report is not whole: $(ls out)"
    same out/old.png old
  else
    new_report_whole
  fi
  compgen -G 'out.new.*' > /dev/null || fail "killed after its writing window (no folder left beside out): nothing was shown"
  # Left to run, the new report takes the old one's place whole.
  run 0 "$maniac" reproduce --cycles 1 --profile ias -o out
  new_report_whole
}

case_reproduce_file_size_limit_keeps_the_old_report() {  # a full disk left the old report.md beside new figures
  mkdir out && echo old > out/report.md
  trap '' XFSZ
  ulimit -f 16  # 8 KB: the pictures do not fit, as on a full disk (EFBIG for ENOSPC)
  run 1 "$maniac" reproduce --cycles 1 --profile ias -o out
  stderr_has "File too large"
  [ "$(ls out)" = report.md ] || fail "the old report is not whole: $(ls out)"
  same out/report.md old
  ! compgen -G 'out.new.*' > /dev/null || fail "a folder was left beside out: $(ls -d out.new.*)"
}

# ---- memory: refused up front with the figure it would need (D9) ----

case_lists_that_cannot_fit_are_refused() {  # D9: a bare std::bad_alloc
  ulimit -v 4000000  # 4 GB: the lattice of 10^7 points fits, its candidate lists (40 GB) do not
  # The lattice checks' periodic box, its spacing made fine enough for 10^7 points.
  { cat "$top/tests/sim/periodic_lattice.toml"; printf '[neighbours]\ncandidates = 1000\n'; } > big.toml
  run 1 "$maniac" native --scene big.toml --set gas.spacing=0.00506 --set gas.points=0 --cycles 0 --quiet
  stderr_is "big.toml:22:14: error: 9998244 points with 1000 candidates each need at least 38.4 GiB for their lists, more than the 3.8 GiB this process may take (expected fewer points (a larger gas.spacing) or fewer candidates)"
}

#!/usr/bin/env bash
# `maniac run` on a terminal (docs/assembly.md, the heartbeat): an endless
# program run under a pseudo-terminal (script(1)) prints a progress line
# every 3 s (orders, machine time, the host's rate, where control is), and
# Ctrl-C (SIGINT, sent here by timeout after 5 s) stops it cleanly, saying
# where. Off a terminal nothing of it is printed (the second run).
# Usage: heartbeat_pty.sh MANIAC IMAGE
set -euo pipefail
maniac=$1 image=$2
out=$(mktemp)
trap 'rm -f "$out"' EXIT
fail() { echo "heartbeat_pty: $1; the output:"; cat "$out"; exit 1; }

timeout -k 2 15 script -qec "timeout -s INT 5 '$maniac' run '$image'" /dev/null > "$out" 2>&1 || true
grep -Eq "^maniac run: [0-9]+ orders, machine time .* M orders/s on this host, at 0000 L" "$out" || fail "no heartbeat line"
grep -q "stopped: interrupted at 0000 L (JMPL   0000)" "$out" || fail "Ctrl-C did not stop the run saying where"

timeout -s INT 4 "$maniac" run "$image" > "$out" 2>&1 || true
grep -q "^maniac run: " "$out" && fail "a heartbeat off a terminal"
grep -q "stopped: interrupted" "$out" || fail "off a terminal, Ctrl-C did not stop the run"
echo "heartbeat_pty: passed"

#!/bin/bash
# A job list as a Slurm job array: task N runs line N of the list, unchanged.
#   sbatch --array=1-$(wc -l < LIST) sim/accuracy/jobs.sbatch LIST
# `maniac` must be on PATH on the nodes and MANIAC_HOME point at the source
# tree (export them before sbatch; Slurm passes the environment on). A task
# whose result file exists exits at once, so resubmitting the array resumes.
# Results land where each line's --out says (a shared file system); merge them
# afterwards with `maniac bench jobs merge DIR --out merged.jsonl`.
#SBATCH --job-name=maniac-jobs
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
list="${1:?usage: sbatch --array=1-\$(wc -l < LIST) jobs.sbatch LIST}"
line="$(sed -n "${SLURM_ARRAY_TASK_ID}p" "$list")"
[ -n "$line" ] || { echo "no line ${SLURM_ARRAY_TASK_ID} in $list" >&2; exit 2; }
out="$(printf '%s\n' "$line" | sed -n 's/.*--out[= ]\([^ ]*\).*/\1/p' | tr -d "'")"
if [ -n "$out" ] && [ -e "$out" ]; then exit 0; fi
mkdir -p "$(dirname "$out")"
# The list's lines are plain words with '...' quoting only (jobs.hpp), so the
# shell splits them exactly as the local pool does.
eval "$line"

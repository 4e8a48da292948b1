#!/usr/bin/env bash
# scripts/slurm/sweep.sh: run an rfptbench sweep on a Slurm cluster as a job array.
#
#   scripts/slurm/sweep.sh SWEEP --tasks N [--store DIR] [--bin PATH] [--cpus-per-task C]
#                          [sbatch options...]
#
# What it submits (two sbatch calls, job scripts fed to sbatch on standard input):
#   1. a job array of N tasks (sbatch --array=0-(N-1)); task K runs
#        rfptbench sweep SWEEP --shard K/N --jobs CPUS --db DIR/<name>.shard<K>.sqlite
#      where CPUS is what Slurm gave the task ($SLURM_CPUS_PER_TASK, else the first number of
#      $SLURM_JOB_CPUS_PER_NODE, else 1). Shard K holds the runs whose index ≡ K (mod N).
#   2. a merge job, --dependency=afterok:<array job> (and --kill-on-invalid-dep=yes, so it is
#      cancelled instead of pending for ever when a task fails), which runs
#        rfptbench sweep-merge DIR/<name>.sqlite DIR/<name>.shard0.sqlite ... shard<N-1>.sqlite
#        rfptbench sweep-report DIR/<name>.sqlite      (writes DIR/<name>/report.{json,csv,md})
# <name> is the sweep file's stem (sweeps/noise-qd.toml -> noise-qd), as rfptbench names it.
# It prints array_job=ID, merge_job=ID and store=PATH (one per line, on standard output).
#
# On a real cluster:
#   - Every task writes its own store, so no two processes ever write one SQLite file (SQLite
#     over NFS/Lustre locking is unreliable); the merge job unions them. DIR (--store), the
#     sweep file, the binary and the data folder must still be on a filesystem that the
#     compute nodes and the submitting host share, at the same paths: the script passes
#     absolute paths.
#   - Build the binary once for the nodes (`make build-compute` needs no OSMesa/FFmpeg) and
#     give it with --bin, or put rfptbench on PATH. Set RFPTBENCH_DATA_DIR to the shared copy
#     of the data (models/, scenarios/, sweeps/) if the binary cannot find it itself; when it
#     is set it is written into the job scripts.
#   - Pass the site's options after the script's own: e.g. -p PARTITION, -A ACCOUNT,
#     -t 01:00:00, --mem-per-cpu=1G; they go to both sbatch calls. --array, --dependency and
#     --wrap are the script's own and refused.
#   - A failed or pre-empted task can be re-run: a re-run of a shard skips the runs already in
#     its store. Re-submitting the whole sweep with the same --store continues every shard,
#     and the merge is idempotent.
#   - Slurm's MaxArraySize (default 1001) bounds --tasks; more tasks than runs leave some
#     shards empty, which is harmless.
#   - Logs: DIR/logs/<name>.<array job>_<task>.out and DIR/logs/<name>.merge.<job>.out.
#   - The job scripts go to sbatch on standard input; `scontrol write batch_script ID` shows
#     one while Slurm still knows the job.
#
# Exit status: 0 once both jobs are submitted; 2 on bad usage, a missing sweep file, sbatch
# or binary (one line on stderr); 1 when sbatch refuses a job (the array job is then
# cancelled if the merge job could not be submitted).
set -euo pipefail

prog=sweep.sh
case "${BASH_SOURCE[0]}" in
  */*) here=$(cd "${BASH_SOURCE[0]%/*}" && pwd) ;;
  *) here=$PWD ;;
esac
repo=$(cd "$here/../.." && pwd)

usage() {
  cat <<EOF
Usage: scripts/slurm/sweep.sh SWEEP --tasks N [options] [sbatch options...]

Submits rfptbench sweep SWEEP to Slurm as a job array of N tasks (task K runs shard K/N
into STORE/<name>.shard<K>.sqlite with --jobs = the CPUs Slurm gave it), then a job that,
once every task succeeded (afterok), merges the shards into STORE/<name>.sqlite and writes
its report (STORE/<name>/report.{json,csv,md}). Prints array_job=, merge_job= and store=.

SWEEP comes before any sbatch option. It is a .toml path, or the name of a shipped sweep
(\$RFPTBENCH_DATA_DIR/sweeps, else sweeps/ of this repository). <name> is its file's stem.

Options:
  --tasks N            number of array tasks (shards), required, N >= 1
  --store DIR          where the stores and logs/ go (default: results/sweeps, relative to
                       the current directory); must be on a filesystem the nodes share
  --bin PATH           the rfptbench binary (default: rfptbench on PATH, else
                       build/bin/rfptbench of this repository); must exist on the nodes
  --cpus-per-task C    CPUs per array task, passed to sbatch (default 1)
  -h, --help           this help
Anything else is passed to both sbatch calls (e.g. -p PARTITION -A ACCOUNT -t 30);
--array, --dependency and --wrap are refused. RFPTBENCH_DATA_DIR, when set, is exported to
the jobs. The merge job is cancelled (--kill-on-invalid-dep=yes) if any task fails; re-run
the failed shards by submitting again with the same --store (stored runs are skipped).
Logs: STORE/logs/. Exit status: 0 submitted, 2 bad usage, 1 sbatch refused a job.
EOF
}

die() {
  echo "$prog: error: $*" >&2
  exit 2
}

abspath() {  # an absolute form of $1 (an existing or new path), without resolving links
  case "$1" in
    /*) printf '%s\n' "$1" ;;
    *) printf '%s/%s\n' "$PWD" "${1#./}" ;;
  esac
}

is_uint() { [[ "$1" =~ ^[0-9]{1,9}$ ]]; }

sweep=""
tasks=""
store="results/sweeps"
bin=""
cpus=1
passthrough=()

need_value() {  # option, remaining argument count
  [ "$2" -ge 2 ] || die "$1 needs a value (see --help)"
}

while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --tasks) need_value "$1" $#; tasks=$2; shift 2 ;;
    --tasks=*) tasks=${1#*=}; shift ;;
    --store) need_value "$1" $#; store=$2; shift 2 ;;
    --store=*) store=${1#*=}; shift ;;
    --bin) need_value "$1" $#; bin=$2; shift 2 ;;
    --bin=*) bin=${1#*=}; shift ;;
    --cpus-per-task | -c) need_value "$1" $#; cpus=$2; shift 2 ;;
    --cpus-per-task=*) cpus=${1#*=}; shift ;;
    -a | --array | --array=* | -d | --dependency | --dependency=* | --wrap | --wrap=*)
      die "${1%%=*} is set by this script and cannot be passed to sbatch" ;;
    --)
      shift; passthrough+=("$@"); break ;;
    -*) passthrough+=("$1"); shift ;;
    *)
      if [ -z "$sweep" ] && [ ${#passthrough[@]} -eq 0 ]; then
        sweep=$1
      else
        passthrough+=("$1")
      fi
      shift ;;
  esac
done

[ -n "$sweep" ] || die "no sweep given (usage: sweep.sh SWEEP --tasks N [...]; see --help)"

# The sweep file, as rfptbench resolves it: a path when it ends in .toml or has a '/',
# else a shipped sweep's name.
if [[ "$sweep" == *.toml || "$sweep" == */* ]]; then
  [ -f "$sweep" ] || die "$sweep: no such sweep file"
  sweep_file=$(abspath "$sweep")
else
  data_dir=${RFPTBENCH_DATA_DIR:-$repo}
  [ -f "$data_dir/sweeps/$sweep.toml" ] ||
    die "$sweep: no such sweep file ($data_dir/sweeps/$sweep.toml)"
  sweep_file=$(abspath "$data_dir/sweeps/$sweep.toml")
fi
name=${sweep_file##*/}
name=${name%.toml}

[ -n "$tasks" ] || die "--tasks N is required (see --help)"
{ is_uint "$tasks" && [ "$((10#$tasks))" -ge 1 ]; } ||
  die "--tasks: expected a whole number >= 1, got '$tasks'"
tasks=$((10#$tasks))
{ is_uint "$cpus" && [ "$((10#$cpus))" -ge 1 ]; } ||
  die "--cpus-per-task: expected a whole number >= 1, got '$cpus'"
cpus=$((10#$cpus))
[ -n "$store" ] || die "--store: empty directory name"

command -v sbatch > /dev/null 2>&1 || die "sbatch not found on PATH (is this a Slurm login node?)"

if [ -z "$bin" ]; then
  if command -v rfptbench > /dev/null 2>&1; then
    bin=$(command -v rfptbench)
  else
    bin="$repo/build/bin/rfptbench"
  fi
fi
[[ "$bin" == */* ]] || bin=$(command -v "$bin" 2> /dev/null || printf '%s' "$bin")
{ [ -f "$bin" ] && [ -x "$bin" ]; } || die "$bin: no rfptbench binary there (give one with --bin)"
bin=$(abspath "$bin")

store=$(abspath "$store")
mkdir -p "$store/logs" || die "$store: cannot create the store directory"
final="$store/$name.sqlite"

# The lines the job scripts start with: the values, quoted for bash.
preamble=$(
  printf '#!/bin/bash\nset -euo pipefail\n'
  if [ -n "${RFPTBENCH_DATA_DIR:-}" ]; then
    printf 'export RFPTBENCH_DATA_DIR=%q\n' "$RFPTBENCH_DATA_DIR"
  fi
  printf 'bin=%q\nsweep=%q\nstore=%q\nname=%q\ntasks=%q\n' \
    "$bin" "$sweep_file" "$store" "$name" "$tasks"
)

task_script="$preamble"$'\n'$(
  cat <<'EOF'
k=${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}
# The CPUs Slurm allocated: SLURM_CPUS_PER_TASK when --cpus-per-task was given, else the
# first count of SLURM_JOB_CPUS_PER_NODE (e.g. "2(x3),1" -> 2), else 1.
cpus=${SLURM_CPUS_PER_TASK:-${SLURM_JOB_CPUS_PER_NODE:-1}}
cpus=${cpus%%[(,]*}
[[ "$cpus" =~ ^[0-9]+$ ]] && [ "$cpus" -ge 1 ] || cpus=1
[ "$cpus" -le 256 ] || cpus=256
echo "$(date -u +%FT%TZ) $(hostname): shard $k/$tasks of $sweep on $cpus CPUs"
exec "$bin" sweep "$sweep" --shard "$k/$tasks" --jobs "$cpus" \
  --db "$store/$name.shard$k.sqlite"
EOF
)

merge_script="$preamble"$'\n'$(
  cat <<'EOF'
shards=()
for ((k = 0; k < tasks; k++)); do
  f="$store/$name.shard$k.sqlite"
  [ -f "$f" ] || { echo "merge: $f is missing" >&2; exit 1; }
  shards+=("$f")
done
echo "$(date -u +%FT%TZ) $(hostname): merging $tasks shards into $store/$name.sqlite"
"$bin" sweep-merge "$store/$name.sqlite" "${shards[@]}"
"$bin" sweep-report "$store/$name.sqlite"
EOF
)

job_id() {  # the id in `sbatch --parsable` output ("ID" or "ID;CLUSTER")
  local id=${1%%;*}
  id=${id//[[:space:]]/}
  [[ "$id" =~ ^[0-9]+$ ]] || return 1
  printf '%s\n' "$id"
}

if ! out=$(sbatch --parsable \
  --job-name="rfpt-$name" \
  --array="0-$((tasks - 1))" \
  --cpus-per-task="$cpus" \
  --ntasks=1 \
  --output="$store/logs/$name.%A_%a.out" \
  "${passthrough[@]}" <<< "$task_script"); then
  echo "$prog: error: sbatch refused the array job" >&2
  exit 1
fi
array_id=$(job_id "$out") || { echo "$prog: error: unexpected sbatch output: $out" >&2; exit 1; }

if ! out=$(sbatch --parsable \
  --job-name="rfpt-$name-merge" \
  --dependency="afterok:$array_id" \
  --kill-on-invalid-dep=yes \
  --ntasks=1 \
  --cpus-per-task=1 \
  --output="$store/logs/$name.merge.%j.out" \
  "${passthrough[@]}" <<< "$merge_script") || ! merge_id=$(job_id "$out"); then
  echo "$prog: error: the merge job was not submitted; cancelling array job $array_id" >&2
  scancel "$array_id" 2> /dev/null || true
  exit 1
fi

echo "$prog: array job $array_id ($tasks tasks of $name), merge job $merge_id after it" >&2
echo "array_job=$array_id"
echo "merge_job=$merge_id"
echo "store=$final"

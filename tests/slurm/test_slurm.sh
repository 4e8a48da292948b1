#!/usr/bin/env bash
# tests/slurm/test_slurm.sh: end-to-end test of scripts/slurm/sweep.sh on a real Slurm cluster.
#
#   bash tests/slurm/test_slurm.sh RFPTBENCH_BIN SOURCE_DIR WORK_DIR
#
# Brings up a one-node Slurm cluster on this machine (Debian's slurmctld, slurmd,
# slurm-client and munge; as root), runs a 12-run sweep as a job array of 4 tasks through
# scripts/slurm/sweep.sh, waits for its merge job, and checks that
#   - every task and the merge job completed (scontrol) and wrote its store and log,
#   - every shard store holds exactly the runs of its shard (run_index ≡ K mod 4),
#   - the merged store equals a local `rfptbench sweep ... --jobs 2` run for run (table runs,
#     every column but wall_s, ns_per_step and finished_utc; Python's sqlite3),
#   - the report files exist.
# Then it stops the daemons it started (by their pid files; also on failure, by a trap) and
# cancels any job of its own still queued. About 15-30 s.
#
# The cluster lives in WORK_DIR/cluster: slurm.conf (given to the daemons with -f and to the
# clients through SLURM_CONF), state, spool, logs and pid files, on two free loopback ports
# from 16817 up; a system Slurm on the default ports is not touched. Munge: an already
# running munged (on /run/munge/munge.socket.2) is used as it is; else the test sets up
# /run/munge, /var/log/munge, /var/lib/munge and the key /etc/munge/munge.key (created if
# absent) for user munge, starts munged as munge and stops it at the end.
#
# On a real cluster there is nothing of this to do: submit with scripts/slurm/sweep.sh from a
# login node, with --store, the binary and the data on a filesystem the nodes share (each
# task writes its own shard store; the merge job unions them). See that script's header.
#
# Needs: root, the Debian packages slurmctld slurmd slurm-client munge (`make deps`),
# /usr/bin/python3. Exit 0 on success; 1 with a line "test_slurm: FAIL: ..." otherwise.
set -euo pipefail

prog=test_slurm
fail() {
  echo "$prog: FAIL: $*" >&2
  exit 1
}
log() { echo "$prog: $*"; }

[ $# -eq 3 ] || fail "usage: test_slurm.sh RFPTBENCH_BIN SOURCE_DIR WORK_DIR"
abspath() { case "$1" in /*) printf '%s\n' "$1" ;; *) printf '%s/%s\n' "$PWD" "$1" ;; esac; }
bin=$(abspath "$1")
src=$(abspath "$2")
work=$(abspath "$3")
[ -x "$bin" ] || fail "$bin: no rfptbench binary"
[ -f "$src/scripts/slurm/sweep.sh" ] || fail "$src: no scripts/slurm/sweep.sh there"
[ "$(id -u)" -eq 0 ] || fail "needs root (to run munged and the Slurm daemons); run \`make deps\` as root, then this test as root"
for b in slurmctld slurmd sinfo sbatch squeue scontrol scancel munged munge; do
  command -v "$b" > /dev/null 2>&1 || [ -x "/usr/sbin/$b" ] ||
    fail "$b not found: the Slurm packages are missing; run \`make deps\` (Debian: slurmctld slurmd slurm-client munge)"
done
py=/usr/bin/python3
[ -x "$py" ] || fail "$py not found"
export PATH="$PATH:/usr/sbin:/sbin"

host=$(hostname -s)
[ -n "$host" ] || fail "hostname -s is empty"
cluster="$work/cluster"
conf="$cluster/slurm.conf"
store="$work/store"
export SLURM_CONF="$conf"
export RFPTBENCH_DATA_DIR="$src"

munge_pid=""        # the munged this test started, if any
daemons_started=0
job_ids=()

alive() {  # pid, expected command name
  [ -n "$1" ] && [ -r "/proc/$1/comm" ] && [ "$(cat "/proc/$1/comm" 2> /dev/null)" = "$2" ]
}

stop_pids() {  # pid name [pid name ...]: TERM to each, up to 15 s, then KILL
  local -a pids=() names=()
  local i j
  while [ $# -ge 2 ]; do
    if alive "$1" "$2"; then
      pids+=("$1"); names+=("$2")
      kill -TERM "$1" 2> /dev/null || true
    fi
    shift 2
  done
  for ((i = 0; i < 150; i++)); do
    local any=0
    for j in "${!pids[@]}"; do alive "${pids[$j]}" "${names[$j]}" && any=1; done
    [ "$any" -eq 0 ] && return 0
    sleep 0.1
  done
  for j in "${!pids[@]}"; do
    if alive "${pids[$j]}" "${names[$j]}"; then
      echo "$prog: ${names[$j]} (${pids[$j]}) did not stop on TERM; killing it" >&2
      kill -KILL "${pids[$j]}" 2> /dev/null || true
    fi
  done
}

pid_in() {  # the pid in a pid file, or nothing
  if [ -f "$1" ]; then tr -dc 0-9 < "$1" || true; fi
}

stop_slurm_daemons() {
  stop_pids "$(pid_in "$cluster/slurmd.pid")" slurmd "$(pid_in "$cluster/slurmctld.pid")" slurmctld
}

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [ "$daemons_started" -eq 1 ]; then
    if [ ${#job_ids[@]} -gt 0 ]; then
      local left
      left=$(squeue -h -j "$(IFS=,; echo "${job_ids[*]}")" -o %i 2> /dev/null || true)
      if [ -n "$left" ]; then
        scancel "${job_ids[@]}" 2> /dev/null || true
        for ((i = 0; i < 50; i++)); do
          [ -z "$(squeue -h -j "$(IFS=,; echo "${job_ids[*]}")" -o %i 2> /dev/null || true)" ] && break
          sleep 0.2
        done
      fi
    fi
  fi
  stop_slurm_daemons
  if [ -n "$munge_pid" ]; then stop_pids "$munge_pid" munged; fi
  if [ "$rc" -ne 0 ] && [ -d "$cluster" ]; then
    for f in "$cluster/slurmctld.log" "$cluster/slurmd.log"; do
      [ -f "$f" ] && { echo "--- last lines of $f" >&2; tail -n 15 "$f" >&2; }
    done
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "$prog: FAIL: interrupted" >&2; exit 130' INT
trap 'echo "$prog: FAIL: terminated" >&2; exit 143' TERM

t0=$SECONDS

# Daemons a previous, interrupted run of this test left (their pid files are in WORK_DIR).
stop_slurm_daemons
rm -rf "$cluster" "$store" "$work/local"
mkdir -p "$cluster/state" "$cluster/spool" "$store" "$work/local"

# --- munge ------------------------------------------------------------------------------
if munge -n < /dev/null > /dev/null 2>&1; then
  log "using the munged already running"
else
  if pgrep -x munged > /dev/null 2>&1; then
    fail "a munged runs but does not answer on /run/munge/munge.socket.2 (not started by this test; left alone)"
  fi
  id munge > /dev/null 2>&1 || fail "no user munge: the munge package is missing; run \`make deps\`"
  install -d -o munge -g munge -m 0755 /run/munge
  install -d -o munge -g munge -m 0700 /var/log/munge
  install -d -o munge -g munge -m 0711 /var/lib/munge
  install -d -o munge -g munge -m 0700 /etc/munge
  if [ ! -s /etc/munge/munge.key ]; then
    log "creating /etc/munge/munge.key"
    if ! mungekey --create --keyfile=/etc/munge/munge.key > /dev/null 2>&1; then
      dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    fi
    chown munge:munge /etc/munge/munge.key
    chmod 0400 /etc/munge/munge.key
  fi
  runuser -u munge -- /usr/sbin/munged --force ||
    fail "munged did not start (see /var/log/munge/munged.log)"
  for ((i = 0; i < 50; i++)); do
    munge -n < /dev/null > /dev/null 2>&1 && break
    sleep 0.1
  done
  [ -f /run/munge/munged.pid ] && munge_pid=$(tr -dc 0-9 < /run/munge/munged.pid)
  alive "$munge_pid" munged || fail "munged started but wrote no usable /run/munge/munged.pid"
  munge -n < /dev/null > /dev/null 2>&1 || fail "munged ($munge_pid) does not answer"
  log "started munged ($munge_pid)"
fi

# --- slurm.conf on two free ports -------------------------------------------------------
read -r ctld_port slurmd_port < <("$py" - <<'EOF'
import socket
free = []
for port in range(16817, 17817):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as Slurm binds
    try:
        s.bind(("0.0.0.0", port))
        free.append(port)
    except OSError:
        pass
    finally:
        s.close()
    if len(free) == 2:
        break
print(*free)
EOF
)
[ -n "${slurmd_port:-}" ] || fail "found no two free TCP ports in 16817-17816"
cpus=$(nproc)
[ "$cpus" -gt 2 ] && cpus=2

cat > "$conf" <<EOF
# Generated by tests/slurm/test_slurm.sh: a one-node test cluster, everything in $cluster.
ClusterName=rfptbenchtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/slurmctld.log
SlurmdLogFile=$cluster/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF

# --- the daemons ------------------------------------------------------------------------
daemons_started=1
slurmctld -f "$conf" || fail "slurmctld did not start"
slurmd -f "$conf" -N "$host" || fail "slurmd did not start"
log "slurmctld and slurmd started for $host on ports $ctld_port/$slurmd_port"

state=""
for ((i = 0; i < 300; i++)); do
  state=$(sinfo -h -N -n "$host" -o %T 2> /dev/null | head -n 1 || true)
  [ "$state" = idle ] && break
  sleep 0.1
done
if [ "$state" != idle ]; then
  scontrol show node "$host" >&2 2> /dev/null || true
  fail "node $host not idle after 30 s (state: '${state:-none}')"
fi
log "node $host idle after $((SECONDS - t0)) s"

# --- the sweep, locally and on the cluster ----------------------------------------------
sweep="$work/slurmtest.toml"
cat > "$sweep" <<'EOF'
description = "slurm test"
scenario = "noise"
controllers = ["pd", "rfpt"]
replicates = 3
seed = 1
duration = 0.5
[[axis]]
key = "sensor.noise_qd"
values = [1e-4, 1e-3]
EOF

"$bin" sweep "$sweep" --jobs 2 --db "$work/local/slurmtest.sqlite" > "$work/local/sweep.log" 2>&1 ||
  { cat "$work/local/sweep.log" >&2; fail "the local sweep failed"; }

# The script's usage errors, before the real submission.
if bash "$src/scripts/slurm/sweep.sh" "$work/missing.toml" --tasks 4 > /dev/null 2>&1; then
  fail "sweep.sh accepted a missing sweep file"
fi
if bash "$src/scripts/slurm/sweep.sh" "$sweep" --tasks 0 --bin "$bin" > /dev/null 2>&1; then
  fail "sweep.sh accepted --tasks 0"
fi

out=$(bash "$src/scripts/slurm/sweep.sh" "$sweep" --tasks 4 --store "$store" --bin "$bin" \
  --cpus-per-task 1 -p test --time=5) || fail "scripts/slurm/sweep.sh failed: $out"
echo "$out"
array_id=$(sed -n 's/^array_job=//p' <<< "$out")
merge_id=$(sed -n 's/^merge_job=//p' <<< "$out")
final=$(sed -n 's/^store=//p' <<< "$out")
[[ "$array_id" =~ ^[0-9]+$ && "$merge_id" =~ ^[0-9]+$ ]] || fail "sweep.sh printed no job ids"
job_ids=("$array_id" "$merge_id")
[ "$final" = "$store/slurmtest.sqlite" ] || fail "sweep.sh printed store=$final, expected $store/slurmtest.sqlite"

deadline=$((SECONDS + 60))
while :; do
  left=$(squeue -h -j "$array_id,$merge_id" -o '%i %T %r' 2> /dev/null || true)
  [ -z "$left" ] && break
  if [ "$SECONDS" -ge "$deadline" ]; then
    echo "$left" >&2
    fail "jobs $array_id/$merge_id still queued after 60 s"
  fi
  sleep 0.5
done
log "array job $array_id and merge job $merge_id left the queue after $((SECONDS - t0)) s"

# --- checks -----------------------------------------------------------------------------
jobstates=$(scontrol -o show job "$array_id" 2> /dev/null; scontrol -o show job "$merge_id" 2> /dev/null) || true
n_done=$(grep -c 'JobState=COMPLETED .*ExitCode=0:0' <<< "$jobstates" || true)
if [ "$n_done" -ne 5 ]; then
  sed -E 's/^(JobId=[^ ]*).* (JobName=[^ ]*).* (JobState=[^ ]*).* (ExitCode=[^ ]*).*/\1 \2 \3 \4/' \
    <<< "$jobstates" >&2 || true
  for f in "$store"/logs/*; do [ -f "$f" ] && { echo "--- $f" >&2; cat "$f" >&2; }; done
  fail "expected 5 completed jobs (4 tasks and the merge) with exit 0, scontrol shows $n_done"
fi
for k in 0 1 2 3; do
  [ -f "$store/slurmtest.shard$k.sqlite" ] || fail "no shard store $store/slurmtest.shard$k.sqlite"
  tlog="$store/logs/slurmtest.${array_id}_$k.out"
  [ -f "$tlog" ] || fail "no log of task $k in $store/logs"
  # --cpus-per-task 1: the task must have run its shard with --jobs 1.
  grep -q "shard $k/4: 3 runs, .* to run on 1 threads" "$tlog" ||
    { cat "$tlog" >&2; fail "task $k did not run shard $k/4 on the 1 CPU Slurm gave it"; }
done
[ -f "$store/logs/slurmtest.merge.$merge_id.out" ] || fail "no log of the merge job in $store/logs"
[ -f "$final" ] || fail "no merged store $final"
for ext in json csv md; do
  [ -s "$store/slurmtest/report.$ext" ] || fail "no report $store/slurmtest/report.$ext"
done

"$py" - "$work/local/slurmtest.sqlite" "$final" "$store" <<'EOF' || fail "the stores differ (above)"
import math, sqlite3, sys

local_db, merged_db, store = sys.argv[1:4]
IGNORED = {"wall_s", "ns_per_step", "finished_utc"}

def rows(path):
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    con.row_factory = sqlite3.Row
    cols = [r[1] for r in con.execute("PRAGMA table_info(runs)")]
    data = {r["run_id"]: {c: r[c] for c in cols if c not in IGNORED}
            for r in con.execute("SELECT * FROM runs")}
    con.close()
    return cols, data

def same(a, b):
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b

lc, local = rows(local_db)
mc, merged = rows(merged_db)
errors = []
if set(lc) != set(mc):
    errors.append(f"columns differ: local {sorted(set(lc) - set(mc))}, merged {sorted(set(mc) - set(lc))}")
if len(local) != 12:
    errors.append(f"the local store holds {len(local)} runs, expected 12")
if set(local) != set(merged):
    errors.append(f"run ids differ: only local {sorted(set(local) - set(merged))[:5]}, "
                  f"only merged {sorted(set(merged) - set(local))[:5]}")
for rid in sorted(set(local) & set(merged)):
    for c, v in local[rid].items():
        if c in merged[rid] and not same(v, merged[rid][c]):
            errors.append(f"run {rid}: {c} = {v!r} locally, {merged[rid][c]!r} merged")
for k in range(4):
    _, shard = rows(f"{store}/slurmtest.shard{k}.sqlite")
    want = {rid for rid, r in local.items() if r["run_index"] % 4 == k}
    if set(shard) != want:
        errors.append(f"shard {k} holds runs {sorted(r['run_index'] for r in shard.values())}, "
                      f"expected {sorted(local[r]['run_index'] for r in want)}")
if errors:
    print("\n".join(errors[:20]), file=sys.stderr)
    sys.exit(1)
print(f"test_slurm: merged store equals the local run: {len(merged)} runs, "
      f"{len(lc) - len(IGNORED & set(lc))} columns compared")
EOF

log "PASS in $((SECONDS - t0)) s"

#!/usr/bin/env bash
# Sharding through a real scheduler: starts a private single-node Slurm (munged, slurmctld, slurmd;
# config, key, sockets, state and logs in a scratch folder, own ports; recipe in
# ../shared/reference/slurm_local.md), submits the quick sanity experiment as a 3-task job array plus
# the dependent merge job with scripts/slurm_submit.sh, waits for the merge, and checks that the
# merged results.csv equals an unsharded run's apart from the time_ms.* columns.
# Skips (exit 77) when not root, when slurm-wlm/munge are not installed or the daemons do not start.
# Every daemon it starts is stopped on exit. PB_KEEP_SCRATCH=1 keeps the scratch folder.
# Usage: slurm_array_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

[ "$(id -u)" -eq 0 ] || skip "needs root to start slurmd/munged without systemd (running as uid $(id -u))"
for tool in munged munge unmunge slurmctld slurmd sbatch scontrol sinfo squeue scancel; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] ||
    skip "'$tool' not found: install the Debian packages slurm-wlm and munge (scripts/setup.sh lists them)"
done
sbin() { command -v "$1" 2>/dev/null || echo "/usr/sbin/$1"; }

t_start=$(date +%s.%N)
elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_slurm_test.XXXXXX")
chmod 755 "$scratch"  # munged wants its socket's folder searchable by all
pids=()
ctld_up=0
cleanup() {
  local rc=$?
  trap - EXIT
  if [ "$ctld_up" -eq 1 ]; then
    scancel --quiet --full "--user=$(id -un)" 2>/dev/null || true
    for _ in $(seq 1 20); do
      [ -z "$(squeue -h 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  # Daemons in reverse start order: slurmd, slurmctld, munged.
  local i
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do kill "${pids[i]}" 2>/dev/null || true; done
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do
    for _ in $(seq 1 50); do kill -0 "${pids[i]}" 2>/dev/null || break; sleep 0.1; done
    kill -0 "${pids[i]}" 2>/dev/null && kill -9 "${pids[i]}" 2>/dev/null
    wait "${pids[i]}" 2>/dev/null || true
  done
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for f in "$scratch"/*.out "$scratch"/out/slurm/*.log; do
      [ -f "$f" ] && { echo "--- $f (last 20 lines)"; tail -n 20 "$f"; }
    done
  fi
  if [ "${PB_KEEP_SCRATCH:-0}" = 1 ]; then echo "scratch kept: $scratch"; else rm -rf "$scratch"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 143' TERM HUP
trap 'exit 130' INT
# Skips after printing the daemons' logs.
skip_with_logs() {
  for f in "$scratch"/*.out; do [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }; done
  skip "$@"
}

# 1. The unsharded reference run (no scheduler involved).
t0=$(date +%s.%N)
"$PB" run "$experiment" --quick --out "$scratch/unsharded" --progress quiet >/dev/null 2>"$scratch/unsharded.out" ||
  fail "unsharded run failed: $(cat "$scratch/unsharded.out")"
t_unsharded=$(elapsed "$t0")

# 2. munged with a private key and socket.
t0=$(date +%s.%N)
key=$scratch/munge.key
if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$key" 2>"$scratch/mungekey.out" || skip_with_logs "mungekey could not create a key"
else
  dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
fi
chmod 600 "$key"
sock=$scratch/munge.sock
"$(sbin munged)" --foreground --socket="$sock" --key-file="$key" --pid-file="$scratch/munged.pid" \
  --log-file="$scratch/munged.log" --seed-file="$scratch/munged.seed" >"$scratch/munged.out" 2>&1 &
pids+=($!)
munge_ok=0
for _ in $(seq 1 50); do
  if [ -S "$sock" ] && munge -S "$sock" -n 2>/dev/null | unmunge -S "$sock" >/dev/null 2>&1; then munge_ok=1; break; fi
  kill -0 "${pids[0]}" 2>/dev/null || break
  sleep 0.1
done
[ "$munge_ok" -eq 1 ] || skip_with_logs "munged did not start (see its log above)"

# 3. slurmctld and slurmd on two free ports, configured through SLURM_CONF (nothing under /etc).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
port=""
for _ in $(seq 1 30); do
  p=$((20000 + RANDOM % 30000))
  if port_free "$p" && port_free $((p + 1)); then port=$p; break; fi
done
[ -n "$port" ] || skip "no two free adjacent TCP ports found for slurmctld/slurmd"
host=$(hostname -s)
mkdir -p "$scratch/state" "$scratch/spool"
cat >"$scratch/slurm.conf" <<EOF
ClusterName=pbtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
MailProg=/bin/true
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$scratch/slurm.conf
"$(sbin slurmctld)" -D -i >"$scratch/slurmctld.out" 2>&1 &
pids+=($!)
ctld_up=1
"$(sbin slurmd)" -D -N "$host" >"$scratch/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 1 60); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || skip_with_logs "a Slurm daemon exited during start-up"; done
  sleep 0.5
done
[ "$state" = idle ] || skip_with_logs "node $host is not idle after 30 s (state '${state}')"
t_daemons=$(elapsed "$t0")

# 4. The 3-task array and its merge job, through the script users run.
t0=$(date +%s.%N)
cd "$scratch"
merge_id=$(PERCEPTBENCH="$PB" "$root/scripts/slurm_submit.sh" "$experiment" 3 "$scratch/out" --quick 2>"$scratch/submit.out") ||
  fail "slurm_submit.sh failed: $(cat "$scratch/submit.out")"
[[ $merge_id =~ ^[0-9]+$ ]] || fail "slurm_submit.sh printed '$merge_id', not a job id"
merge_state=""
for _ in $(seq 1 360); do
  merge_state=$(scontrol -o show job "$merge_id" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)
  case $merge_state in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE) break ;; esac
  sleep 0.5
done
t_jobs=$(elapsed "$t0")
[ "$merge_state" = COMPLETED ] || fail "merge job $merge_id ended as '${merge_state:-unknown}' after ${t_jobs} s"

# 5. Every array task ran its own shard, and the merge equals the unsharded run.
array_dir=$(find "$scratch/out/shards" -mindepth 1 -maxdepth 1 -type d | head -1)
for i in 0 1 2; do
  [ -f "$array_dir/$id/shard_${i}_of_3/run.json" ] || fail "no shard $i/3 under $array_dir/$id (did the task read SLURM_ARRAY_TASK_ID?)"
done
[ "$(find "$array_dir/$id" -mindepth 1 -maxdepth 1 -type d | wc -l)" -eq 3 ] || fail "expected exactly 3 shard folders in $array_dir/$id"
grep -q '"merged_shards": *3' "$scratch/out/$id/summary.json" || fail "$scratch/out/$id/summary.json does not record 3 merged shards"
expect_same_results "$scratch/out/$id/results.csv" "$scratch/unsharded/$id/results.csv"
[ -f "$scratch/out/$id/report.html" ] || fail "merge wrote no report.html"

echo "PASS: 3-task Slurm array + merge == unsharded run ($(($(wc -l <"$scratch/out/$id/results.csv") - 1)) rows)"
echo "wall times: unsharded run ${t_unsharded} s, daemons up ${t_daemons} s, array+merge ${t_jobs} s, total $(elapsed "$t_start") s"

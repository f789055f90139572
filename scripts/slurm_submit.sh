#!/usr/bin/env bash
# Submits EXPERIMENT as an N-task Slurm job array (one shard per task: `perceptbench run` reads
# SLURM_ARRAY_TASK_ID/COUNT) plus a merge job that runs when every task has succeeded, and prints the
# merge job id on stdout (the array job id goes to stderr).
#
# Usage: scripts/slurm_submit.sh EXPERIMENT N [OUT_DIR] [extra `perceptbench run` flags]
#   EXPERIMENT  an experiment file or id, as `perceptbench run` takes it
#   N           number of array tasks (shards), >= 1
#   OUT_DIR     output root (default reports/out); may be left out when the next argument is a flag
# Layout: shards go to OUT_DIR/shards/<array job id>/<experiment id>/shard_I_of_N/ (one folder per
# submission, so an earlier submission with another N never mixes in), the merged report to
# OUT_DIR/<experiment id>/, the jobs' logs to OUT_DIR/slurm/.
# `--threads T` in the run flags asks Slurm for T CPUs per task. Other sbatch settings (partition,
# account, time limit) come from sbatch's own environment variables, e.g. SBATCH_PARTITION, SBATCH_TIMELIMIT.
# The binary is $PERCEPTBENCH, else ${PB_BUILD_DIR:-build}/experiments/perceptbench.
# If a task fails, Slurm cancels the merge job (--kill-on-invalid-dep) instead of leaving it pending.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 EXPERIMENT N [OUT_DIR] [run flags...]" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
pb=${PERCEPTBENCH:-${PB_BUILD_DIR:-$root/build}/experiments/perceptbench}
experiment=$1
n=$2
shift 2
out=$root/reports/out
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
  out=$1
  shift
fi
if ! [[ $n =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: N must be a positive integer, got '$n'" >&2
  exit 2
fi
if [ ! -x "$pb" ]; then
  echo "$0: $pb: no perceptbench binary (build it, or set PERCEPTBENCH or PB_BUILD_DIR)" >&2
  exit 2
fi
command -v sbatch >/dev/null || { echo "$0: sbatch not found (Debian package slurm-client)" >&2; exit 2; }
pb=$(cd "$(dirname "$pb")" && pwd)/$(basename "$pb")
# A file path is made absolute (the jobs may start elsewhere); an id is passed as it is.
[ -f "$experiment" ] && experiment=$(cd "$(dirname "$experiment")" && pwd)/$(basename "$experiment")
mkdir -p "$out/slurm"
out=$(cd "$out" && pwd)

cpus=1
args=("$@")
for ((i = 0; i < ${#args[@]}; ++i)); do
  case ${args[i]} in
    --threads) cpus=${args[i + 1]:-1} ;;
    --threads=*) cpus=${args[i]#--threads=} ;;
  esac
done

q() { printf '%q' "$1"; }
flags=""
for a in "$@"; do flags+=" $(q "$a")"; done
name=pb-$(basename "${experiment%.yaml}")

# The job scripts go to sbatch on stdin; \$SLURM_ARRAY_JOB_ID is expanded inside the job.
array_id=$(sbatch --parsable --array=0-$((n - 1)) --cpus-per-task="$cpus" --job-name="$name" \
  --output="$out/slurm/%A_%a.log" <<EOF
#!/usr/bin/env bash
set -eu
export LP_NUM_THREADS=\${LP_NUM_THREADS:-0}
exec $(q "$pb") run $(q "$experiment") --out $(q "$out/shards")/\$SLURM_ARRAY_JOB_ID --progress log$flags
EOF
)
array_id=${array_id%%;*}
merge_id=$(sbatch --parsable --dependency=afterok:"$array_id" --kill-on-invalid-dep=yes --job-name="$name-merge" \
  --output="$out/slurm/merge_%j.log" <<EOF
#!/usr/bin/env bash
set -eu
exec $(q "$pb") merge $(q "$out/shards/$array_id") --out $(q "$out")
EOF
)
merge_id=${merge_id%%;*}
echo "submitted array $array_id ($n tasks) and merge $merge_id; logs in $out/slurm" >&2
echo "$merge_id"

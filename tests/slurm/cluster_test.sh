#!/usr/bin/env bash
# The local Slurm harness works: scripts/slurm/cluster.sh starts a one-node cluster, `sbatch
# --wait` runs a 4-task job array on it (each task writes its index and node), and `stop` leaves
# none of the three daemons running. Fails (never skips) where Slurm or root is missing.
# Run: tests/slurm/cluster_test.sh WORKDIR
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:?usage: cluster_test.sh WORKDIR}
rm -rf "$work"
mkdir -p "$work"
cluster="$work/cluster"
stopped=0
cleanup() { [ "$stopped" -eq 1 ] || "$here/scripts/slurm/cluster.sh" stop "$cluster" || true; }
trap cleanup EXIT

"$here/scripts/slurm/cluster.sh" start "$cluster"
. "$cluster/env.sh"

cat > "$work/task.sh" << 'TASK'
#!/usr/bin/env bash
echo "task=$SLURM_ARRAY_TASK_ID of=$SLURM_ARRAY_TASK_COUNT node=$SLURMD_NODENAME" > "out_$SLURM_ARRAY_TASK_ID.txt"
TASK
(cd "$work" && sbatch --wait --array=0-3 --output=log_%a.txt task.sh)
host=$(hostname -s)
for k in 0 1 2 3; do
  line=$(cat "$work/out_$k.txt")
  [ "$line" = "task=$k of=4 node=$host" ] || { echo "FAIL: task $k wrote '$line'"; exit 1; }
done
# The array as the controller sees it: four tasks, each COMPLETED with exit code 0:0.
jobs=$(scontrol show job -o)
done_ok=$(echo "$jobs" | grep -c 'JobState=COMPLETED .*ExitCode=0:0' || true)
[ "$done_ok" -eq 4 ] || { echo "FAIL: $done_ok of 4 tasks COMPLETED with 0:0:"; echo "$jobs"; exit 1; }

"$here/scripts/slurm/cluster.sh" stop "$cluster"
stopped=1
status=$("$here/scripts/slurm/cluster.sh" status "$cluster")
echo "$status"
if echo "$status" | grep -q ': running'; then
  echo "FAIL: a daemon is still running after stop"
  exit 1
fi
echo "cluster test: 4 array tasks ran on $host; daemons stopped"

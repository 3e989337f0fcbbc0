#!/usr/bin/env bash
# Runs an occnav suite as a Slurm job array, one shard per array task, then merges the shards.
#
# Usage:   scripts/slurm-sweep.sh SUITE.yaml SHARDS [OUT_DIR] [extra sbatch options...]
# Example: scripts/slurm-sweep.sh scenarios/suites/paper-table1.yaml 16 sweeps/table1 --partition=short
#
# Each task runs `occnav sweep SUITE --shard I/N --out OUT_DIR` (I = SLURM_ARRAY_TASK_ID, from 0),
# writing OUT_DIR/<suite>.shard-I-of-N.db; a dependent job merges them into OUT_DIR/<suite>.db.
# Sweeps resume, so resubmitting after a failure or a time-out only runs what is missing.
# OCCNAV (default: build/occnav) names the binary; OCCNAV_CPUS (default 4) the cores per task.
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
suite=$1
shards=$2
out=${3:-sweeps/$(basename "$suite" .yaml)}
shift $(( $# >= 3 ? 3 : 2 ))
root="$(cd "$(dirname "$0")/.." && pwd)"
occnav=${OCCNAV:-$root/build/occnav}
cpus=${OCCNAV_CPUS:-4}
case $shards in '' | *[!0-9]*) echo "slurm-sweep: SHARDS must be a positive integer" >&2; exit 2 ;; esac
[ "$shards" -ge 1 ] || { echo "slurm-sweep: SHARDS must be at least 1" >&2; exit 2; }
[ -x "$occnav" ] || { echo "slurm-sweep: $occnav not found (build first, or set OCCNAV)" >&2; exit 2; }
[ -f "$suite" ] || { echo "slurm-sweep: $suite: no such suite" >&2; exit 2; }
mkdir -p "$out/logs"
name=$(basename "$suite" .yaml)

# The array: task I runs shard I of N.
array_id=$(sbatch --parsable --job-name="occnav-$name" --array=0-$((shards - 1)) --cpus-per-task="$cpus" \
  --output="$out/logs/shard-%a.out" "$@" \
  --wrap="'$occnav' sweep '$suite' --shard \${SLURM_ARRAY_TASK_ID}/$shards --out '$out' --jobs $cpus")

# The merge, once every task has ended successfully. The suite's name inside the file names the
# databases; `occnav merge` refuses shards of different suites.
sbatch --parsable --job-name="occnav-$name-merge" --dependency="afterok:$array_id" \
  --output="$out/logs/merge.out" "$@" \
  --wrap="cd '$PWD' && '$occnav' merge --force '$out/merged.db' '$out'/*.shard-*-of-$shards.db" >/dev/null
echo "submitted array job $array_id ($shards shards) and its merge; results: $out/merged.db"

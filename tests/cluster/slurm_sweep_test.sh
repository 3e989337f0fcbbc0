#!/usr/bin/env bash
# A real distributed sweep on a single-node Slurm cluster started here, for this test only:
# munged and slurmctld/slurmd run as root from a temporary folder (their own key, socket, ports,
# state and logs), scripts/slurm-sweep.sh submits SUITE as a job array of SHARDS shards plus the
# dependent merge, and the merged database must hold exactly the episodes of an unsharded sweep of
# the same suite (every row, measured times aside). Everything is stopped and removed on exit.
#
# Usage: slurm_sweep_test.sh OCCNAV DB_ROWS SOURCE_DIR SUITE SHARDS
# Exit 0 pass, 1 fail, 77 skip (Slurm or munge not installed, or not root).
set -euo pipefail
occnav=$1 db_rows=$2 src=$3 suite=$4 shards=$5

for tool in munged munge slurmctld slurmd sbatch squeue sinfo scontrol; do
  if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
    echo "SKIP: $tool not installed (Debian packages slurm-wlm and munge)"; exit 77
  fi
done
[ "$(id -u)" -eq 0 ] || { echo "SKIP: the single-node cluster runs its daemons as root"; exit 77; }
PATH="$PATH:/usr/sbin"

dir=$(mktemp -d /tmp/occnav-slurm.XXXXXX)
chmod 755 "$dir"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
chmod 700 "$dir/munge"
export SLURM_CONF="$dir/slurm.conf"
cleanup() {
  scontrol shutdown >/dev/null 2>&1 || true
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 1
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -f "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null || true
  done
  rm -rf "$dir"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for log in "$dir"/slurmctld.log "$dir"/slurmd.log "$dir"/out/logs/*.out; do
    [ -f "$log" ] && { echo "---- $log"; tail -n 20 "$log"; }
  done
  exit 1
}
# Polls `$@` every second until it succeeds, at most $1 seconds.
wait_for() {
  local limit=$1; shift
  for _ in $(seq "$limit"); do "$@" && return 0; sleep 1; done
  return 1
}

# munge: a fresh key and a private socket.
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$dir/munge/munge.key"
sock="$dir/munge/munge.sock"
munged -f --socket="$sock" --key-file="$dir/munge/munge.key" --log-file="$dir/munge/munged.log" \
  --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed" || fail "munged did not start"
munge -S "$sock" -n | unmunge -S "$sock" >/dev/null || fail "munge credentials do not round-trip"

# Slurm: one node (this machine, loopback only), one partition, ports derived from the PID so that
# two runs on one machine do not collide.
host=$(hostname -s)
port=$((20000 + ($$ % 20000) * 2))
cpus=$(nproc)
cat >"$SLURM_CONF" <<CONF
ClusterName=occnavtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=occnavtest Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
node_idle() { sinfo -h -N -o '%T' 2>/dev/null | grep -q '^idle'; }
wait_for 60 node_idle || fail "the node did not come up idle within 60 s"
echo "cluster up: $(sinfo -h -N -o '%N %T %c CPUs')"

# The sharded sweep through the project's script, one core per task.
cd "$dir"
start=$(date +%s)
OCCNAV="$occnav" OCCNAV_CPUS=1 "$src/scripts/slurm-sweep.sh" "$suite" "$shards" "$dir/out" || fail "submission failed"
queue_empty() { [ -z "$(squeue -h -o '%i' 2>/dev/null)" ]; }
wait_for 600 queue_empty || fail "the jobs did not finish within 600 s"
echo "array of $shards shards and the merge finished in $(( $(date +%s) - start )) s"
for i in $(seq 0 $((shards - 1))); do
  name=$(basename "$suite" .yaml)
  [ -f "$dir/out/$name.shard-$i-of-$shards.db" ] || fail "shard $i wrote no database"
done
[ -f "$dir/out/merged.db" ] || fail "the merge job wrote no merged.db"
grep -q "merged $shards database" "$dir/out/logs/merge.out" || fail "the merge log does not report $shards databases"

# The same suite unsharded, on this machine, and the comparison.
"$occnav" sweep "$suite" --out "$dir/full" --jobs 2 --quiet || fail "the unsharded sweep failed"
full_db=$(ls "$dir"/full/*.db)
"$db_rows" "$dir/out/merged.db" >"$dir/sharded.txt" || fail "cannot read merged.db"
"$db_rows" "$full_db" >"$dir/full.txt" || fail "cannot read $full_db"
rows=$(wc -l <"$dir/full.txt")
[ "$rows" -gt 0 ] || fail "the unsharded sweep holds no episodes"
diff -u "$dir/full.txt" "$dir/sharded.txt" >"$dir/diff.txt" || { head -40 "$dir/diff.txt"; fail "sharded and unsharded databases differ"; }
echo "PASS: $rows episodes, merged Slurm shards equal the unsharded sweep"

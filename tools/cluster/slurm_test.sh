#!/usr/bin/env bash
# A single-node Slurm cluster, started here and torn down after: munged,
# slurmctld and slurmd on this host (private socket, ports and spool in a
# temporary folder), then `sbatch --array=0-3` through slurm-submit.sh over a
# batch table (with one bad row) and over seed 002's sweep, then the merge
# job; every output file must equal, byte for byte, the one-machine run's.
#
# Needs root (the daemons) and Debian's slurm-wlm and munge (installed with
# apt when missing). Where it cannot run it prints `SKIP slurm test: WHY`
# and exits 0, so tools/test.sh calls it everywhere; a difference in the
# outputs, or a job that fails, exits 1. Uses target/release/bevelforge.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
skip() { echo "SKIP slurm test: $*"; exit 0; }

[ "$(id -u)" = 0 ] || skip "not root (munged, slurmctld and slurmd are started as root, as CI runs)"
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null \
    || ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
    command -v apt-get >/dev/null || skip "slurm-wlm and munge are missing and there is no apt-get"
    if ! log=$( (apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y slurm-wlm munge) 2>&1); then
        skip "apt-get cannot install slurm-wlm munge: $(echo "$log" | tail -n 2 | tr '\n' ' ')"
    fi
fi
bin="$repo/target/release/bevelforge"
[ -x "$bin" ] || (cd "$repo" && cargo build --release --locked --bin bevelforge)

work=$(mktemp -d /tmp/bevelforge-slurm.XXXXXX)
cleanup() {
    for daemon in slurmd slurmctld munged; do
        [ -f "$work/$daemon.pid" ] && kill "$(cat "$work/$daemon.pid")" 2>/dev/null || true
    done
    sleep 1
    rm -rf "$work"
}
trap cleanup EXIT
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$work/state" "$work/spool" "$work/log"
head -c 1024 /dev/urandom >"$work/munge.key"
chmod 400 "$work/munge.key"
munged --key-file="$work/munge.key" --socket="$work/munge.sock" --pid-file="$work/munged.pid" \
    --log-file="$work/log/munged.log" --seed-file="$work/munge.seed" --force \
    || skip "munged does not start: $(tail -n 3 "$work/log/munged.log" 2>/dev/null | tr '\n' ' ')"
cat >"$work/slurm.conf" <<CONF
ClusterName=bevelforge-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -i || skip "slurmctld does not start: $(tail -n 3 "$work/log/slurmctld.log" 2>/dev/null | tr '\n' ' ')"
slurmd || skip "slurmd does not start: $(tail -n 3 "$work/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"
for _ in $(seq 60); do
    [ "$(sinfo -h -n "$host" -o %t 2>/dev/null)" = idle ] && break
    sleep 0.5
done
state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
[ "$state" = idle ] || skip "the node is '$state', not idle, after 30 s: $(tail -n 3 "$work/log/slurmd.log" | tr '\n' ' ')"

# The inputs, and the one-machine runs. A run's summary records its --out,
# so each runs into the same path as its cluster run, then moves aside.
cd "$work"
export PATH="$repo/target/release:$PATH"
grep -v '^#' "$repo/templates/batch_example.csv" >table.csv
echo 'bad_module,90,17,35,-2,25,12,standard,12,24,8,25,45,10' >>table.csv
cp "$repo/templates/seed002_sweep.toml" sweep.toml
status=0
bevelforge batch table.csv --out batch >/dev/null 2>&1 || status=$?
[ "$status" = 2 ] || { echo "one-machine batch: exit $status, expected 2 (one bad row)"; exit 1; }
mv batch batch-one
bevelforge sweep sweep.toml --out sweep >/dev/null 2>&1
mv sweep sweep-one

# The cluster runs: two arrays of 4 tasks and their merges.
mkdir -p batch sweep
batch_merge=$("$repo/tools/cluster/slurm-submit.sh" batch table.csv batch 4)
sweep_merge=$("$repo/tools/cluster/slurm-submit.sh" sweep sweep.toml sweep 4)
for _ in $(seq 300); do
    [ -z "$(squeue -h -j "$batch_merge,$sweep_merge" 2>/dev/null)" ] && break
    sleep 0.5
done
[ -z "$(squeue -h -j "$batch_merge,$sweep_merge" 2>/dev/null)" ] \
    || { echo "the merge jobs did not finish in 150 s"; squeue; exit 1; }

failed=0
compare() { # ONE CLUSTER: every file of ONE is in CLUSTER with the same bytes
    if ! diff -r -x 'batch-summary.shard-*' -x 'summary.shard-*' -x 'slurm-*.log' "$1" "$2"; then
        echo "FAIL: $2 differs from the one-machine run $1"
        failed=1
    fi
}
compare batch-one batch
compare sweep-one sweep
shards=$(ls batch/batch-summary.shard-*-of-4.json sweep/*/sweep/summary.shard-*-of-4.json | wc -l)
[ "$shards" = 8 ] || { echo "FAIL: $shards shard summaries, expected 4 + 4"; failed=1; }
if [ "$failed" = 1 ]; then
    tail -n 20 batch/slurm-*.log sweep/slurm-*.log
    exit 1
fi
echo "slurm test: sbatch --array=0-3 over a batch table and a sweep, merged: byte-identical to one machine"

#!/bin/sh
# The controlled benchmark's sweep on a real Slurm: a single-node cluster on this machine (munged,
# slurmctld and slurmd in a private folder, on ports of their own), a small plan submitted through
# its slurm/submit.sh, waited for and merged by the dependent job; its tables must equal a local
# run of the same plan. Usage: MRCOMPARE WORK_DIR. Skipped (MRC-SKIPPED) without Slurm's packages
# or root (the daemons run as root here).
set -eu
mrcompare=$1
work=$2
skip() { echo "MRC-SKIPPED: $*"; exit 0; }
fail() { echo "slurm sweep: $*" >&2; exit 1; }
export PATH="$PATH:/usr/sbin"
for program in munged slurmctld slurmd sbatch squeue sinfo; do
    command -v "$program" > /dev/null || skip "$program is not installed (Debian packages slurm-wlm, munge)"
done
[ "$(id -u)" = 0 ] || skip "the single-node Slurm of this test runs its daemons as root"

rm -rf "$work"
mkdir -p "$work/state" "$work/spool" "$work/log" "$work/munge"
chmod 700 "$work/munge"
head -c 1024 /dev/urandom > "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
# The daemons go with the test, whatever its end: asked to stop, then killed after 10 s.
stop() {
    pids=""
    for file in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
        [ -f "$file" ] && pids="$pids $(cat "$file")"
    done
    [ -n "$pids" ] || return 0
    # shellcheck disable=SC2086
    kill $pids 2> /dev/null || true
    for i in $(seq 1 20); do
        alive=""
        for pid in $pids; do kill -0 "$pid" 2> /dev/null && alive="$alive $pid"; done
        [ -z "$alive" ] && return 0
        sleep 0.5
    done
    # shellcheck disable=SC2086
    kill -9 $alive 2> /dev/null || true
}
trap stop EXIT
munged --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" --pid-file="$work/munge/munged.pid" \
    --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed" -f || fail "munged did not start"
port=$((20000 + $$ % 20000))
cpus=$(nproc)
cat > "$work/slurm.conf" << CONF
ClusterName=mrctest
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=localhost CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start: $(tail -3 "$work/log/slurmctld.log" 2> /dev/null)"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start: $(tail -3 "$work/log/slurmd.log" 2> /dev/null)"
for i in $(seq 1 40); do
    sinfo -h -o %t 2> /dev/null | grep -q idle && break
    sleep 0.5
done
sinfo -h -o %t | grep -q idle || fail "the node did not come up: $(sinfo 2>&1)"

plan="--scenes closet --seeds 1 --methods tls+vgicp --filters on --tau 1,1e-2 --splats 20000 --walk 3"
# shellcheck disable=SC2086
"$mrcompare" bench controlled $plan --plan "$work/plan" --slurm --cells-per-task 2 > "$work/plan.txt" || fail "no plan: $(cat "$work/plan.txt")"
bash "$work/plan/slurm/submit.sh" > "$work/submit.txt" || fail "sbatch failed: $(cat "$work/submit.txt")"
for i in $(seq 1 240); do
    [ -z "$(squeue -h 2> /dev/null)" ] && break
    sleep 1
done
[ -z "$(squeue -h)" ] || fail "the jobs did not finish in 4 minutes: $(squeue)"
[ -f "$work/plan/report/success_table.md" ] || fail "the merge job wrote no report: $(cat "$work/plan/slurm/logs/merge.out" 2> /dev/null)"

# shellcheck disable=SC2086
"$mrcompare" bench controlled $plan --out "$work/local" > /dev/null 2>&1 || fail "the local run failed"
cmp "$work/plan/report/success_table.md" "$work/local/success_table.md" || fail "the cluster's table differs from the local run's"
untimed() { sed 's/,[^,]*$//' "$1"; }  # the last column is the runtime
[ "$(untimed "$work/plan/report/tau_sweep.csv")" = "$(untimed "$work/local/tau_sweep.csv")" ] || fail "the tau sweeps differ"
echo "slurm sweep: $(cat "$work/submit.txt"); the merged tables equal the local run's"

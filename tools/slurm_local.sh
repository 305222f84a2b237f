#!/usr/bin/env bash
# A sharded sweep as a real Slurm job array on a throw-away one-node cluster
# on this machine, then a merge job, checked against the unsharded sweep: the
# Slurm recipe of docs/scaling.md, run for real.
#   tools/slurm_local.sh ADRC SCENARIO [SHARDS] [adrc sweep options...]
# SHARDS defaults to 4. Without sweep options it sweeps the paper case study's
# Gamma_22 over 8 points (for scenarios/paper_case_study.toml).
# ADRC_STUDY=robust runs `adrc robust` instead (its table option is --table;
# without options, 8 samples of diag(1,10) under the pulse, for a scenario
# with [uncertainty] such as scenarios/examples/robust_case_study.toml).
#
# Everything lives in a fresh temp dir: munge key and socket, slurm.conf on
# free TCP ports, state, spool, logs, the tables. munged, slurmctld and slurmd
# run in the foreground as children of this script; the EXIT trap cancels the
# jobs, stops those three PIDs, kills what is left of this cluster (job steps:
# the processes whose environment holds this SLURM_CONF) and removes the dir.
# A watchdog does the same if the script is SIGKILLed. Nothing else is touched.
# Needs root and Debian's slurm-wlm and munge; exits 77 (skipped) without them.
# Prints the daemons' logs on failure; exit 0 ok, 1 failed, 2 usage.
set -euo pipefail

skip() { echo "slurm_local: $*: skipped" >&2; exit 77; }

if [ $# -lt 2 ]; then
  echo "usage: $0 ADRC SCENARIO [SHARDS] [adrc sweep options...]" >&2
  exit 2
fi
adrc=$(realpath "$1") scenario=$(realpath "$2")
shift 2
shards=4
if [ $# -gt 0 ] && [[ $1 =~ ^[0-9]+$ ]]; then shards=$1; shift; fi
[ "$shards" -ge 1 ] || { echo "slurm_local: SHARDS must be >= 1" >&2; exit 2; }
study=${ADRC_STUDY:-sweep}
case $study in
  sweep) table=--json ;;
  robust) table=--table ;;
  *) echo "slurm_local: ADRC_STUDY=$study: expected sweep or robust" >&2; exit 2 ;;
esac
if [ $# -eq 0 ] && [ "$study" = sweep ]; then
  set -- --case 'diag(1,10)' --disturbance pulse --vary 'compensator.Gamma[diag(1,10)].value[1][1]=0..100:8'
elif [ $# -eq 0 ]; then
  set -- --case 'diag(1,10)' --disturbance pulse --samples 8
fi
sweep_opts=("$@")
[ -x "$adrc" ] || { echo "slurm_local: $adrc is not executable" >&2; exit 2; }
[ -f "$scenario" ] || { echo "slurm_local: no scenario $scenario" >&2; exit 2; }

[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs the jobs as root)"
PATH=$PATH:/usr/sbin:/sbin
for tool in munged slurmctld slurmd sbatch sinfo scontrol scancel; do
  command -v "$tool" >/dev/null || skip "$tool not found (Debian: slurm-wlm, munge)"
done
python=/usr/bin/python3  # not a pyenv shim: those take a second to start
[ -x "$python" ] || python=$(command -v python3) || skip "python3 not found"

# Stray SLURM_*/SBATCH_* variables (e.g. when run inside a real Slurm job)
# would steer sbatch to other options or another cluster.
while read -r v; do unset "$v"; done < <(env | sed -n 's/^\(S\(LURM\|BATCH\)_[A-Za-z0-9_]*\)=.*/\1/p')

now_ms() { echo $(($(date +%s%N) / 1000000)); }
elapsed() { local ms=$(($(now_ms) - $1)); printf '%d.%d' $((ms / 1000)) $((ms % 1000 / 100)); }  # s since $1
start=$(now_ms)

tmp=$(mktemp -d /tmp/adrc-slurm.XXXXXX)
chmod 755 "$tmp"  # munged wants its socket's directories searchable by all
pids=()  # the daemons started here, and only those, are stopped at exit
jobs_submitted=()
ours() { tr '\0' ' ' 2>/dev/null <"/proc/$1/cmdline" | grep -qF "$tmp/"; }  # its arguments name $tmp
strays() {  # the processes (but this shell) that carry this cluster's SLURM_CONF
  local f p
  # shellcheck disable=SC2013  # /proc paths have no blanks
  for f in $(grep -lzxF "SLURM_CONF=$tmp/slurm.conf" /proc/[0-9]*/environ 2>/dev/null); do
    p=${f#/proc/} p=${p%/environ}
    [ "$p" = $$ ] || [ "$p" = "$BASHPID" ] || echo "$p"
  done
  return 0
}
stop() {  # stop PID...: SIGTERM; SIGKILL what is left after 5 s
  local p left
  for p in "$@"; do ours "$p" && kill "$p" 2>/dev/null; done
  for _ in $(seq 50); do
    left=""
    for p in "$@"; do ours "$p" && left+=" $p"; done
    [ -z "$left" ] && break
    sleep 0.1
  done
  for p in $left; do kill -KILL "$p" 2>/dev/null; done
  return 0
}
steps() {  # the slurmstepd processes among the strays
  local p c
  for p in $(strays); do read -r c 2>/dev/null <"/proc/$p/comm" && [ "$c" = slurmstepd ] && echo "$p"; done
  return 0
}
finish() {  # the daemons, then whatever of the cluster is left (slurmstepd ignores SIGTERM)
  stop "$@"
  local p
  for p in $(strays); do kill -KILL "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
# If this script is killed outright (SIGKILL: no EXIT trap), a watchdog stops
# the daemons listed in $tmp/pids and removes $tmp.
(
  while kill -0 $$ 2>/dev/null; do sleep 1; done
  left=()
  [ -f "$tmp/pids" ] && mapfile -t left <"$tmp/pids"
  finish "${left[@]}"
) </dev/null >/dev/null 2>&1 &
watchdog=$!
started() { pids+=("$1"); echo "$1" >>"$tmp/pids"; }
alive() {  # fails naming the first daemon that has exited
  local p
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null || { echo "pid $p"; return 1; }; done
}
cleanup() {
  local rc=$?
  set +e
  kill "$watchdog" 2>/dev/null
  wait "$watchdog" 2>/dev/null
  if [ ${#jobs_submitted[@]} -gt 0 ]; then  # cancelled, and give the steps 5 s to end
    scancel "${jobs_submitted[@]}" >/dev/null 2>&1
    local until=$(($(now_ms) + 5000))
    while [ -n "$(steps)" ] && [ "$(now_ms)" -lt "$until" ]; do sleep 0.1; done
  fi
  finish "${pids[@]}"
  wait "${pids[@]}" 2>/dev/null
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

logs() {
  local f
  for f in munged.log slurmctld.log slurmd.log; do
    [ -f "$tmp/$f" ] && { echo "--- tail of $f" >&2; tail -n 25 "$tmp/$f" >&2; }
  done
  for f in "$tmp"/work/*.out; do
    [ -s "$f" ] && { echo "--- ${f##*/}" >&2; tail -n 10 "$f" >&2; }
  done
  return 0
}
die() { echo "slurm_local: FAILED: $*" >&2; logs; exit 1; }

# The reference: the unsharded sweep, outside Slurm.
mkdir -p "$tmp/work"
cd "$tmp/work"
"$adrc" "$study" "$scenario" "${sweep_opts[@]}" -q "$table" whole.json >whole.out 2>&1 ||
  die "the unsharded sweep failed"

# munge: a fresh key, its own socket, seed, log and pid file.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 755 "$tmp/munge"
if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$tmp/munge/munge.key" --bits=1024
else
  dd if=/dev/urandom of="$tmp/munge/munge.key" bs=128 count=1 status=none
fi
chmod 600 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --foreground --socket="$socket" --key-file="$tmp/munge/munge.key" --log-file="$tmp/munged.log" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" </dev/null >"$tmp/munged.out" 2>&1 &
started $!

# Two TCP ports free now (bound together, so they differ).
read -r ctld_port slurmd_port < <("$python" -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')

host=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/^MemTotal:/ { m = int($2 / 1024 / 2); print (m < 1024 ? m : 1024) }' /proc/meminfo)
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
# A one-node cluster for tools/slurm_local.sh; everything in $tmp.
ClusterName=adrclocal
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$tmp/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
DependencyParameters=kill_invalid_depend
ReturnToService=2
MinJobAge=300
KillWait=5
InactiveLimit=0
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
: >"$tmp/plugstack.conf"

for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || die "munged did not start"

# In the foreground (-D), as children of this script: their PIDs are known at
# once, and a kill of this script's process tree reaches them.
slurmctld -D -f "$SLURM_CONF" </dev/null >"$tmp/slurmctld.out" 2>&1 &
started $!
slurmd -D -f "$SLURM_CONF" -N "$host" </dev/null >"$tmp/slurmd.out" 2>&1 &
started $!

state=""
deadline=$(($(now_ms) + 30000))
while [ "$(now_ms)" -lt "$deadline" ]; do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  gone=$(alive) || die "a daemon exited ($gone)"
  sleep 0.1
done
[ "$state" = idle ] || die "the node is not idle after 30 s (sinfo: '${state}')"
up=$(elapsed "$start")

# The job array: task K runs shard K/N; then the merge job, after all of them.
{
  echo '#!/bin/bash'
  printf 'exec %q %q %q' "$adrc" "$study" "$scenario"
  printf ' %q' "${sweep_opts[@]}"
  # shellcheck disable=SC2016  # expanded by the job, not here
  printf ' -j 1 -q --shard "${SLURM_ARRAY_TASK_ID}/%d" %s "shard_${SLURM_ARRAY_TASK_ID}.json"\n' "$shards" "$table"
} >shard.sbatch
t0=$(now_ms)
array=$(sbatch --parsable --job-name=adrc-shard --array="0-$((shards - 1))" --cpus-per-task=1 \
  --chdir="$tmp/work" --output="$tmp/work/shard_%a.out" shard.sbatch) || die "sbatch (array) failed"
array=${array%%;*}
jobs_submitted+=("$array")
merge=$(sbatch --parsable --job-name=adrc-merge --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --chdir="$tmp/work" --output="$tmp/work/merge.out" \
  --wrap "exec $(printf %q "$adrc") merge shard_*.json --json merged.json") || die "sbatch (merge) failed"
merge=${merge%%;*}
jobs_submitted+=("$merge")

job_field() {  # job_field JOBID FIELD: FIELD of every record of the job, one a line
  scontrol -o show job "$1" 2>/dev/null | tr ' ' '\n' | sed -n "s/^$2=//p"
}
merge_state=""
deadline=$(($(now_ms) + 240000))  # within CTest's TIMEOUT of 300 s
while :; do
  merge_state=$(job_field "$merge" JobState)
  case $merge_state in
    PENDING | CONFIGURING | RUNNING | COMPLETING | "") ;;
    *) break ;;
  esac
  gone=$(alive) || die "a daemon exited ($gone)"
  [ "$(now_ms)" -lt "$deadline" ] || die "the merge job is still ${merge_state:-unknown} after 240 s"
  sleep 0.5
done
jobs_time=$(elapsed "$t0")

# Every task and the merge job must have completed with exit 0.
tasks=$(scontrol -o show job "$array" 2>/dev/null | grep -c 'ArrayTaskId=' || true)
[ "$tasks" -eq "$shards" ] || die "the array has $tasks task records, expected $shards"
bad=$(scontrol -o show job "$array" 2>/dev/null | tr ' ' '\n' |
  awk -F= '$1 == "ArrayTaskId" { t = $2 } $1 == "JobState" { s = $2 } $1 == "ExitCode" { if (s != "COMPLETED" || $2 != "0:0") print "task " t ": " s " " $2 }' || true)
[ -z "$bad" ] || die "array tasks failed: $bad"
merge_exit=$(job_field "$merge" ExitCode)
if [ "$merge_state" != COMPLETED ] || [ "$merge_exit" != 0:0 ]; then
  die "the merge job ended $merge_state (exit $merge_exit)"
fi
for ((k = 0; k < shards; k++)); do [ -f "shard_$k.json" ] || die "no shard_$k.json"; done
jobs_submitted=()

cmp merged.json whole.json || die "merged.json differs from the unsharded whole.json"
points=$(sed -n 's/^\([^:]*: [0-9]* points\).*/\1/p' whole.out | head -n 1)
echo "slurm_local: ${points:-sweep}, $shards array tasks + 1 merge job (afterok) on node $host"
echo "slurm_local: merged.json == unsharded whole.json, byte for byte: ok"
echo "slurm_local: cluster up ${up} s, jobs ${jobs_time} s, total $(elapsed "$start") s"

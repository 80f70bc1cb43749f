#!/usr/bin/env bash
# The cluster path under a real scheduler: starts a single-node Slurm on
# localhost (Debian's slurm-wlm and munge), configured entirely in a fresh
# temporary folder (its own slurm.conf, munge key and socket, state, spool and
# log dirs, free ports), submits scripts/slurm/submit.sh over a small
# synthetic dataset (3 shards and the dependent merge), waits for both jobs
# and checks that the merged results.csv and summary.csv equal one unsharded
# run's (timings aside). The daemons are stopped and the folder removed on
# every exit. Exits 77 (ctest's SKIP_RETURN_CODE) when the daemons are not
# installed or it does not run as root. TB_SLURM_KEEP=1 keeps the folder
# (logs, outputs) for a look; the next run removes it.
#   tests/cluster/slurm_test.sh TRAITBENCH_BINARY SOURCE_DIR
set -euo pipefail
bin=$(realpath "${1:?usage: slurm_test.sh TRAITBENCH_BINARY SOURCE_DIR}")
src=$(cd "${2:?usage: slurm_test.sh TRAITBENCH_BINARY SOURCE_DIR}" && pwd)
export PATH="$PATH:/usr/sbin:/sbin"
skip() { echo "SKIP: $*"; exit 77; }

missing=()
for c in munged slurmctld slurmd sbatch scontrol sinfo squeue scancel; do
  command -v "$c" >/dev/null || missing+=("$c")
done
[ ${#missing[@]} -eq 0 ] ||
  skip "${missing[*]} not installed (apt-get install --no-install-recommends slurm-wlm munge; scripts/setup.sh --test does)"
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root (SlurmUser=root here); run the test as root"

# A folder's processes: those started with TB_SLURM_TEST_DIR=<folder> in
# their environment (the daemons, and the jobs: sbatch exports the
# submitter's environment) or with a file open in it (slurmstepd, which
# slurmd starts with a clean environment, holds the slurmd log and the job's
# output). Finding them needs no pid file. Only the daemons and submit.sh get
# the variable, not this script's own helpers.
marked_pids() { # folder
  local p self=$BASHPID
  {
    for p in /proc/[0-9]*; do
      grep -qzxF "TB_SLURM_TEST_DIR=$1" "$p/environ" 2>/dev/null && echo "${p#/proc/}"
    done
    find /proc/[0-9]*/fd -maxdepth 1 -lname "$1/*" -printf '%h\n' 2>/dev/null |
      sed 's|^/proc/\([0-9]*\)/fd$|\1|'
  } | sort -un | grep -vxE "$$|$self" || true
}
stop_all() { # folder [live]: cancel the jobs (live: our own cluster), stop
  local dir=$1 f pid i   # the daemons (SIGTERM, up to 10 s each), kill what is left
  if [ -n "${2:-}" ] && [ -n "$(timeout 10 squeue -h 2>/dev/null)" ]; then
    timeout 10 scancel --quiet --user=root || true
    for ((i = 0; i < 50; i++)); do [ -n "$(timeout 10 squeue -h 2>/dev/null)" ] || break; sleep 0.2; done
  fi
  for f in slurmd slurmctld munged; do
    pid=$(cat "$dir/run/$f.pid" 2>/dev/null) || continue
    # Only our own daemon: a stale pid may belong to someone else by now.
    grep -qzxF "TB_SLURM_TEST_DIR=$dir" "/proc/$pid/environ" 2>/dev/null || continue
    kill -TERM "$pid" 2>/dev/null || continue
    for ((i = 0; i < 100; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  for pid in $(marked_pids "$dir"); do kill -KILL "$pid" 2>/dev/null || true; done
}

# Leftovers of a run that was killed before its trap ran (ctest's timeout
# kills with SIGKILL): stop their processes, remove their folders. A folder
# whose owner still runs belongs to a concurrent run and is left alone.
base=${TMPDIR:-/tmp}
[ ${#base} -le 40 ] || base=/tmp   # unix socket paths are limited to 107 bytes
for old in "$base"/traitbench-slurm.*; do
  [ -d "$old" ] || continue
  owner=$(cat "$old/owner" 2>/dev/null || echo 0)
  if [ "$owner" -gt 0 ] 2>/dev/null && grep -qa slurm_test "/proc/$owner/cmdline" 2>/dev/null; then
    continue
  fi
  # No owner yet: maybe a concurrent run between its mktemp and its echo.
  [ -f "$old/owner" ] || [ -z "$(find "$old" -maxdepth 0 -mmin -1)" ] || continue
  echo "removing the leftovers of an earlier run: $old"
  stop_all "$old"
  rm -rf "$old"
done

tmp=$(mktemp -d "$base/traitbench-slurm.XXXXXX")
echo $$ > "$tmp/owner"
mark=(env "TB_SLURM_TEST_DIR=$tmp")
ok=0
cleanup() {
  if [ "$ok" -ne 1 ] && [ -d "$tmp/log" ]; then
    for f in "$tmp"/out/logs/* "$tmp"/log/slurmctld.log "$tmp"/log/slurmd.log "$tmp"/log/munged.log; do
      [ -f "$f" ] || continue
      echo "---- $f (last 30 lines)"
      tail -n 30 "$f"
    done
  fi
  stop_all "$tmp" live
  if [ -n "${TB_SLURM_KEEP:-}" ]; then echo "kept $tmp (TB_SLURM_KEEP)"; rm -f "$tmp/owner"; else rm -rf "$tmp"; fi
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
fail() { echo "FAIL: $*" >&2; exit 1; }

# Two free TCP ports below the ephemeral range, not listened on (v4 or v6).
used=" "
for f in /proc/net/tcp /proc/net/tcp6; do
  [ -r "$f" ] || continue
  while read -r _ addr _ st _; do
    if [ "$st" = 0A ]; then used+="$((16#${addr##*:})) "; fi
  done < <(tail -n +2 "$f")
done
ports=()
while [ ${#ports[@]} -lt 2 ]; do
  p=$((20000 + RANDOM % 12000))
  [[ "$used" == *" $p "* || " ${ports[*]:-} " == *" $p "* ]] || ports+=("$p")
done

# munged wants the socket's folders searchable by all and writable by
# root only, the key's folder private.
chmod 0755 "$tmp"
mkdir -p "$tmp"/{etc,run,log,state,spool,tmpfs,munge}
chmod 0700 "$tmp/munge"

# munge: its own key, socket, pid, seed and log file (a munged already running
# system-wide, on /run/munge, is neither used nor disturbed).
sock=$tmp/run/munge.socket
head -c 1024 /dev/urandom > "$tmp/munge/munge.key"
chmod 0400 "$tmp/munge/munge.key"
"${mark[@]}" munged --socket="$sock" --key-file="$tmp/munge/munge.key" --pid-file="$tmp/run/munged.pid" \
  --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/log/munged.log" ||
  fail "munged did not start"
if command -v munge >/dev/null && command -v unmunge >/dev/null; then
  munge -n -S "$sock" | unmunge -S "$sock" >/dev/null || fail "munge credentials do not round-trip"
fi

host=$(hostname -s)
export SLURM_CONF=$tmp/etc/slurm.conf
cat > "$SLURM_CONF" <<EOF
# A throw-away single-node cluster (Slurm 22.05 keys, man slurm.conf).
ClusterName=traitbench$$
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
TmpFS=$tmp/tmpfs
MailProg=/bin/true   # no mail here (the default, /bin/mail, is not installed)
# No cgroups in a container (and no need for them here): processes are
# tracked through their parent pids, tasks are not confined, no accounting.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
# The node is what this file says (a container's CPU and memory view may
# not match the host's); a node that was down comes back when it registers.
SlurmdParameters=config_overrides
ReturnToService=2
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin   # plain FIFO: nothing to backfill
NodeName=tb1 NodeAddr=127.0.0.1 NodeHostname=$host CPUs=2 State=UNKNOWN
PartitionName=tb Nodes=tb1 Default=YES MaxTime=10 State=UP
EOF

"${mark[@]}" slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
"${mark[@]}" slurmd -f "$SLURM_CONF" -N tb1 || fail "slurmd did not start"

state=""
for ((i = 0; i < 120; i++)); do
  state=$(sinfo -h -n tb1 -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "node tb1 not idle after 60 s (state: '${state:-no answer}')"
echo "slurm up: controller on port ${ports[0]}, slurmd on ${ports[1]}, node idle after $((i / 2)) s"

# The data, the reference (one unsharded run) and the sharded run on Slurm.
"$bin" synth --preset eggplant-kinect --count 6 --seed 1 --out "$tmp/ds" > "$tmp/log/synth.log" 2>&1 ||
  { cat "$tmp/log/synth.log"; fail "synth failed"; }
"$bin" run --dataset "$tmp/ds" --methods 'lw.*' --out "$tmp/ref" > "$tmp/log/ref.log" 2>&1 ||
  { cat "$tmp/log/ref.log"; fail "the unsharded run failed"; }
read -r array merge < <("${mark[@]}" "$src/scripts/slurm/submit.sh" --bin "$bin" --dataset "$tmp/ds" \
  --methods 'lw.*' --shards 3 --out "$tmp/out")
[[ "$array" =~ ^[0-9]+$ && "$merge" =~ ^[0-9]+$ ]] || fail "submit.sh printed no job ids"

states() { scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort | uniq -c | xargs; }
for ((i = 0; i < 360; i++)); do
  s="$(states "$array") / $(states "$merge")"
  [[ "$s" =~ PENDING|RUNNING|CONFIGURING|COMPLETING|REQUEUE|RESIZING|SUSPENDED ]] || break
  sleep 0.5
done
echo "jobs after $((i / 2)) s: array $array: $(states "$array"); merge $merge: $(states "$merge")"
[ "$(states "$array")" = "3 COMPLETED" ] || fail "the 3 shard tasks did not all complete"
[ "$(states "$merge")" = "1 COMPLETED" ] || fail "the merge job did not complete"
for t in 0 1 2; do
  [ -f "$tmp/out/shards/$t/results.csv" ] || fail "shard $t wrote no results.csv"
  grep -q "shard $t/3" "$tmp/out/logs/shard-$t.out" || fail "task $t did not run shard $t/3"
done

# CSV rows without the columns that differ between runs by nature: timings,
# and the free-text details column when it comes last.
strip() { # file column...
  perl -e '
    my ($file, @drop) = @ARGV; my %drop = map { $_ => 1 } @drop;
    open my $in, "<", $file or die "$file: $!\n";
    my @keep;
    while (my $line = <$in>) {
      chomp $line;
      my @f;
      push @f, $1 while $line =~ /\G(?:^|,)("(?:[^"]|"")*"|[^,]*)/g;
      if ($. == 1) {
        @keep = grep { !$drop{$f[$_]} } 0 .. $#f;
        pop @keep if @keep && $f[$keep[-1]] eq "details";
      }
      print join(",", @f[@keep]), "\n";
    }' "$@"
}
for f in results.csv:seconds summary.csv:median_seconds; do
  name=${f%%:*}
  [ -f "$tmp/out/final/$name" ] || fail "the merge wrote no $name"
  diff -u <(strip "$tmp/ref/$name" "${f#*:}") <(strip "$tmp/out/final/$name" "${f#*:}") ||
    fail "merged $name differs from the unsharded run's (- unsharded, + merged)"
  echo "merged $name = unsharded $name ($(($(wc -l < "$tmp/ref/$name") - 1)) rows, ${f#*:} aside)"
done
ok=1
echo "PASS"

# A one-node Slurm cluster of its own, on loopback, in a temporary folder: its own munged (its own
# key and socket), its own slurm.conf (through SLURM_CONF), state, spool, logs and ports.
# Sourced by the farm tests:
#   source cluster.sh
#   trap cluster_stop EXIT; cluster_start || exit 1
# Every daemon is stopped by the PID recorded when it started, also when a test fails or is
# interrupted (the EXIT trap; INT and TERM end the script through it). Needs root (slurmd runs
# jobs as their users; munged runs as the munge user) and Debian's slurmctld, slurmd,
# slurm-client and munge packages (./setup.sh installs them).

CLUSTER_DIR=""
CLUSTER_NODE=""
CLUSTER_MUNGED_PID=""
CLUSTER_SLURMCTLD_PID=""
CLUSTER_SLURMD_PID=""

cluster_fail() {
  echo "cluster: cannot start a test cluster: $*" >&2
  return 1
}

# A TCP port on loopback that nothing listens on (checked by connecting to it).
cluster_free_port() {
  local port
  for _ in $(seq 50); do
    port=$((20000 + RANDOM % 40000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return 0
    fi
  done
  return 1
}

cluster_check_prerequisites() {
  [ "$(id -u)" -eq 0 ] || cluster_fail "the tests must run as root (slurmd starts jobs as their users)" || return 1
  local tool
  for tool in munged munge slurmctld slurmd sbatch squeue scontrol scancel; do
    command -v "$tool" >/dev/null ||
      cluster_fail "$tool is missing: install slurmctld slurmd slurm-client munge (./setup.sh test does)" ||
      return 1
  done
  id munge >/dev/null 2>&1 || cluster_fail "there is no munge user: reinstall the munge package" || return 1
}

cluster_write_conf() {
  local cpus memory ctld_port slurmd_port
  cpus=$(nproc)
  memory=$(awk '/MemTotal/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  ctld_port=$(cluster_free_port) || return 1
  slurmd_port=$(cluster_free_port) || return 1
  cat >"$CLUSTER_DIR/slurm.conf" <<CONF
ClusterName=crackfxtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$CLUSTER_DIR/munge/socket,cred_expire=5
StateSaveLocation=$CLUSTER_DIR/state
SlurmdSpoolDir=$CLUSTER_DIR/spool
SlurmctldPidFile=$CLUSTER_DIR/slurmctld.pid
SlurmdPidFile=$CLUSTER_DIR/slurmd.pid
SlurmctldLogFile=$CLUSTER_DIR/log/slurmctld.log
SlurmdLogFile=$CLUSTER_DIR/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MailProg=/bin/true
ReturnToService=2
MinJobAge=300
KillWait=5
NodeName=$CLUSTER_NODE NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$CLUSTER_NODE Default=YES MaxTime=INFINITE State=UP
CONF
}

cluster_start_munged() {
  local dir=$CLUSTER_DIR/munge
  install -d -o munge -g munge -m 755 "$dir" || return 1
  head -c 1024 /dev/urandom >"$dir/key" && chown munge:munge "$dir/key" && chmod 400 "$dir/key" ||
    return 1
  runuser -u munge -- munged --socket="$dir/socket" --key-file="$dir/key" --pid-file="$dir/pid" \
    --log-file="$dir/log" --seed-file="$dir/seed" ||
    cluster_fail "munged did not start: $(tail -1 "$dir/log" 2>/dev/null)" || return 1
  CLUSTER_MUNGED_PID=$(cat "$dir/pid")
  munge -n -S "$dir/socket" | unmunge -S "$dir/socket" >/dev/null ||
    cluster_fail "munged does not answer (munge -n | unmunge)"
}

# Waits up to $1 seconds for `$2...` to succeed.
cluster_wait_for() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $deadline ] || return 1
    sleep 0.2
  done
}

cluster_node_idle() {
  sinfo -h -n "$CLUSTER_NODE" -o %T | grep -qx idle
}

cluster_start() {
  cluster_check_prerequisites || return 1
  CLUSTER_DIR=$(mktemp -d /tmp/crackfx-slurm.XXXXXX) || return 1
  chmod 755 "$CLUSTER_DIR"
  mkdir -p "$CLUSTER_DIR"/{state,spool,log}
  CLUSTER_NODE=node$$
  cluster_write_conf || cluster_fail "no free port on 127.0.0.1" || return 1
  export SLURM_CONF=$CLUSTER_DIR/slurm.conf
  cluster_start_munged || return 1
  slurmctld -D -i -f "$SLURM_CONF" >>"$CLUSTER_DIR/log/slurmctld.out" 2>&1 &
  CLUSTER_SLURMCTLD_PID=$!
  slurmd -D -N "$CLUSTER_NODE" -f "$SLURM_CONF" >>"$CLUSTER_DIR/log/slurmd.out" 2>&1 &
  CLUSTER_SLURMD_PID=$!
  cluster_wait_for 30 cluster_node_idle ||
    cluster_fail "node $CLUSTER_NODE is not idle after 30 s; logs in $CLUSTER_DIR/log: $(tail -3 "$CLUSTER_DIR/log/slurmctld.log" 2>/dev/null)" ||
    return 1
}

cluster_no_jobs() {
  [ -z "$(squeue -h -o %i 2>/dev/null)" ]
}

cluster_alive() {
  [ -n "$1" ] && kill -0 "$1" 2>/dev/null
}

# Stops what cluster_start started, in the order that lets each stop: every job cancelled and
# gone from squeue, then slurmd, slurmctld and munged, each by its PID.
cluster_stop() {
  local status=$?
  if cluster_alive "$CLUSTER_SLURMCTLD_PID"; then
    scancel --quiet --user=root 2>/dev/null
    cluster_wait_for 20 cluster_no_jobs
  fi
  local pid
  for pid in "$CLUSTER_SLURMD_PID" "$CLUSTER_SLURMCTLD_PID" "$CLUSTER_MUNGED_PID"; do
    cluster_alive "$pid" || continue
    kill -TERM "$pid" 2>/dev/null
    cluster_wait_for 10 bash -c "! kill -0 $pid" || kill -KILL "$pid" 2>/dev/null
  done
  CLUSTER_SLURMD_PID="" CLUSTER_SLURMCTLD_PID="" CLUSTER_MUNGED_PID=""
  if [ -n "$CLUSTER_DIR" ] && [ -z "${KEEP_CLUSTER_DIR:-}" ]; then rm -rf "$CLUSTER_DIR"; fi
  return $status
}

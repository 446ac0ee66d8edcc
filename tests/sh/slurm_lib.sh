# A real single-node Slurm cluster in a scratch folder, for the tests that
# submit to one (sourced, not run). Debian's slurm-wlm and munge without
# systemd: munged in the foreground as the munge user, slurmctld -D and
# slurmd -D with proctrack/linuxproc and task/none, no accounting; every
# daemon on its own socket, ports and spool under $1, stopped by PID.
#   slurm_start DIR   starts the three daemons, waits (bounded) until the
#                     node is idle; exports SLURM_CONF for sbatch, squeue
#   slurm_stop        stops them by PID (the EXIT trap calls it)
# Needs root (slurmd runs jobs as the submitting user).
slurm_pids=""

slurm_start() {
  sd=$1
  mkdir -p "$sd/munge" "$sd/ctld" "$sd/spool" "$sd/log"
  # munged refuses a key or socket folder that others can write
  chmod 700 "$sd/munge"
  dd if=/dev/urandom of="$sd/munge/munge.key" bs=1024 count=1 2>/dev/null
  chmod 400 "$sd/munge/munge.key"
  chown -R munge: "$sd/munge"
  runuser -u munge -- munged -F --force --socket="$sd/munge/socket" \
    --key-file="$sd/munge/munge.key" --pid-file="$sd/munge/pid" \
    --log-file="$sd/munge/log" --seed-file="$sd/munge/seed" >"$sd/log/munged.out" 2>&1 &
  slurm_pids="$!"
  # two free-looking ports from the PID, so that two tests do not collide
  port=$((20000 + ($$ % 2000) * 2))
  # The node claims 8 CPUs (config_overrides: slurmd takes the file's word
  # over the hardware's), so that a test's small array starts in one
  # scheduling pass: on 2 CPUs the second half of an array waited for the
  # next pass, 3 s later. The tasks then share the machine's real cores.
  cpus=8
  cat >"$sd/slurm.conf" <<CONF
ClusterName=skogtest
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$sd/munge/socket
CredType=cred/munge
StateSaveLocation=$sd/ctld
SlurmdSpoolDir=$sd/spool
SlurmctldPidFile=$sd/ctld/slurmctld.pid
SlurmdPidFile=$sd/spool/slurmd.pid
SlurmctldLogFile=$sd/log/slurmctld.log
SlurmdLogFile=$sd/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SlurmdParameters=config_overrides
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=300
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$sd/slurm.conf"
  i=0
  while [ ! -S "$sd/munge/socket" ]; do
    i=$((i + 1)); [ $i -le 100 ] || { cat "$sd/log/munged.out" "$sd/munge/log" 2>/dev/null; return 1; }
    sleep 0.1
  done
  slurmctld -D -i -f "$SLURM_CONF" >"$sd/log/slurmctld.out" 2>&1 &
  slurm_pids="$slurm_pids $!"
  slurmd -D -N localhost -f "$SLURM_CONF" >"$sd/log/slurmd.out" 2>&1 &
  slurm_pids="$slurm_pids $!"
  i=0
  until sinfo -h -N -o '%T' 2>/dev/null | grep -q '^idle'; do
    i=$((i + 1))
    [ $i -le 300 ] || { tail -n 20 "$sd/log/"*; return 1; }
    sleep 0.1
  done
}

slurm_stop() {
  for p in $slurm_pids; do kill "$p" 2>/dev/null || true; done
  for p in $slurm_pids; do
    i=0
    while kill -0 "$p" 2>/dev/null && [ $i -lt 100 ]; do i=$((i + 1)); sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  slurm_pids=""
}

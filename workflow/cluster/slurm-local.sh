#!/usr/bin/env bash
# A real single-node SLURM cluster on this machine, from Debian's packages (needs root):
#
#   workflow/cluster/slurm-local.sh start    # install slurm-wlm + munge if missing, configure, start
#   workflow/cluster/slurm-local.sh status   # sinfo
#   workflow/cluster/slurm-local.sh stop     # stop the daemons it started (by their PIDs)
#
# One partition "main" with this node's CPUs and memory (slurmd -C). No accounting database:
# completed jobs go to a job-completion log, which `sacct --completion` reads. State, logs and
# PID files live in $SLURM_LOCAL_DIR (default /tmp/speechmorph-slurm); /etc/slurm/slurm.conf is
# written only if absent or written by this script before, and removed again by stop.
set -euo pipefail

DIR=${SLURM_LOCAL_DIR:-/tmp/speechmorph-slurm}
CONF=/etc/slurm/slurm.conf
MARK="# written by speechmorph workflow/cluster/slurm-local.sh"

die() { echo "slurm-local: $*" >&2; exit 1; }

install() {
    command -v slurmctld >/dev/null && command -v munged >/dev/null && return
    [ "$(id -u)" = 0 ] || die "slurm-wlm and munge are not installed, and installing them needs root"
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null; } ||
        die "apt-get could not install slurm-wlm and munge"
}

configure() {
    [ -f "$CONF" ] && ! grep -qF "$MARK" "$CONF" && die "$CONF exists and is not ours; not touching it"
    mkdir -p "$DIR/spool/ctld" "$DIR/spool/d" "$DIR/log" /etc/slurm
    local node memory cpus
    node=$(hostname)
    cpus=$(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p')           # not nproc: it obeys OMP_NUM_THREADS
    memory=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
    cat > "$CONF" <<EOF
$MARK
ClusterName=speechmorph
SlurmctldHost=$node
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/log/jobcomp.txt
StateSaveLocation=$DIR/spool/ctld
SlurmdSpoolDir=$DIR/spool/d
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
ReturnToService=2
MinJobAge=600
NodeName=$node CPUs=$cpus RealMemory=$((memory * 9 / 10)) State=UNKNOWN
PartitionName=main Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
    pgrep -x munged >/dev/null && return
    [ -f /etc/munge/munge.key ] || { mungekey --create 2>/dev/null || create-munge-key -f; chown munge: /etc/munge/munge.key; }
    mkdir -p /run/munge && chown munge: /run/munge
    su -s /bin/sh munge -c /usr/sbin/munged
    touch "$DIR/munged.ours"
}

start() {
    install
    configure
    start_munge
    pgrep -x slurmctld >/dev/null || slurmctld
    pgrep -x slurmd >/dev/null || slurmd
    for _ in $(seq 60); do
        sinfo -h -o %T 2>/dev/null | grep -qx idle && { sinfo; return; }
        sleep 1
    done
    die "the node did not come up idle in 60 s; see $DIR/log/"
}

stop() {
    for daemon in slurmd slurmctld; do
        [ -f "$DIR/$daemon.pid" ] && kill "$(cat "$DIR/$daemon.pid")" 2>/dev/null || true
    done
    if [ -f "$DIR/munged.ours" ]; then
        kill "$(cat /run/munge/munged.pid)" 2>/dev/null || true
        rm -f "$DIR/munged.ours"
    fi
    for _ in $(seq 30); do
        if ! pgrep -x slurmctld >/dev/null && ! pgrep -x slurmd >/dev/null; then
            # with a slurm.conf naming a controller that is down, every scontrol waits 10 s, and so
            # does every Snakemake start (the SLURM plugin asks scontrol when it loads)
            [ -f "$CONF" ] && grep -qF "$MARK" "$CONF" && rm -f "$CONF"
            return 0
        fi
        sleep 1
    done
    die "slurmctld or slurmd still running after 30 s"
}

case "${1:-}" in
    start) start ;;
    stop) stop ;;
    status) sinfo ;;
    *) echo "usage: $0 start|status|stop" >&2; exit 2 ;;
esac

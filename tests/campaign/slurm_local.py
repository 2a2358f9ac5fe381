"""A one-node Slurm on localhost for the campaign test: munged, slurmctld and slurmd started in a
scratch folder with their own key, socket, configuration and ports, and stopped at the end.
`LocalSlurm(dir).start()` raises Unavailable(reason) when they cannot start here (not root, a
program missing, a daemon that does not come up)."""
import os
import shutil
import socket
import subprocess
import time


class Unavailable(Exception):
    pass


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


CONF = """ClusterName=graspsimtest
SlurmctldHost={host}
SlurmUser=root
SlurmdUser=root
SlurmctldPort={ctld_port}
SlurmdPort={d_port}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/slurmctld.log
SlurmdLogFile={d}/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdParameters=config_overrides
InactiveLimit=0
KillWait=5
MinJobAge=30
NodeName={host} CPUs={cpus} State=UNKNOWN
PartitionName=test Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""


class LocalSlurm:
    def __init__(self, d):
        self.d = os.path.abspath(d)
        self.procs = []
        self.env = dict(os.environ, SLURM_CONF=os.path.join(self.d, "slurm.conf"))

    def _log_tail(self, name):
        p = os.path.join(self.d, name)
        if not os.path.exists(p):
            return ""
        with open(p, errors="replace") as f:
            lines = [l.strip() for l in f if l.strip()]
        return lines[-1] if lines else ""

    def start(self):
        if os.geteuid() != 0:
            raise Unavailable("needs root: slurmd and munged run as root here")
        for prog in ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "sinfo"):
            if not shutil.which(prog) and not os.path.exists(f"/usr/sbin/{prog}"):
                raise Unavailable(f"{prog} is not installed (Debian slurm-wlm, munge)")
        os.makedirs(self.d, mode=0o700, exist_ok=True)
        os.chmod(self.d, 0o700)
        for sub in ("state", "spool", "munge"):
            os.makedirs(os.path.join(self.d, sub), mode=0o700, exist_ok=True)
        m = os.path.join(self.d, "munge")
        key = os.path.join(m, "munge.key")
        if not os.path.exists(key):
            r = subprocess.run(["mungekey", "--create", "--keyfile", key], capture_output=True, text=True)
            if r.returncode:
                raise Unavailable(f"mungekey failed: {r.stderr.strip()}")
        self.munge_socket = os.path.join(m, "munge.socket")
        if len(self.munge_socket.encode()) >= 108:
            raise Unavailable(f"the munge socket path {self.munge_socket} is too long for a Unix socket")
        # In the foreground, as our child: stopped and reaped with the others.
        munged = subprocess.Popen(["munged", "--foreground", "--force", f"--socket={self.munge_socket}", f"--key-file={key}",
                                   f"--pid-file={m}/munged.pid", f"--log-file={m}/munged.log", f"--seed-file={m}/munged.seed"],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        self.procs.append(munged)
        deadline = time.monotonic() + 10
        while not os.path.exists(self.munge_socket):
            if munged.poll() is not None or time.monotonic() > deadline:
                err = munged.stderr.read() if munged.poll() is not None else "no socket after 10 s"
                raise Unavailable(f"munged did not start: {(err.strip() or self._log_tail('munge/munged.log'))[:200]}")
            time.sleep(0.1)
        host = socket.gethostname().split(".")[0]
        with open(self.env["SLURM_CONF"], "w") as f:
            f.write(CONF.format(host=host, ctld_port=_free_port(), d_port=_free_port(), munge_socket=self.munge_socket,
                                d=self.d, cpus=os.cpu_count() or 1))
        for prog, log in (("slurmctld", "slurmctld.log"), ("slurmd", "slurmd.log")):
            with open(os.path.join(self.d, prog + ".stdout"), "w") as out:
                p = subprocess.Popen([prog, "-D", "-f", self.env["SLURM_CONF"]] + (["-i"] if prog == "slurmctld" else []),
                                     env=self.env, stdout=out, stderr=subprocess.STDOUT)
            self.procs.append(p)
            time.sleep(0.5)
            if p.poll() is not None:
                raise Unavailable(f"{prog} exited at once ({p.returncode}): {self._log_tail(log) or self._log_tail(prog + '.stdout')}")
        deadline = time.monotonic() + 30
        state = ""
        while time.monotonic() < deadline:
            r = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.env, capture_output=True, text=True)
            state = (r.stdout.strip() or r.stderr.strip())
            if r.returncode == 0 and state.startswith("idle"):
                return self
            for p, name in zip(self.procs, ("munge/munged", "slurmctld", "slurmd")):
                if p.poll() is not None:
                    raise Unavailable(f"{name} stopped ({p.returncode}): {self._log_tail(name + '.log')}")
            time.sleep(0.5)
        raise Unavailable(f"the node did not become idle in 30 s (sinfo: {state[:120]})")

    def stop(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
        for p in self.procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            if p.stderr:
                p.stderr.close()

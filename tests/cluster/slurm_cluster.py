"""A one-node Slurm cluster on loopback, for tests: munged, slurmctld and slurmd in the foreground
as child processes of the test, with a generated munge key and slurm.conf in a temporary folder
(free ports, the state and spool folders there, munged's socket there and Slurm pointed at it).

    with SlurmCluster(tmp) as cluster:          # raises CannotStart where the daemons cannot run
        out = cluster.run("sbatch", "--parsable", "--wrap", "true")

The daemons are started with setsid() (a signal to the test's process group reaches the test,
which then stops them in order) and get SIGTERM when the test process dies (PR_SET_PDEATHSIG), so
that a test killed by its timeout leaves no daemon behind. stop() (the end of the `with`) cancels
the jobs, waits for them, stops the daemons, slurmd first, and kills whatever process of this
cluster is left (a job step whose slurmd is gone: every one has SLURM_CONF=this slurm.conf).
"""

import ctypes
import os
import pathlib
import shutil
import signal
import socket
import subprocess
import time

DAEMONS = ("munged", "slurmctld", "slurmd")
COMMANDS = ("sbatch", "squeue", "sinfo", "scontrol", "scancel")


class CannotStart(Exception):
    """The daemons cannot run here; the message says why (the test skips with it)."""


def missing_programs():
    """The Slurm and munge programs that are not installed (Debian's slurm-wlm and munge)."""
    found = {name: shutil.which(name) or shutil.which(name, path="/usr/sbin:/sbin")
             for name in DAEMONS + COMMANDS}
    return [name for name, path in found.items() if path is None]


def free_ports(count):
    """`count` TCP ports on 127.0.0.1 that are free now (bound once, then released)."""
    sockets = []
    try:
        for _ in range(count):
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            s.bind(("127.0.0.1", 0))
            sockets.append(s)
        return [s.getsockname()[1] for s in sockets]
    finally:
        for s in sockets:
            s.close()


def _die_with_parent():
    """preexec_fn: SIGTERM this child when the process that started it dies."""
    libc = ctypes.CDLL(None, use_errno=True)
    PR_SET_PDEATHSIG = 1
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


def _program(name):
    return shutil.which(name) or shutil.which(name, path="/usr/sbin:/sbin")


SLURM_CONF = """\
# A one-node cluster on loopback for dqanim's tests.
ClusterName=dqanimtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser={user}
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={root}/state
SlurmdSpoolDir={root}/spool
SlurmctldPidFile={root}/slurmctld.pid
SlurmdPidFile={root}/slurmd.pid
SlurmctldLogFile={root}/slurmctld.log
SlurmdLogFile={root}/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
ReturnToService=2
SlurmdParameters=config_overrides
# finished jobs stay in scontrol's view for the test to read their states
MinJobAge=600
# a cancelled task gets SIGTERM (dqanim finishes the frame in flight), SIGKILL 3 s later
KillWait=3
InactiveLimit=0
NodeName=localhost NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
"""


class SlurmCluster:
    def __init__(self, root, cpus=2):
        self.root = pathlib.Path(root)
        self.cpus = cpus
        self.processes = {}
        self.conf = self.root / "slurm.conf"
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))
        for key in list(self.env):
            if key.startswith(("SLURM_", "SBATCH_", "SQUEUE_")) and key != "SLURM_CONF":
                del self.env[key]

    def __enter__(self):
        try:
            self.start()
        except BaseException:
            self.stop()
            raise
        return self

    def __exit__(self, *exc):
        self.stop()

    # -- starting ---------------------------------------------------------------------------

    def start(self):
        missing = missing_programs()
        if missing:
            raise CannotStart(f"Slurm is not installed (no {', '.join(missing)}: Debian's "
                              f"slurm-wlm and munge)")
        if os.geteuid() != 0:
            raise CannotStart("slurmd must run as root to start jobs (SlurmdUser=root)")
        (self.root / "state").mkdir(parents=True)
        (self.root / "spool").mkdir()
        # munged wants its socket folder searchable by all and writable by no one else
        self.root.chmod(0o711)
        self._start_munged()
        ctld_port, slurmd_port = free_ports(2)
        self.conf.write_text(SLURM_CONF.format(
            ctld_port=ctld_port, slurmd_port=slurmd_port, user="root", root=self.root,
            munge_socket=self.munge_socket, cpus=self.cpus))
        self._spawn("slurmctld", [_program("slurmctld"), "-D", "-i", "-f", str(self.conf)])
        self._wait("slurmctld answers", lambda: self.run("scontrol", "ping", check=False)
                   .stdout.find("UP") >= 0, 30)
        self._spawn("slurmd", [_program("slurmd"), "-D", "-N", "localhost", "-f", str(self.conf)])
        self._wait("the node is idle", lambda: self.run(
            "sinfo", "-h", "-n", "localhost", "-o", "%t", check=False).stdout.strip() == "idle",
            60)

    def _start_munged(self):
        key = self.root / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        self.munge_socket = self.root / "munge.socket"
        self._spawn("munged", [
            _program("munged"), "-F", f"--key-file={key}", f"--socket={self.munge_socket}",
            f"--pid-file={self.root}/munged.pid", f"--log-file={self.root}/munged.log",
            f"--seed-file={self.root}/munged.seed", "--num-threads=2"])
        self._wait("munged's socket", self.munge_socket.exists, 20)

    def _spawn(self, name, argv):
        log = open(self.root / f"{name}.out", "wb")
        self.processes[name] = subprocess.Popen(
            argv, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=self.env,
            start_new_session=True, preexec_fn=_die_with_parent)
        log.close()

    def _wait(self, what, ready, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            for name, process in self.processes.items():
                if process.poll() is not None:
                    raise CannotStart(f"{name} exited with status {process.returncode} while "
                                      f"waiting for {what}:\n{self.logs(name)}")
            if ready():
                return
            time.sleep(0.2)
        raise CannotStart(f"no {what} after {seconds} s:\n{self.logs()}")

    # -- using ------------------------------------------------------------------------------

    def run(self, *argv, check=True, cwd=None):
        """Runs a Slurm command (or any program) against this cluster; the CompletedProcess."""
        result = subprocess.run([_program(argv[0]) or argv[0], *map(str, argv[1:])],
                                env=self.env, cwd=cwd, capture_output=True, text=True)
        if check and result.returncode != 0:
            raise AssertionError(f"{' '.join(map(str, argv))} exited {result.returncode}:\n"
                                 f"{result.stdout}{result.stderr}")
        return result

    def pending_or_running(self, *jobs):
        """The ids of `jobs` (array tasks count under their array) still in the queue."""
        out = self.run("squeue", "-h", "-o", "%i", "-j", ",".join(map(str, jobs)),
                       check=False).stdout
        return [line for line in out.split() if line]

    def wait_for(self, *jobs, seconds=180):
        deadline = time.monotonic() + seconds
        while self.pending_or_running(*jobs):
            if time.monotonic() > deadline:
                raise AssertionError(f"jobs {jobs} still queued after {seconds} s:\n"
                                     f"{self.run('squeue', check=False).stdout}")
            time.sleep(0.3)

    def states(self, job):
        """{task id or None: (JobState, Reason)} of a job (every task of an array job)."""
        out = self.run("scontrol", "-o", "show", "job", job).stdout
        states = {}
        for line in out.splitlines():
            fields = dict(f.split("=", 1) for f in line.split() if "=" in f)
            task = fields.get("ArrayTaskId")
            states[int(task) if task and task.isdigit() else None] = (
                fields.get("JobState"), fields.get("Reason"))
        return states

    def logs(self, *names):
        text = []
        for name in names or DAEMONS:
            for suffix in (".out", ".log"):
                path = self.root / f"{name}{suffix}"
                if path.exists():
                    lines = path.read_text(errors="replace").splitlines()[-15:]
                    text.append(f"--- {path.name}\n" + "\n".join(lines))
        return "\n".join(text)

    # -- stopping ---------------------------------------------------------------------------

    def stop(self):
        if "slurmctld" in self.processes and self.processes["slurmctld"].poll() is None:
            self.run("scancel", "--user", "root", check=False)
            deadline = time.monotonic() + 15
            while time.monotonic() < deadline and self.run(
                    "squeue", "-h", check=False).stdout.strip():
                time.sleep(0.3)
        for name in reversed(DAEMONS):
            process = self.processes.pop(name, None)
            if process is None or process.poll() is not None:
                continue
            process.terminate()
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        for pid in self._leftover_processes():
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

    def _leftover_processes(self):
        """Processes started by this cluster's daemons (job steps, the jobs' programs): their
        environment names this cluster's slurm.conf."""
        mark = f"SLURM_CONF={self.conf}".encode()
        pids = []
        for entry in pathlib.Path("/proc").iterdir():
            if entry.name.isdigit() and int(entry.name) != os.getpid():
                try:
                    if mark in (entry / "environ").read_bytes().split(b"\0"):
                        pids.append(int(entry.name))
                except OSError:
                    continue
        return pids

"""A private one-node Slurm on this machine for the tests of scripts/slurm/: its own munge key
and socket, slurm.conf, ports, state, spool and logs under one temporary folder, with munged,
slurmctld and slurmd run in the foreground as children of the test. Nothing outside that folder
is read or changed (no /etc/slurm, no /etc/munge, no system service), so a machine's own Slurm
and another run of the test are left alone.

Slurm and munge come from Debian (slurm-wlm, munge: scripts/setup.sh installs them). Where they
are missing, or the daemons do not come up, start() raises unittest.SkipTest saying why.
"""
import atexit
import ctypes
import os
import re
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import unittest

DAEMONS = ("munged", "mungekey", "slurmctld", "slurmd")
CLIENTS = ("sbatch", "squeue", "scancel", "sinfo")
SEARCH_PATH = os.pathsep.join([os.environ.get("PATH", ""), "/usr/sbin", "/sbin"])
START_TIMEOUT = 30  # s for the node to be idle: a few seconds when it works
STOP_TIMEOUT = 15  # s for jobs to end after scancel and for a daemon to exit
# Pending reasons that no wait resolves, with what they mean.
HOPELESS = {
    "PartitionConfig": "asks more (CPUs, nodes, memory, time) than the partition's nodes have",
    "BadConstraints": "asks for node features or counts no node has",
    "PartitionNodeLimit": "asks more nodes than the partition allows",
    "DependencyNeverSatisfied": "a job it depends on failed",
}
TERMINAL = ("COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY",
            "BOOT_FAIL", "DEADLINE", "PREEMPTED")

_PR_SET_PDEATHSIG = 1


def _die_with_parent():
    """In the daemon's child before exec: SIGTERM when the test's process dies, however it dies
    (even kill -9 or ctest's timeout), so that no daemon outlives it."""
    ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _tail(path, lines=15):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError:
        return f"({path} unreadable)\n"


class JobFailed(AssertionError):
    pass


class PrivateSlurm:
    def __init__(self):
        self.dir = None
        self.daemons = []  # (name, Popen, log path), in start order
        self.env = None

    # -- start and stop --------------------------------------------------------------------

    def start(self):
        missing = [p for p in DAEMONS + CLIENTS if not shutil.which(p, path=SEARCH_PATH)]
        if missing:
            raise unittest.SkipTest(f"no Slurm here: {', '.join(missing)} not found (Debian's "
                                    "slurm-wlm and munge; scripts/setup.sh installs them)")
        if os.geteuid() != 0:
            raise unittest.SkipTest("a private Slurm runs its daemons as root (SlurmUser=root, "
                                    "jobs of any user); this test is not root")
        atexit.register(self.stop)  # also after a KeyboardInterrupt that unittest lets through
        try:
            self._start()
        except BaseException:
            self.stop()
            raise

    def _start(self):
        self.dir = tempfile.mkdtemp(prefix="stewartlab-slurm-")
        os.chmod(self.dir, 0o755)  # munged wants every directory to its socket searchable
        d = lambda *parts: os.path.join(self.dir, *parts)
        for sub in ("munge", "socket", "state", "spool", "log"):
            os.mkdir(d(sub), 0o700 if sub == "munge" else 0o755)
        subprocess.run([self._which("mungekey"), "--create", f"--keyfile={d('munge', 'key')}"],
                       check=True, capture_output=True)
        munge_socket = d("socket", "munge.socket")
        self._launch("munged", "-F", f"--key-file={d('munge', 'key')}",
                     f"--socket={munge_socket}", f"--pid-file={d('munge', 'munged.pid')}",
                     f"--log-file={d('log', 'munged.log')}",
                     f"--seed-file={d('munge', 'munged.seed')}")
        self._wait_for(lambda: os.path.exists(munge_socket), "munged to create its socket")

        node = socket.gethostname().split(".")[0]  # hostname -s: slurmd's own node name
        conf = d("slurm.conf")
        with open(conf, "w") as f:
            f.write(f"""\
ClusterName=stewartlab-test
SlurmctldHost={node}(127.0.0.1)
SlurmctldPort={_free_port()}
SlurmdPort={_free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={d('state')}
SlurmdSpoolDir={d('spool')}
SlurmctldPidFile={d('state', 'slurmctld.pid')}
SlurmdPidFile={d('spool', 'slurmd.pid')}
SlurmctldLogFile={d('log', 'slurmctld.log')}
SlurmdLogFile={d('log', 'slurmd.log')}
SelectType=select/cons_tres
# CPUs alone are consumed: memory is not, so that jobs asking none do not take the node whole.
SelectTypeParameters=CR_CPU
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
KillWait=5
# Finished jobs stay listed (squeue --states=all) long enough to read how they ended.
MinJobAge=900
NodeName={node} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes={node} Default=YES MaxTime=INFINITE State=UP
""")
        self.env = dict(os.environ, SLURM_CONF=conf)
        self._launch("slurmctld", "-D", "-f", conf)
        self._launch("slurmd", "-D", "-f", conf)
        self._wait_for(self._node_idle, "the node to be idle in sinfo")

    def stop(self):
        """Cancels every job, waits for them to end, then stops the daemons newest first;
        safe to call twice and after a partial start."""
        if self.env and self.running():
            try:
                unfinished = self._jobs(("PENDING", "RUNNING"))
                if unfinished:
                    subprocess.run([self._which("scancel"), *unfinished], env=self.env,
                                   capture_output=True, timeout=STOP_TIMEOUT)
                deadline = time.time() + STOP_TIMEOUT
                while self._jobs(("PENDING", "RUNNING", "COMPLETING")) and time.time() < deadline:
                    time.sleep(0.5)
            except (OSError, subprocess.SubprocessError):
                pass  # the daemons go anyway
        for name, proc, _ in reversed(self.daemons):
            if proc.poll() is None:
                proc.terminate()
                try:
                    proc.wait(STOP_TIMEOUT)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
        self.daemons = []
        if self.dir:
            shutil.rmtree(self.dir, ignore_errors=True)
            self.dir = None

    def running(self):
        return bool(self.daemons) and all(p.poll() is None for _, p, _ in self.daemons)

    def _which(self, program):
        return shutil.which(program, path=SEARCH_PATH)

    def _launch(self, name, *args):
        log = os.path.join(self.dir, "log", f"{name}.out")
        with open(log, "w") as out:
            proc = subprocess.Popen([self._which(name), *args], stdout=out,
                                    stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                    preexec_fn=_die_with_parent)
        self.daemons.append((name, proc, log))

    def _wait_for(self, ready, what):
        deadline = time.time() + START_TIMEOUT
        while time.time() < deadline:
            dead = [(name, log) for name, proc, log in self.daemons if proc.poll() is not None]
            if dead:
                name, log = dead[0]
                raise unittest.SkipTest(f"Slurm could not start here: {name} exited while "
                                        f"waiting for {what}:\n{_tail(log)}")
            if ready():
                return
            time.sleep(0.2)
        logs = "".join(f"--- {name}:\n{_tail(log)}" for name, _, log in self.daemons)
        raise unittest.SkipTest(f"Slurm could not start here: no {what} after {START_TIMEOUT} s"
                                f"\n{logs}")

    def _node_idle(self):
        result = subprocess.run([self._which("sinfo"), "-h", "-o", "%t"], env=self.env,
                                capture_output=True, text=True)
        return result.returncode == 0 and result.stdout.strip() == "idle"

    # -- jobs ------------------------------------------------------------------------------

    def shell(self, script, cwd, extra_env=None, timeout=60):
        """Runs a shell script (the docs' submission lines) with this cluster's SLURM_CONF;
        returns its stdout, failing with its stderr if it fails or outlasts `timeout` s."""
        result = subprocess.run(["bash", "-euo", "pipefail", "-c", script], cwd=cwd,
                                env=dict(self.env, **(extra_env or {})), capture_output=True,
                                text=True, timeout=timeout)
        if result.returncode != 0:
            raise JobFailed(f"submission failed (exit {result.returncode}):\n{script}\n"
                            f"{result.stderr}")
        return result.stdout

    def states(self):
        """{job id ('12' or '12_3' for an array task): (state, reason)} of every job the
        controller knows, finished ones included."""
        result = subprocess.run([self._which("squeue"), "--states=all", "-h", "-r",
                                 "-o", "%i|%T|%r"], env=self.env, capture_output=True,
                                text=True, timeout=STOP_TIMEOUT)
        if result.returncode != 0:
            raise JobFailed(f"squeue failed: {result.stderr}")
        found = {}
        for line in result.stdout.split("\n"):
            if line.strip():
                job, state, reason = line.strip().split("|")
                found[job] = (state, reason)
        return found

    def _jobs(self, states):
        return [job for job, (state, _) in self.states().items() if state in states]

    def wait(self, jobs, timeout, log_dir):
        """Waits until every job named (a job id, or an array's id for all its tasks) has
        ended, at most `timeout` seconds; fails at once, naming the job and its reason, when one
        is pending for a reason no wait resolves (more CPUs than the node has, a failed
        dependency), and fails with the jobs' states on the timeout, either way showing the end
        of the job logs (*.log) in log_dir. Returns {job: state}."""
        deadline = time.time() + timeout
        while True:
            mine = self.startable(jobs, log_dir)
            if mine and all(state in TERMINAL for state, _ in mine.values()):
                return {job: state for job, (state, _) in mine.items()}
            if time.time() > deadline:
                raise JobFailed(f"jobs not ended after {timeout} s: {mine}" +
                                self._diagnosis(log_dir))
            time.sleep(0.5)

    def startable(self, jobs, log_dir):
        """{job: (state, reason)} of the jobs named (as in wait); fails, naming the job and its
        reason, when one is pending for a reason no wait resolves."""
        mine = {job: sr for job, sr in self.states().items()
                if job in jobs or job.split("_")[0] in jobs}
        hopeless = {job: reason for job, (state, reason) in mine.items()
                    if state == "PENDING" and reason in HOPELESS}
        if hopeless:
            raise JobFailed("jobs that can never run: " + ", ".join(
                f"{job} pending ({reason}: {HOPELESS[reason]})"
                for job, reason in hopeless.items()) +
                self._diagnosis(log_dir))
        return mine

    def _diagnosis(self, log_dir):
        return (job_logs(log_dir) +
                f"\n--- slurmctld:\n{_tail(os.path.join(self.dir, 'log', 'slurmctld.log'), 8)}")


def job_logs(log_dir):
    """The end of every job log (*.log) in log_dir, for a failure's message."""
    return "".join(f"\n--- {name}:\n{_tail(os.path.join(log_dir, name))}"
                   for name in sorted(os.listdir(log_dir)) if name.endswith(".log"))


def submitted_job(output):
    """The job id in sbatch's 'Submitted batch job N' (or --parsable's 'N')."""
    match = re.search(r"(\d+)\s*$", output.strip())
    if not match:
        raise JobFailed(f"no job id in sbatch's output {output!r}")
    return match.group(1)

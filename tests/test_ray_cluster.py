"""A real two-node Ray cluster on loopback (head 127.0.0.2, worker 127.0.0.3): a grid survives losing the worker.

Slow (a few minutes on 2 cores): ``pytest -m slow tests/test_ray_cluster.py``. Every address given to Ray is
127.0.0.2 or 127.0.0.3: Ray rewrites 127.0.0.1 to the machine's interface address, and the test must not
reach any other machine. Each node has its own temp dir (short: Ray's socket paths must fit 107 bytes).
"""

import glob
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import pytest
import yaml

from edrd_sb3 import collect_demonstrations, save_demonstrations
from edrd_sb3.zoo import benchmark as bm
from edrd_sb3.zoo import ray_executor
from edrd_sb3.zoo import report

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HEAD, WORKER = "127.0.0.2", "127.0.0.3"
# 2 copies x 3 agents x 32 steps = 192 timesteps per rollout; 10 rollouts: the kill lands mid-cell.
# long enough that the cell is still training when its node is killed after its first checkpoint: at 1920 steps an
# idle 2-core machine finished the whole run between that checkpoint and the kill, and the retry had nothing to continue
TRAIN = "-n 7680 --verbose 0 --eval-freq 1920 --eval-episodes 2 --final-eval-episodes 3 --save-freq 768 " \
        "-params n_envs:2 n_steps:32 batch_size:96 n_epochs:1 edrd.n_updates:2 edrd.batch_size:64"
TIMING = ("wall_time_s", "timesteps_per_s")

pytestmark = [pytest.mark.slow, pytest.mark.skipif(not sys.platform.startswith("linux"), reason="needs Linux /proc")]


def _free_port(host):
    with socket.socket() as sock:
        sock.bind((host, 0))
        return sock.getsockname()[1]


def _processes():
    """pid -> (ppid, session id, command line) of every process."""
    table = {}
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat", encoding="ascii", errors="replace") as f:
                fields = f.read().rpartition(")")[2].split()
            with open(f"/proc/{name}/cmdline", "rb") as f:
                args = f.read().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        table[int(name)] = (int(fields[1]), int(fields[3]), args)
    return table


def _descendants(roots, table):
    found, todo = set(), list(roots)
    while todo:
        pid = todo.pop()
        if pid not in found:
            found.add(pid)
            todo += [child for child, (ppid, _, _) in table.items() if ppid == pid]
    return found


class LoopbackCluster:
    """Head and worker started with ``ray start --block``; :meth:`stop` kills what they started, by pid."""

    def __init__(self, env):
        self.env = env
        self.temp = tempfile.mkdtemp(prefix="edrd-ray-")
        self.port = _free_port(HEAD)
        self.address = f"{HEAD}:{self.port}"
        self.starters = []

    def start(self, timeout=300):
        common = ["--num-cpus", "1", "--disable-usage-stats", "--block"]
        self._start("head", ["--head", "--node-ip-address", HEAD, "--port", str(self.port), "--include-dashboard",
                             "false", "--dashboard-host", HEAD, "--dashboard-port", str(_free_port(HEAD)), *common])
        self._wait_for_raylets(1, timeout)
        self._start("worker", ["--address", self.address, "--node-ip-address", WORKER, *common])
        self._wait_for_raylets(2, timeout)

    def _start(self, name, args):
        log = open(os.path.join(self.temp, f"{name}.out"), "w")
        command = [os.path.join(os.path.dirname(sys.executable), "ray"), "start", "--temp-dir",
                   os.path.join(self.temp, name), *args]
        self.starters.append(subprocess.Popen(command, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                              start_new_session=True))

    def raylet(self, name):
        """The pid of the node's raylet (``None`` before it runs)."""
        marker = os.path.join(self.temp, name) + os.sep
        return next((pid for pid, (_, _, args) in _processes().items()
                     if "raylet/raylet " in args and marker in args), None)

    def _wait_for_raylets(self, n, timeout):
        deadline = time.time() + timeout
        while sum(self.raylet(name) is not None for name in ("head", "worker")) < n:
            for starter in self.starters:
                assert starter.poll() is None, open(os.path.join(self.temp, "head.out")).read()
            assert time.time() < deadline, f"{n} raylet(s) not up after {timeout} s"
            time.sleep(0.5)
        time.sleep(3.0)  # registered with the GCS

    def stop(self):
        table = _processes()
        starters = [s.pid for s in self.starters]
        mine = {pid for pid, (_, sid, args) in table.items() if sid in starters or self.temp in args}
        for pid in _descendants(mine, table):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        for starter in self.starters:
            starter.wait()
        shutil.rmtree(self.temp, ignore_errors=True)


@pytest.fixture(scope="module")
def demos(tmp_path_factory):
    path = tmp_path_factory.mktemp("demos") / "spread.npz"
    return save_demonstrations(str(path), collect_demonstrations("spread", 50, seed=0, progress=False))


def _table(bench):
    """The report's rows and learning curves, without the wall-clock columns."""
    runs = report.find_runs(str(bench))
    rows = [{k: v for k, v in run.row.items() if k not in TIMING} for run in runs]
    return rows, [run.curve for run in runs]


@pytest.fixture(scope="module")
def cluster_env(tmp_path_factory):
    """The environment of the nodes, the runners and their trains (one TMPDIR: the cells' temporary folders)."""
    pytest.importorskip("ray", reason="the Ray executor needs the `cluster` extra: pip install -e '.[cluster]'")
    for address in (HEAD, WORKER):
        try:
            _free_port(address)
        except OSError as err:
            pytest.skip(f"cannot bind loopback address {address}: {err}")
    cell_tmp = tmp_path_factory.mktemp("tmp")
    # RAY_AUTH_TOKEN: Ray versions with token authentication (on by default) need one shared by the cluster and
    # the driver; an environment variable, not ~/.ray/auth_token, so nothing outside the test is touched.
    return {**os.environ, "PYTHONPATH": ROOT, "TMPDIR": str(cell_tmp), "RAY_AUTH_TOKEN": secrets.token_hex(32),
            "RAY_USAGE_STATS_ENABLED": "0"}


def _grid(demos):
    return ["run", "--env", "spread", "--reward", "edrd", "team", "--seeds", "0", "--train-args",
            f"{TRAIN} --demos {demos}", "--no-progress"]


@pytest.fixture(scope="module")
def undisturbed(tmp_path_factory, demos, cluster_env):
    """The grid run locally, two processes: the table a grid on the cluster should give (bit for bit)."""
    bench = tmp_path_factory.mktemp("undisturbed")
    subprocess.run([sys.executable, "-m", "edrd_sb3.benchmark", *_grid(demos), "-o", str(bench), "--jobs", "2"],
                   check=True, env=cluster_env, stdout=subprocess.DEVNULL)
    return bench


class _Lines(threading.Thread):
    """The runner's output lines with the time each arrived."""

    def __init__(self, stream):
        super().__init__(daemon=True)
        self.stream, self.lines = stream, []
        self.start()

    def run(self):
        for line in self.stream:
            self.lines.append((time.time(), line.rstrip("\n")))

    def text(self):
        return "\n".join(line for _, line in self.lines)


def _training_on(node_pids, storage):
    """The train.log of a cell whose train runs under ``node_pids`` and has made its run folder (else ``None``)."""
    for pid in node_pids:
        args = _processes().get(pid, (0, 0, ""))[2]
        if "edrd_sb3.train" not in args:
            continue
        folder = args.split(" -f ")[1].split()[0]  # the cell folder (train_command's -f)
        log = os.path.join(folder, bm.TRAIN_LOG)
        if os.path.isfile(log) and "Run folder" in open(log).read():
            if storage is None or glob.glob(os.path.join(folder, "*", "*", "rl_model_*_steps.zip")):
                return log
    return None


@pytest.mark.parametrize("storage", [False, True], ids=["from-scratch", "shared-storage"])
def test_a_grid_survives_losing_a_node(tmp_path, demos, cluster_env, undisturbed, storage):
    # Head and worker have one CPU each: one cell per node. The worker's raylet is SIGKILLed while its cell
    # trains (with --storage-path: once the cell has a checkpoint); the same command retries the cell on
    # the head and finishes the grid with exit 0. Without shared storage the retry starts over, with it the retry
    # continues the checkpoint exactly: either way the table is the undisturbed one bit for bit.
    cell_tmp = cluster_env["TMPDIR"]
    storage = str(tmp_path / "storage") if storage else None
    cluster = LoopbackCluster(cluster_env)
    try:
        cluster.start()
        bench = tmp_path / "bench"
        started = time.time()
        runner = subprocess.Popen(
            [sys.executable, "-m", "edrd_sb3.benchmark", *_grid(demos), "-o", str(bench), "--ray-address",
             cluster.address, *(["--storage-path", storage] if storage else [])],
            env=cluster_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        )
        lines = _Lines(runner.stdout)
        worker_raylet = cluster.raylet("worker")
        deadline = time.time() + 300
        while True:
            assert runner.poll() is None, lines.text()
            assert time.time() < deadline, "no cell trained on the worker node within 300 s"
            on_worker = _descendants([worker_raylet], _processes())
            lost_log = _training_on(on_worker, storage)
            if lost_log:
                break
            time.sleep(0.2)
        lost_cell = os.path.basename(os.path.dirname(lost_log))
        trains = [pid for pid in on_worker if "edrd_sb3.train" in _processes().get(pid, (0, 0, ""))[2]]
        os.kill(worker_raylet, signal.SIGKILL)
        killed = time.time()
        runner.wait(timeout=900)
        lines.join(timeout=10)
        finished = time.time()
    finally:
        cluster.stop()

    out = lines.text()
    retried = next((t for t, line in lines.lines if "retry 1 of 2" in line), float("nan"))
    print(f"\ntimeline: kill {killed - started:.1f} s after the start, retry submitted {retried - killed:.1f} s "
          f"after the kill, grid finished {finished - killed:.1f} s after the kill; lost cell {lost_cell}\n{out}")
    assert runner.returncode == 0, out
    how = "from its last snapshot (if it has one)" if storage else "from scratch"
    assert f"{lost_cell}: its Ray node or worker was lost (NodeDiedError); retry 1 of 2, {how}" in out, out
    assert "2 cells finished" in out and "0 failed, 1 retried after a lost node" in out, out
    assert "state-dump" not in out and "(raylet)" not in out  # Ray's noise went to the log file
    assert "Raylet is terminated" in (bench / bm.RAY_LOG).read_text()
    state = yaml.safe_load(open(bench / lost_cell / bm.CELL_STATE))
    assert state["status"] == "done" and state["retries"] == 1 and len(state["lost"]) == 1
    assert trains and not [pid for pid in trains if ray_executor._alive(pid)]  # the train died with its Ray worker
    assert not glob.glob(os.path.join(cell_tmp, f"{bm.CELL_TMP_PREFIX}*"))  # the lost worker's folder went too

    rows, curves = _table(bench)
    rows0, curves0 = _table(undisturbed)
    if storage:  # continued with train -i from the checkpoint in the shared folder, exactly (docs/benchmarking.md)
        commands = [line for line in open(lost_log) if line.startswith("$ ")]
        assert len(commands) == 2 and " -i " in commands[1]
        rows, rows0 = ([{k: v for k, v in row.items() if k != "run_folder"} for row in table] for table in (rows, rows0))
    assert rows == rows0 and len(rows) == 2  # a continued cell's run is in its second folder, spread_2
    for curve, curve0 in zip(curves, curves0):
        assert curve.keys() == curve0.keys()
        for key in curve:
            np.testing.assert_array_equal(curve[key], curve0[key])

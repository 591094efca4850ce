# What the fault tests share (tests/fault, DESIGN §7): where the programs are, scenario variants, `ffsim run`
# started in the background with its pids read from run.json, archive counts, and the result table.
# Every test runs inside tests/support/isolated.sh and its own PID namespace (tests/fault/CMakeLists.txt), so
# whatever it leaves behind dies with it; it also stops what it started itself, by pid, on every way out.
import json
import os
import re
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import shutil

SOURCE = os.environ.get("FFSIM_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BIN = os.path.join(os.environ.get("FFSIM_BINARY_DIR", os.path.join(SOURCE, "build")), "bin")
if os.environ.get("FFSIM_FAULT_BIN"):
    BIN = os.environ["FFSIM_FAULT_BIN"]

# Tables with one row per (step, sc_id) and their unique keys (ground/archive: the UNIQUE constraints).
PER_SC_TABLES = ["housekeeping", "nav_state", "truth_state"]

_started = []  # Popen objects this test started: stopped at exit

# Inside tests/support/isolated.sh (a private mount namespace, propagation private) the test's files go to a
# tmpfs that only this namespace sees, mounted on <build>/fault-tmp and made TMPDIR for the test and every
# process it starts: they vanish with it, even when CTest kills the test. Not over /tmp itself: the source or
# build tree may live there (a CI clone).
if (os.environ.get("FFSIM_ISOLATED") == "1" and os.environ.get("FFSIM_FAULT_KEEP") != "1"
        and os.environ.get("FFSIM_FAULT_TMP") != "1"):
    _tmp = os.path.join(os.environ.get("FFSIM_BINARY_DIR", os.path.join(SOURCE, "build")), "fault-tmp")
    os.makedirs(_tmp, exist_ok=True)
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4g,mode=1777", "ffsim-fault-tmp", _tmp], check=True)
    os.environ["FFSIM_FAULT_TMP"] = "1"
    os.environ["TMPDIR"] = _tmp
    tempfile.tempdir = _tmp


def _stop_all():
    for p in _started:
        if p.poll() is None:
            try:
                os.killpg(p.pid, signal.SIGCONT)
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait()


def _on_term(signum, frame):
    _stop_all()
    sys.exit(128 + signum)


signal.signal(signal.SIGTERM, _on_term)
signal.signal(signal.SIGINT, _on_term)
import atexit  # noqa: E402

atexit.register(_stop_all)


def spawn(argv, log_path, env=None):
    """argv started in its own process group (so stopping it stops what it started), output to log_path."""
    log = open(log_path, "w")
    p = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, start_new_session=True, env=env)
    log.close()
    _started.append(p)
    return p


def scenario(dir, base="demo.yaml", n=None, extra=""):
    """A copy of scenarios/BASE with its first N spacecraft (all when None) and EXTRA appended to events."""
    text = open(os.path.join(SOURCE, "scenarios", base)).read()
    if n is not None:
        head, rest = text.split("\nspacecraft:\n", 1)
        entries = re.split(r"\n(?=  - sc_id:)", rest)
        # entries[0] starts with '  - sc_id: 1'; the last one runs on to the rest of the file
        tail_start = re.search(r"\n(?=[a-z_]+:)", entries[-1])
        tail = entries[-1][tail_start.start():] if tail_start else ""
        entries[-1] = entries[-1][: tail_start.start()] if tail_start else entries[-1]
        text = head + "\nspacecraft:\n" + "\n".join(entries[:n]) + tail
    path = os.path.join(dir, f"scenario-{base.split('.')[0]}-{n or 'all'}.yaml")
    open(path, "w").write(text)
    return path


class Run:
    """`ffsim run SCENARIO ARGS` in the background in DIR; pids from run.json."""

    def __init__(self, dir, scenario_path, args=(), bin_dir=None, env=None):
        self.dir = dir
        self.runs = os.path.join(dir, "runs")
        self.archive = os.path.join(dir, "archive.db") if "--archive" not in args else args[list(args).index("--archive") + 1]
        argv = [os.path.join(bin_dir or BIN, "ffsim"), "run", scenario_path, "--runs-dir", self.runs]
        if "--archive" not in args:
            argv += ["--archive", self.archive]
        argv += list(args)
        self.log = os.path.join(dir, "run.txt")
        self.t0 = time.monotonic()
        self.proc = spawn(argv, self.log, env=env)
        self.code = None
        self.wall = None

    def run_json(self):
        try:
            for d in os.listdir(self.runs):
                p = os.path.join(self.runs, d, "run.json")
                if os.path.exists(p):
                    return json.load(open(p))
        except (OSError, ValueError):
            pass
        return None

    def pids(self, timeout=20):
        until = time.monotonic() + timeout
        while time.monotonic() < until:
            j = self.run_json()
            if j and "pids" in j:
                return j["pids"]
            time.sleep(0.05)
        raise RuntimeError("no run.json with pids")

    def wait(self, timeout):
        try:
            self.code = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.code = None  # a hang: the caller reports it
            self.stop()
        self.wall = time.monotonic() - self.t0
        return self.code

    def stop(self):
        """SIGKILL to `ffsim run` and every process it started (its process group), so the next run starts clean."""
        try:
            os.killpg(self.proc.pid, signal.SIGCONT)
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.proc.wait()

    def output(self):
        return open(self.log, errors="replace").read()


def query(archive, sql, default=None):
    """One value from the archive, read-only (None or default when the archive is not there yet)."""
    try:
        c = sqlite3.connect(f"file:{archive}?mode=ro", uri=True, timeout=2)
        try:
            row = c.execute(sql).fetchone()
        finally:
            c.close()
        return row[0] if row else default
    except sqlite3.Error:
        return default


def committed_step(archive):
    return query(archive, "SELECT COALESCE(MAX(step), -1) FROM step_status", -1)


def wait_step(archive, step, timeout, proc=None):
    until = time.monotonic() + timeout
    while time.monotonic() < until:
        if committed_step(archive) >= step:
            return True
        if proc is not None and proc.poll() is not None:
            return False
        time.sleep(0.02)
    return False


def snapshot(archive, upto):
    """Rows per table with step <= UPTO: what the archive had committed at that moment."""
    return {t: query(archive, f"SELECT COUNT(*) FROM {t} WHERE step <= {upto}", 0) for t in PER_SC_TABLES + ["step_status"]}


def duplicates(archive):
    """Rows beyond one per key, over the per-spacecraft tables and step_status."""
    d = 0
    for t in PER_SC_TABLES:
        d += query(archive, f"SELECT COUNT(*) - (SELECT COUNT(*) FROM (SELECT DISTINCT step, sc_id FROM {t})) FROM {t}", 0)
    d += query(archive, "SELECT COUNT(*) - COUNT(DISTINCT step) FROM step_status", 0)
    return d


def integrity(archive):
    return query(archive, "PRAGMA integrity_check", "unreadable")


def dropped(archive):
    """The last step_status's dropped list (JSON text) or ''."""
    return query(archive, "SELECT dropped FROM step_status ORDER BY step DESC LIMIT 1", "") or ""


def table(title, header, rows):
    """The result table, Markdown (pasteable), printed to stdout."""
    print(f"\n### {title}\n")
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for r in rows:
        print("| " + " | ".join(str(c) for c in r) + " |")
    print(flush=True)


def tmpdir(prefix):
    d = tempfile.mkdtemp(prefix=f"ffsim-fault-{prefix}-")
    if os.environ.get("FFSIM_FAULT_KEEP") != "1":  # FFSIM_FAULT_KEEP=1: left for a look afterwards
        atexit.register(shutil.rmtree, d, True)
    return d


def keep_logs_on_failure(dir, ok):
    if not ok:
        print(f"--- logs of {dir} ---")
        for root, _, files in os.walk(dir):
            for f in files:
                if f.endswith(".txt"):
                    print(f"--- {os.path.join(root, f)}")
                    print(open(os.path.join(root, f), errors="replace").read()[-3000:])

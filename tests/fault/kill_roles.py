# SIGKILL and SIGSTOP of every role — world, ground, chief, deputy, console — at seeded random steps (issue 15
# item 7). Each trial: the demo with a chief and two deputies, paced (--realtime) so the signal lands mid-run,
# member timeout 2 s, a SIGSTOP held 3 s (past the timeout) then SIGCONT. Per trial it checks: the run ends
# within its bound (never a hang), the rows the archive had committed when the signal landed are all there at
# the end, no duplicate rows, and the outcome is one of: completed with complete tables / member dropped with
# its reason (StepStatus) / failed with a clear message (an error line naming the process). The table says the
# expected outcome (DESIGN §4, §6) beside the measured one; a mismatch is printed, the invariants fail the test.
# usage: kill_roles.py [TRIALS] [SEED]
import os
import random
import re
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import faultlib as F  # noqa: E402

N, STEPS, REALTIME, TIMEOUT_S, STOP_S = 3, 240, 40, 2, 3
BOUND_S = STEPS / REALTIME + 60  # the run's paced length plus every bounded wait after a fault

EXPECTED = {
    ("world", "KILL"): "failed",  # nobody steps the formation: the run must say the world died
    ("ground", "KILL"): "completed",  # restarted with --resume, lossless (DESIGN §6)
    ("chief", "KILL"): "dropped",  # dropped (participant gone); the ground assigns a new chief
    ("deputy", "KILL"): "dropped",
    ("console", "KILL"): "completed",  # a tool: no lockstep member
    ("world", "STOP"): "completed",  # every member waits on the world; 3 s is within their bounds
    ("ground", "STOP"): "completed",  # skipped while absent, readmitted at a later decision step
    ("chief", "STOP"): "dropped",  # silent past the member timeout: dropped, exits 3 when it wakes
    ("deputy", "STOP"): "dropped",
    ("console", "STOP"): "completed",
}


def classify(run, archive, steps):
    out = run.output()
    if run.code is None:
        return "HANG", f"not ended {BOUND_S:.0f} s after start"
    want = {t: steps * N for t in F.PER_SC_TABLES}
    want["step_status"] = steps
    missing = {t: want[t] - F.query(archive, f"SELECT COUNT(*) FROM {t}", 0) for t in want}
    gaps = ", ".join(f"{t} -{m}" for t, m in missing.items() if m)
    drops = F.query(archive, "SELECT group_concat(detail, '; ') FROM event WHERE kind = 'member_dropped'", "") or ""
    errors = [l for l in out.splitlines() if "[error]" in l]
    first_error = errors[0].split("]")[-1].strip()[:80] if errors else ""
    if run.code == 0 and not gaps:
        return "completed", "exit 0, complete tables"
    if run.code == 0:
        return "SILENT LOSS", f"exit 0 but rows missing: {gaps}"
    if drops:
        return "dropped", f"exit {run.code}, {drops}; first error: {first_error}" + (
            f" (rows missing: {gaps})" if gaps else "")
    if errors:
        return "failed", f"exit {run.code}: {first_error}" + (f" (rows missing: {gaps})" if gaps else "")
    return "UNCLEAR", f"exit {run.code}, no error line" + (f", rows missing: {gaps}" if gaps else "")


def trial(i, role, sig, step, seed):
    d = F.tmpdir(f"kill{i}")
    scen = F.scenario(d, n=N)
    run = F.Run(d, scen, ["--set", f"duration_s={STEPS}", "--set", f"lockstep.member_timeout_s={TIMEOUT_S}",
                          "--set", f"seed={seed}", "--realtime", str(REALTIME)])
    pids = run.pids()
    console = None
    if role == "console":
        console = F.spawn([os.path.join(F.BIN, "ffsim"), "console", "watch", "--runs-dir", run.runs],
                          os.path.join(d, "console.txt"))
    # The archive commits every recorder.commit_period_steps (60): wait for the commit before STEP, then for
    # the paced steps left (the world steps at REALTIME steps a second).
    reached = F.wait_step(run.archive, max(0, step - 60), BOUND_S, run.proc)
    time.sleep(max(0, step - F.committed_step(run.archive)) / REALTIME)
    target = {"world": "world", "ground": "ground", "chief": "sc-1", "deputy": "sc-2"}.get(role)
    pid = console.pid if console else pids[target]
    at = F.committed_step(run.archive)
    os.kill(pid, signal.SIGKILL if sig == "KILL" else signal.SIGSTOP)
    snap = F.snapshot(run.archive, at)
    if sig == "STOP":
        time.sleep(STOP_S)
        os.kill(pid, signal.SIGCONT)
    run.wait(max(1.0, BOUND_S - (time.monotonic() - run.t0)))
    if console and console.poll() is None:
        console.terminate()
        console.wait(10)
    kind, detail = classify(run, run.archive, STEPS)
    end = F.snapshot(run.archive, at)
    lost = sum(max(0, snap[t] - end[t]) for t in snap)
    dups = F.duplicates(run.archive)
    ok = reached and kind not in ("HANG", "UNCLEAR", "SILENT LOSS") and lost == 0 and dups == 0
    F.keep_logs_on_failure(d, ok)
    return [i, role, f"SIG{sig}", step, at, EXPECTED[(role, sig)], kind, detail, lost, dups,
            f"{run.wall:.1f}", "pass" if ok else "FAIL"], ok, kind == EXPECTED[(role, sig)]


def main():
    trials = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 15
    rng = random.Random(seed)
    combos = [(r, s) for s in ("KILL", "STOP") for r in ("world", "ground", "chief", "deputy", "console")]
    rows, all_ok, matched = [], True, 0
    for i in range(trials):
        role, sig = combos[i % len(combos)]
        step = rng.randrange(30, STEPS - 60)
        row, ok, match = trial(i + 1, role, sig, step, 1 + i % 3)
        rows.append(row)
        all_ok &= ok
        matched += match
        print("trial", *row, flush=True)
    F.table(f"Kill/stop trials (seed {seed}; N = {N}, {STEPS} steps at --realtime {REALTIME}, member timeout "
            f"{TIMEOUT_S} s, SIGSTOP held {STOP_S} s)",
            ["#", "role", "signal", "planned step", "committed step at signal", "expected", "measured", "detail",
             "committed rows lost", "duplicates", "wall s", "result"], rows)
    print(f"outcome as expected in {matched} of {trials} trials")
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())

# The ground SIGKILLed at full speed (no --realtime), N = 4 (demo) and N = 8 (pco-eight), three seeds each
# (issue 15 item 7): `ffsim run` restarts it with --resume (ground.restart: on-failure, DESIGN §6) and the
# sources replay what the archive had not acknowledged. Expected: rows lost 0, no duplicates, the file sound.
# The restart takes about 4 s; at ~900 steps/s that is more than recorder.max_steps, so this fails for as long
# as services/bus/recorder.hpp drops samples older than max_steps instead of holding the lockstep — provided
# the run is fast enough that more than max_steps steps pass without the ground (the table says how many did:
# on a loaded machine fewer do, and the loss may not show).
# usage: ground_kill_full_speed.py [SEEDS...]
import os
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import faultlib as F  # noqa: E402

CASES = [("demo.yaml", 4, 8000), ("pco-eight.yaml", 8, 6000)]
KILL_AT = 1500  # committed steps before the kill: past the Ready handshake and the first decisions


def one(base, n, steps, seed):
    d = F.tmpdir(f"gk{n}-{seed}")
    run = F.Run(d, os.path.join(F.SOURCE, "scenarios", base),
                ["--set", f"duration_s={steps}", "--set", f"seed={seed}"])
    pids = run.pids()
    reached = F.wait_step(run.archive, KILL_AT, 120, run.proc)
    at = F.committed_step(run.archive)
    if reached:
        os.kill(pids["ground"], signal.SIGKILL)
    snap = F.snapshot(run.archive, at)
    run.wait(90)  # an 8000-step run takes ~10 s at full speed; slower is reported, not waited for
    expected = {t: steps * n for t in F.PER_SC_TABLES}
    expected["step_status"] = steps
    rows = {t: F.query(run.archive, f"SELECT COUNT(*) FROM {t}", 0) for t in expected}
    lost = sum(expected[t] - rows[t] for t in expected)
    end = F.snapshot(run.archive, at)
    lost_committed = sum(max(0, snap[t] - end[t]) for t in snap)
    dups = F.duplicates(run.archive)
    integ = F.integrity(run.archive)
    exit_text = run.code if run.code is not None else f"none: not ended 90 s after the kill (at step {F.committed_step(run.archive)})"
    absent = F.query(run.archive, "SELECT COUNT(*) FROM step_status WHERE ground_present = 0", 0)
    resumed = F.query(run.archive, "SELECT value FROM run_info WHERE key = 'ground_session'", "?")
    ok = reached and run.code == 0 and lost == 0 and dups == 0 and integ == "ok" and lost_committed == 0
    F.keep_logs_on_failure(d, ok and resumed == "2")
    return [f"N={n} ({base})", seed, steps, at, absent, f"{steps / run.wall:.0f}", exit_text, resumed, lost, ", ".join(
        f"{t} {expected[t] - rows[t]}" for t in expected), lost_committed, dups, integ, f"{run.wall:.1f}",
        "pass" if ok else "FAIL"], ok


def main():
    seeds = [int(s) for s in sys.argv[1:]] or [1, 2, 3]
    rows, all_ok = [], True
    for base, n, steps in CASES:
        for seed in seeds:
            row, ok = one(base, n, steps, seed)
            print("case", *row, flush=True)
            rows.append(row)
            all_ok &= ok
    F.table("Ground SIGKILL at full speed (expected: exit 0, rows lost 0, no duplicates, integrity ok)",
            ["case", "seed", "steps", "killed at committed step", "steps without the ground (recorder.max_steps 3600)",
             "steps/s", "exit", "ground_session", "rows lost",
             "lost per table", "committed rows lost", "duplicates", "integrity", "wall s", "result"], rows)
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())

# Faults on the DDS path (issue 15 item 7), every role in its own network namespace behind the impairing
# switch of tests/fault/netsim.py (UDP only: no shared memory, so every sample crosses the impaired links).
#   net_faults.py impair     loss, delay, jitter, duplication, reordering — each in a run of its own after an
#                            unimpaired baseline. Expected: the run completes (exit 0, complete tables) and the
#                            truth and nav tables are byte-identical to the baseline's (reliable QoS repairs
#                            loss; the lockstep waits on step stamps, never on arrival order or time).
#   net_faults.py partition  the deputy's tun0 down for longer than the member timeout (and the 2 s lease), then
#                            up; then the same for the ground. Expected (DESIGN §4): the deputy is dropped with
#                            its reason and stays out — when it hears again it gets SensorFrames flagged
#                            `dropped`, goes to safe mode and exits 3, and `ffsim run` reports that exit; the
#                            chief runs to the end. The ground partitioned: the world skips it (`ground_absent`)
#                            and the run reaches its end; the ground's rows of the gap come back only if it
#                            hears the sources' playback, and any loss must be said (exit non-zero).
#                            Then the world stopped (SIGSTOP) 3 s while its link to the deputy is cut both ways
#                            for 5 s (past the 2 s lease, inside a 10 s member timeout): the world wakes, holds
#                            the deputy only suspect (lost right after a stall of its own), writes its
#                            SensorFrame to no one (the two participants have lost each other; a volatile writer
#                            keeps nothing for a reader that matches later), and finds it again. Expected: the
#                            world asks again (its SensorFrame again), the deputy is not dropped, the run
#                            completes (exit 0, complete tables). (Found under ASan: a run whose world stalled
#                            dropped three members by timeout.)
import hashlib
import os
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import faultlib as F  # noqa: E402
import netsim  # noqa: E402

N = 2
ROLES = ["world", "ground"] + [f"sc{2 + i}" for i in range(N)] + [f"sc{2 + N}"]  # + the resumed ground's id


def digest(archive, table):
    import sqlite3

    c = sqlite3.connect(f"file:{archive}?mode=ro", uri=True)
    h = hashlib.sha256()
    for row in c.execute(f"SELECT * FROM {table} ORDER BY step, sc_id"):
        h.update(repr(row).encode())
    c.close()
    return h.hexdigest()[:12]


def complete(archive, steps, n):
    want = {t: steps * n for t in F.PER_SC_TABLES}
    want["step_status"] = steps
    return {t: want[t] - F.query(archive, f"SELECT COUNT(*) FROM {t}", 0) for t in want}


def impair():
    steps = 200
    cases = [("baseline (no impairment)", {}),
             ("loss 5 %", {"loss": 0.05}),
             ("delay 20 ms", {"delay_ms": 20}),
             ("jitter 10 ± 10 ms", {"delay_ms": 10, "jitter_ms": 10}),
             ("duplication 10 %", {"duplicate": 0.10}),
             ("reordering 25 % (+5 ms)", {"reorder": 0.25, "reorder_ms": 5})]
    rows, ok_all, base = [], True, None
    for name, imp in cases:
        d = F.tmpdir("net")
        net = netsim.Network(d, ROLES)
        net.start_switch(seed=7, **imp)
        run = F.Run(d, F.scenario(d, n=N), ["--set", f"duration_s={steps}", "--multi-host", "--qos", net.qos()],
                    bin_dir=net.bin)
        run.wait(240)
        stats = net.stop_switch()
        net.close()
        shm = len([n for n in os.listdir("/dev/shm") if "fastrtps" in n or "fastdds" in n])
        missing = complete(run.archive, steps, N)
        dig = (digest(run.archive, "truth_state"), digest(run.archive, "nav_state")) if run.code is not None else None
        if base is None:
            base = dig
        same = dig == base
        gaps = ", ".join(f"{t} -{m}" for t, m in missing.items() if m) or "complete"
        ok = run.code == 0 and gaps == "complete" and same and shm == 0
        ok_all &= ok
        F.keep_logs_on_failure(d, ok)
        rows.append([name, "exit 0, complete, tables = baseline", f"exit {run.code}, {gaps}, "
                     f"{'tables = baseline' if same else 'tables DIFFER'}", shm, f"{steps / run.wall:.0f}",
                     f"{stats.get('in', 0)}/{stats.get('dropped', 0)}/{stats.get('duplicated', 0)}/"
                     f"{stats.get('reordered', 0)}", f"{run.wall:.1f}", "pass" if ok else "FAIL"])
        print("case", *rows[-1], flush=True)
    F.table(f"DDS-path impairments (N = {N}, {steps} steps, every role in its own namespace, UDP only)",
            ["fault", "expected", "measured", "SHM segments", "steps/s", "packets in/dropped/duplicated/reordered", "wall s",
             "result"], rows)
    return 0 if ok_all else 1


def partition():
    steps, realtime, timeout_s, down_s = 300, 20, 3, 6
    rows, ok_all = [], True
    for victim in sys.argv[2:] or ("sc3", "ground", "stall+cut"):
        one_way = victim == "stall+cut"
        d = F.tmpdir("part")
        net = netsim.Network(d, ROLES)
        net.start_switch(seed=7)
        case_timeout_s, case_down_s = (10, 5) if one_way else (timeout_s, down_s)
        run = F.Run(d, F.scenario(d, n=N), ["--set", f"duration_s={steps}", "--set",
                                            f"lockstep.member_timeout_s={case_timeout_s}", "--realtime",
                                            str(realtime), "--multi-host", "--qos", net.qos()], bin_dir=net.bin)
        pids = run.pids()
        reached = F.wait_step(run.archive, 60, 60, run.proc)
        at = F.committed_step(run.archive)
        snap = F.snapshot(run.archive, at)
        if one_way:
            net.cut("world", "sc3", True)
            net.cut("sc3", "world", True)
            os.kill(pids["world"], signal.SIGSTOP)
            time.sleep(3)
            os.kill(pids["world"], signal.SIGCONT)
            time.sleep(case_down_s - 3)
            net.cut("world", "sc3", False)
            net.cut("sc3", "world", False)
        else:
            net.link(victim, False)
            time.sleep(case_down_s)
            net.link(victim, True)
        run.wait(steps / realtime + 90)
        net.stop_switch()
        net.close()
        out = run.output()
        missing = complete(run.archive, steps, N)
        drops = F.query(run.archive, "SELECT group_concat(step || ': ' || detail, '; ') FROM event "
                        "WHERE kind = 'member_dropped'", "") or "none"
        absent = F.query(run.archive, "SELECT COUNT(*) FROM step_status WHERE ground_present = 0", 0)
        end = F.snapshot(run.archive, at)
        lost = sum(max(0, snap[t] - end[t]) for t in snap)
        dups = F.duplicates(run.archive)
        errors = [l.split("]")[-1].strip()[:90] for l in out.splitlines() if "[error]" in l]
        gaps = ", ".join(f"{t} -{m}" for t, m in missing.items() if m) or "complete"
        if one_way:
            asked = sum("its SensorFrame again" in l for l in out.splitlines())
            lost_world = any("[sc-2]" in l and "the world is back" in l for l in out.splitlines())
            ok = reached and run.code == 0 and drops == "none" and gaps == "complete" and lost == 0 and dups == 0
            expected = "the world asks again; deputy not dropped; exit 0, complete tables"
            measured = (f"exit {run.code}; dropped {drops}; the world asked again {asked} times; deputy "
                        f"{'lost and found the world' if lost_world else 'did not lose the world'}; {gaps}")
            what = (f"world stopped 3 s, its link to the deputy (sc 2) cut both ways {case_down_s} s, member "
                    f"timeout {case_timeout_s} s")
        elif victim == "sc3":
            chief_rows = F.query(run.archive, "SELECT COUNT(*) FROM housekeeping WHERE sc_id = 1", 0)
            exited3 = any("sc-2" in e and "exited with 3" in e for e in errors)
            ok = (reached and run.code not in (None, 0) and "sc=2" in drops and exited3 and chief_rows == steps
                  and lost == 0 and dups == 0)
            expected = "deputy dropped with reason, exits 3 on hearing `dropped`, stays out; chief complete"
            measured = (f"exit {run.code}; dropped {drops}; {'sc-2 exited 3' if exited3 else 'sc-2 did NOT exit 3'}; "
                        f"chief rows {chief_rows}/{steps}")
            what = f"deputy (sc 2) link down {down_s} s"
        else:
            # A cut-off ground must not decide steps on no telemetry (it once ran ahead of the world to
            # k = 37440, archiving hundreds of chief_refused events): no decision event past the world's last step.
            ahead = F.query(run.archive, "SELECT COUNT(*) FROM event WHERE source = 'ground' AND step > "
                            "(SELECT MAX(step) FROM step_status)", 0)
            ok = (reached and run.code is not None and (run.code != 0 or gaps == "complete") and lost == 0
                  and dups == 0 and absent > 0 and ahead == 0)
            expected = ("ground skipped while absent; run ends; any row lost is said (exit != 0); no ground "
                        "decision past the world's steps")
            measured = f"exit {run.code}; ground absent {absent} steps; ground events ahead {ahead}; {gaps}; first error: " + (
                errors[0] if errors else "none")
            what = f"ground link down {down_s} s"
        ok_all &= ok
        F.keep_logs_on_failure(d, ok)
        rows.append([what, expected, measured, lost, dups, f"{run.wall:.1f}", "pass" if ok else "FAIL"])
        print("case", *rows[-1], flush=True)
    F.table(f"Partition (N = {N}, {steps} steps at --realtime {realtime}, member timeout {timeout_s} s, lease 2 s)",
            ["fault", "expected", "measured", "committed rows lost", "duplicates", "wall s", "result"], rows)
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit({"impair": impair, "partition": partition}[sys.argv[1]]())

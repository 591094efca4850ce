# The archive's file system full (issue 15 item 7): the archive on a 3 MiB tmpfs mounted in this test's own
# mount namespace (the script re-executes itself under `unshare -m --propagation private`, so the mount never
# reaches the host's and disappears with the test). The demo (N = 4, ~3.7 kB of archive a step, a 4 MB WAL
# before the first checkpoint) fills it a few hundred steps in. Expected: the ground says so (a line naming
# the full disk), the run exits non-zero, `PRAGMA integrity_check` is ok, and every row committed before the
# disk filled (sampled while the run went on) is still there at the end, with no duplicates.
import os
import re
import subprocess
import sys
import time

if os.environ.get("FFSIM_FAULT_MNTNS") != "1":
    os.environ["FFSIM_FAULT_MNTNS"] = "1"
    os.execvp("unshare", ["unshare", "-m", "--propagation", "private", sys.executable] + sys.argv)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import faultlib as F  # noqa: E402

SIZE, STEPS, N = "3m", 1500, 4


def main():
    d = F.tmpdir("diskfull")
    mnt = os.path.join(d, "small")
    os.mkdir(mnt)
    subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={SIZE}", "ffsim-fault-full", mnt], check=True)
    try:
        archive = os.path.join(mnt, "archive.db")
        run = F.Run(d, F.scenario(d, n=N), ["--set", f"duration_s={STEPS}", "--archive", archive])
        run.pids()
        last_step, snap = -1, None
        while run.proc.poll() is None and time.monotonic() - run.t0 < 120:
            s = F.committed_step(archive)
            if s > last_step:
                last_step, snap = s, F.snapshot(archive, s)
            time.sleep(0.1)
        run.wait(max(1, 180 - (time.monotonic() - run.t0)))
        out = run.output()
        said = [l for l in out.splitlines() if re.search(r"disk is full|no space left|SQLITE_FULL", l, re.I)]
        end = F.snapshot(archive, last_step) if snap else {}
        lost = sum(max(0, snap[t] - end[t]) for t in snap) if snap else None
        dups = F.duplicates(archive)
        integ = F.integrity(archive)
        df = subprocess.run(["df", "-k", mnt], capture_output=True, text=True).stdout.splitlines()[-1].split()
        checks = [
            ("the ground says the disk is full", "a line naming it", said[0].split("] ", 3)[-1].strip()[:110] if said else "none",
             bool(said)),
            ("the run exits non-zero", "exit != 0", f"exit {run.code}" if run.code is not None else "HANG",
             run.code not in (None, 0)),
            ("PRAGMA integrity_check", "ok", integ, integ == "ok"),
            ("rows committed before it filled (step <= last seen)", "all present",
             f"last committed step {last_step}, lost {lost}", snap is not None and lost == 0 and last_step < STEPS - 1),
            ("duplicate rows", "0", dups, dups == 0),
        ]
        F.table(f"Archive file system full ({SIZE} tmpfs, {df[2]} of {df[1]} kB used at the end; N = {N}, "
                f"{STEPS} steps; {run.wall:.1f} s wall)", ["check", "expected", "measured", "result"],
                [[c, e, m, "pass" if ok else "FAIL"] for c, e, m, ok in checks])
        ok = all(c[3] for c in checks)
        F.keep_logs_on_failure(d, ok)
        return 0 if ok else 1
    finally:
        F._stop_all()
        subprocess.run(["umount", "-l", mnt])


if __name__ == "__main__":
    sys.exit(main())

# A soak (issue 15 item 7): 50 orbits at dt = 10 s at full speed, a chief and one deputy. Once per orbit (the
# first sample after the archive has committed that orbit's first step) it reads every process's VmRSS and
# open file descriptors (/proc/PID/status, /proc/PID/fd) and the /dev/shm listing (the test's private /dev/shm,
# tests/support/isolated.sh: every segment in it is this run's). Expected: every RSS within 10 % of its value
# after the first orbit (what a process allocates once — SQLite's page cache, Fast DDS's pools, the filter — is
# allocated by then; a leak of a few hundred bytes a step grows past 10 % over 49 orbits), no fd or /dev/shm
# growth, and the run completes with complete tables.
import os
import re
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import faultlib as F  # noqa: E402

N, DT, ORBITS, RSS_TOL = 2, 10, 50, 0.10


def rss_kb(pid):
    try:
        for line in open(f"/proc/{pid}/status"):
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        pass
    return None


def fds(pid):
    try:
        return len(os.listdir(f"/proc/{pid}/fd"))
    except OSError:
        return None


def shm():
    try:
        names = sorted(os.listdir("/dev/shm"))
    except OSError:
        return 0, 0
    return len(names), sum(os.path.getsize(os.path.join("/dev/shm", n)) for n in names)


def main():
    d = F.tmpdir("soak")
    scen = F.scenario(d, n=N)
    run = F.Run(d, scen, ["--set", f"dt_s={DT}", "--set", f"duration_orbits={ORBITS}"])
    pids = dict(run.pids())
    pids["launcher"] = run.proc.pid
    steps = None
    samples = {}  # orbit -> {name: (rss, fds)}, shm
    while run.proc.poll() is None:
        if steps is None:
            m = re.search(r"progress step=\d+/(\d+)", run.output())  # the world's first progress line
            steps = int(m.group(1)) if m else None
        step = F.committed_step(run.archive)
        if steps and step >= 0:
            per_orbit = steps / ORBITS
            orbit = int(step // per_orbit)
            if orbit >= 1 and orbit not in samples and orbit < ORBITS:
                samples[orbit] = ({n: (rss_kb(p), fds(p)) for n, p in pids.items()}, shm())
        time.sleep(0.05)
    run.wait(1)
    ok = run.code == 0
    orbits = sorted(samples)
    rows = []
    if not orbits or orbits[0] > 2 or len(orbits) < ORBITS * 0.6:
        print(f"too few per-orbit samples: {orbits}")
        ok = False
    else:
        first, last = orbits[0], orbits[-1]
        for name in pids:
            base_rss, base_fd = samples[first][0][name]
            series = [samples[o][0][name] for o in orbits if samples[o][0][name][0] is not None]
            max_rss = max(s[0] for s in series)
            min_rss = min(s[0] for s in series)
            max_fd = max(s[1] for s in series)
            dev = max(abs(max_rss - base_rss), abs(min_rss - base_rss)) / base_rss
            good = dev <= RSS_TOL and max_fd <= base_fd
            ok &= good
            rows.append([name, f"{base_rss / 1024:.1f}", f"{series[-1][0] / 1024:.1f}", f"{max_rss / 1024:.1f}",
                         f"{100 * dev:.1f} %", base_fd, max_fd, len(series), "pass" if good else "FAIL"])
        shm_first, shm_max = samples[first][1], max(samples[o][1] for o in orbits)
        shm_ok = shm_max[0] <= shm_first[0] and shm_max[1] <= shm_first[1]
        ok &= shm_ok
        rows.append(["/dev/shm", f"{shm_first[0]} files {shm_first[1] / 2**20:.1f} MiB", "", f"{shm_max[0]} files "
                     f"{shm_max[1] / 2**20:.1f} MiB", "", "", "", len(orbits), "pass" if shm_ok else "FAIL"])
        print(f"samples at orbits {first}..{last} ({len(orbits)} of {ORBITS - 1})")
    hk = F.query(run.archive, "SELECT COUNT(*) FROM housekeeping", 0)
    complete = steps is not None and hk == steps * N
    ok &= complete
    F.table(f"Soak: {ORBITS} orbits at dt = {DT} s, N = {N}, full speed ({steps} steps, exit {run.code}, "
            f"housekeeping rows {hk}{' complete' if complete else ' INCOMPLETE'}, {run.wall:.1f} s wall)",
            ["process", "RSS after orbit 1 MiB", "RSS last MiB", "RSS max MiB", "max deviation", "fds after orbit 1",
             "fds max", "samples", "result"], rows)
    F.keep_logs_on_failure(d, ok)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

# A network of namespaces for the DDS-path faults (tests/fault, DESIGN §7), since this machine's kernel has no
# netem (CONFIG_NET_SCH_NETEM is not set: `tc qdisc add … netem` says "unknown qdisc"):
# - every role (world, ground, each spacecraft) runs in a network namespace of its own, whose only link is a
#   tun device `tun0` at 198.51.100.<k>/24 (TEST-NET-2; no default route, nothing leaves the test's namespace);
# - a user-space switch (`netsim.py switch`, below) holds every tun0 and forwards each IPv4 packet to the tun0
#   of its destination address, after netem's impairments: loss, delay, jitter, duplication and reordering,
#   and one-way cuts (every packet from one role to another dropped: Network.cut);
# - `ffsim run` is run from a copy of the ffsim binary whose sibling ffsim-world/-ground/-spacecraft are
#   wrappers that exec the real program in its role's namespace (nsenter: same pid, so `ffsim run` supervises,
#   kills and restarts as ever) with its own Fast DDS profile: UDPv4 only on its tun0 address (no SHM: between
#   processes of one host Fast DDS would otherwise carry the data over shared memory and a network fault would
#   touch discovery alone), the ffsim lease (2 s, 0.5 s announcements), unicast initial peers at every role's
#   address. `--multi-host` lets those profiles through the loopback check.
import heapq
import json
import os
import random
import select
import signal
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import faultlib as F  # noqa: E402

PREFIX = "198.51.100."
CLONE_NEWNET = 0x40000000
TUNSETIFF = 0x400454CA
IFF_TUN, IFF_NO_PI = 0x0001, 0x1000

PROFILE = """<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
 <profiles>
  <transport_descriptors>
   <transport_descriptor>
    <transport_id>tun</transport_id>
    <type>UDPv4</type>
    <interfaceWhiteList><address>{addr}</address></interfaceWhiteList>
   </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="ffsim.participant">
   <rtps>
    <useBuiltinTransports>false</useBuiltinTransports>
    <userTransports><transport_id>tun</transport_id></userTransports>
    <builtin>
     <discovery_config>
      <leaseDuration><sec>2</sec></leaseDuration>
      <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
     </discovery_config>
     <metatrafficUnicastLocatorList><locator><udpv4><address>{addr}</address></udpv4></locator></metatrafficUnicastLocatorList>
     <initialPeersList>{peers}</initialPeersList>
    </builtin>
   </rtps>
  </participant>
 </profiles>
</dds>
"""

WRAPPER = """#!/bin/bash
# {exe} in its role's network namespace with its role's profile (tests/fault/netsim.py)
args=(); role={role}; next=
for a in "$@"; do
  if [ "$next" = qos ]; then a=__QOS__; fi
  if [ "$next" = pid ] && [ "$role" = sc ]; then role=sc$a; fi
  next=
  [ "$a" = --qos ] && next=qos
  [ "$a" = --participant-id ] && next=pid
  args+=("$a")
done
ns=$(sed -n "s/^$role //p" {dir}/roles)
for i in "${{!args[@]}}"; do [ "${{args[$i]}}" = __QOS__ ] && args[$i]={dir}/$role.xml; done
exec nsenter --net=/proc/$ns/ns/net {real}/{exe} "${{args[@]}}"
"""


def sh(ns_pid, *cmd):
    subprocess.run(["nsenter", f"--net=/proc/{ns_pid}/ns/net", *cmd], check=True)


class Network:
    """One namespace per role in ROLES (world, ground, sc2, sc3, …: participant ids), a bin dir of wrappers."""

    def __init__(self, dir, roles):
        self.dir, self.roles, self.holders, self.addr, self._holders = dir, roles, {}, {}, []
        me = os.readlink("/proc/self/ns/net")
        for k, role in enumerate(roles):
            h = F.spawn(["unshare", "--net", "sleep", "infinity"], os.path.join(dir, f"ns-{role}.txt"))
            until = time.monotonic() + 5
            while os.readlink(f"/proc/{h.pid}/ns/net") == me and time.monotonic() < until:
                time.sleep(0.01)
            self.holders[role] = h.pid
            self._holders.append(h)
            self.addr[role] = PREFIX + str(10 + k)
            sh(h.pid, "ip", "link", "set", "lo", "up")
            sh(h.pid, "ip", "tuntap", "add", "dev", "tun0", "mode", "tun")
            sh(h.pid, "ip", "addr", "add", self.addr[role] + "/24", "dev", "tun0")
            sh(h.pid, "ip", "link", "set", "tun0", "up")
        with open(os.path.join(dir, "roles"), "w") as f:
            for role in roles:
                f.write(f"{role} {self.holders[role]}\n")
        peers = "".join(f"<locator><udpv4><address>{a}</address></udpv4></locator>" for a in self.addr.values())
        for role in roles:
            open(os.path.join(dir, f"{role}.xml"), "w").write(PROFILE.format(addr=self.addr[role], peers=peers))
        self.bin = os.path.join(dir, "bin")
        os.mkdir(self.bin)
        subprocess.run(["cp", os.path.join(F.BIN, "ffsim"), self.bin], check=True)
        for exe, role in (("ffsim-world", "world"), ("ffsim-ground", "ground"), ("ffsim-spacecraft", "sc")):
            p = os.path.join(self.bin, exe)
            open(p, "w").write(WRAPPER.format(exe=exe, role=role, dir=dir, real=F.BIN))
            os.chmod(p, 0o755)
        self.switch = None

    def start_switch(self, **impair):
        cfg = os.path.join(self.dir, "switch.json")
        json.dump({"holders": self.holders, "addr": self.addr, "impair": impair}, open(cfg, "w"))
        self.switch = F.spawn([sys.executable, os.path.abspath(__file__), "switch", cfg],
                              os.path.join(self.dir, "switch.txt"))
        until = time.monotonic() + 10
        while time.monotonic() < until:  # ready once every tun0 has its carrier (the switch holds it)
            if all(b"LOWER_UP" in subprocess.run(["nsenter", f"--net=/proc/{h}/ns/net", "ip", "link", "show", "tun0"],
                                                 capture_output=True).stdout for h in self.holders.values()):
                return
            time.sleep(0.05)
        raise RuntimeError("the switch did not attach every tun0")

    def stop_switch(self):
        """Its counters (packets in, dropped, duplicated, reordered, out)."""
        self.switch.send_signal(signal.SIGTERM)
        self.switch.wait(10)
        try:
            return json.load(open(os.path.join(self.dir, "switch.json") + ".stats"))
        except (OSError, ValueError):
            return {}

    def close(self):
        """Ends the switch (if still running) and the namespaces' holders: each case starts from fresh ones."""
        for p in [self.switch] + list(self._holders):
            if p is not None and p.poll() is None:
                p.kill()
                p.wait()

    def link(self, role, up):
        sh(self.holders[role], "ip", "link", "set", "tun0", "up" if up else "down")

    def cut(self, src, dst, on):
        """Drops every packet from role src to role dst (one way) while on; the switch re-reads it at once."""
        path = os.path.join(self.dir, "switch.json.cuts")
        pairs = set(open(path).read().split("\n")) - {""} if os.path.exists(path) else set()
        (pairs.add if on else pairs.discard)(f"{src} {dst}")
        with open(path + ".tmp", "w") as f:
            f.write("".join(p + "\n" for p in sorted(pairs)))
        os.replace(path + ".tmp", path)

    def qos(self):
        return os.path.join(self.dir, "world.xml")  # any existing file: each wrapper passes its role's own


def by_addr_of(cfg, role):
    return bytes(int(x) for x in cfg["addr"][role].split("."))


def switch(cfg_path):
    import ctypes

    cfg = json.load(open(cfg_path))
    imp = cfg["impair"]
    loss, delay, jitter = imp.get("loss", 0.0), imp.get("delay_ms", 0.0), imp.get("jitter_ms", 0.0)
    dup, reorder, reorder_ms = imp.get("duplicate", 0.0), imp.get("reorder", 0.0), imp.get("reorder_ms", 0.0)
    rng = random.Random(imp.get("seed", 1))
    libc = ctypes.CDLL(None, use_errno=True)
    home = os.open("/proc/self/ns/net", os.O_RDONLY)
    fds, by_addr = {}, {}
    for role, holder in cfg["holders"].items():
        ns = os.open(f"/proc/{holder}/ns/net", os.O_RDONLY)
        if libc.setns(ns, CLONE_NEWNET) != 0:
            raise OSError(ctypes.get_errno(), "setns")
        fd = os.open("/dev/net/tun", os.O_RDWR)
        import fcntl

        fcntl.ioctl(fd, TUNSETIFF, struct.pack("16sH", b"tun0", IFF_TUN | IFF_NO_PI))
        libc.setns(home, CLONE_NEWNET)
        os.close(ns)
        fds[fd] = role
        by_addr[bytes(int(x) for x in cfg["addr"][role].split("."))] = fd
    # One-way cuts ("src dst" role pairs, a line each), re-read when the file changes (Network.cut).
    cut_path, cut_mtime, cuts = cfg_path + ".cuts", None, set()
    stats = {"in": 0, "dropped": 0, "duplicated": 0, "reordered": 0, "out": 0, "unroutable": 0, "cut": 0}
    running = [True]
    signal.signal(signal.SIGTERM, lambda *_: running.__setitem__(0, False))
    queue, seq = [], 0
    while running[0]:
        now = time.monotonic()
        timeout = max(0.0, queue[0][0] - now) if queue else 0.2
        try:
            ready, _, _ = select.select(list(fds), [], [], min(timeout, 0.2))
        except InterruptedError:
            continue
        try:
            mtime = os.stat(cut_path).st_mtime_ns
        except OSError:
            mtime = None
        if mtime != cut_mtime:
            cut_mtime, cuts = mtime, set()
            if mtime is not None:
                for line in open(cut_path):
                    if line.split():
                        src, dst = line.split()
                        cuts.add((by_addr_of(cfg, src), by_addr_of(cfg, dst)))
        now = time.monotonic()
        for fd in ready:
            try:
                pkt = os.read(fd, 65536)
            except OSError:
                continue
            stats["in"] += 1
            if len(pkt) < 20 or pkt[0] >> 4 != 4:
                continue
            out = by_addr.get(pkt[16:20])
            if out is None:
                stats["unroutable"] += 1
                continue
            if (pkt[12:16], pkt[16:20]) in cuts:
                stats["cut"] += 1
                continue
            if rng.random() < loss:
                stats["dropped"] += 1
                continue
            copies = 2 if rng.random() < dup else 1
            stats["duplicated"] += copies - 1
            for _ in range(copies):
                d = delay + (rng.uniform(-jitter, jitter) if jitter else 0.0)
                if reorder and rng.random() < reorder:
                    d += reorder_ms
                    stats["reordered"] += 1
                seq += 1
                heapq.heappush(queue, (now + max(0.0, d) / 1000.0, seq, out, pkt))
        now = time.monotonic()
        while queue and queue[0][0] <= now:
            _, _, out, pkt = heapq.heappop(queue)
            try:
                os.write(out, pkt)
                stats["out"] += 1
            except OSError:
                stats["dropped"] += 1  # the link is down
    json.dump(stats, open(cfg_path + ".stats", "w"))


if __name__ == "__main__" and len(sys.argv) == 3 and sys.argv[1] == "switch":
    switch(sys.argv[2])

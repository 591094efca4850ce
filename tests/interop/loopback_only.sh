#!/usr/bin/env bash
# Proves the loopback profiles send nothing elsewhere (DESIGN §3). Run inside isolated.sh: this namespace has lo and
# a dummy interface with an address and MULTICAST (a dummy interface delivers nothing anywhere). A Fast DDS
# participant (ffsim topic echo) and a Cyclone participant (the probe) talk for 5 s; then
#   - every UDP socket of theirs is bound to 127.0.0.1 (Cyclone's receive sockets: see below),
#   - while both are alive, /proc/net/igmp shows no group joined beyond the all-hosts group the kernel joins,
#   - the dummy interface's tx_packets did not grow.
# usage: loopback_only.sh BIN_DIR
set -u
bin=$1
[ "${FFSIM_ISOLATED:-}" = 1 ] || { echo "run me through tests/support/isolated.sh"; exit 2; }
dev=ffsimveth0 peer=ffsimveth1
ip link add "$dev" type veth peer name "$peer" || exit 1
for d in "$dev" "$peer"; do sysctl -qw "net.ipv6.conf.$d.disable_ipv6=1"; done
ip addr add 198.51.100.1/24 dev "$dev"
ip link set "$dev" multicast on up
ip link set "$peer" up
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
# /proc/net/dev is this namespace's (sysfs would show the parent's): tx packets is the 10th field.
tx_packets() { awk -v d="$dev:" '$1 == d {print $10}' /proc/net/dev; }
tx_before=$(tx_packets)

"$bin/ffsim-probe-cyclone" --mode hold --type ffsim::NavState --seed 3 --domain 9 --timeout 7 >"$tmp/cyclone.out" 2>&1 &
pids+=($!)
"$bin/ffsim" topic echo ffsim/formation/nav --json --domain 9 --timeout 5 >"$tmp/echo.out" 2>"$tmp/echo.err" &
pids+=($!)
echo_pid=$!
sleep 3
# Every UDP socket of the two processes while they talk (inode → process via /proc/PID/fd).
# Fast DDS binds every socket to 127.0.0.1. Cyclone DDS 0.10.2 binds its two *receive* sockets to 0.0.0.0 whatever
# its interface setting (by design upstream: eclipse-cyclonedds issue 1923); it sends only on 127.0.0.1, which the
# tx and IGMP checks below prove. So: Fast DDS sockets on 127.0.0.1; Cyclone sockets on 127.0.0.1 or receive-only
# 0.0.0.0; no socket of either on any other address, none connected anywhere but 127.0.0.1.
sockets_of() { ls -l /proc/$1/fd 2>/dev/null | sed -n 's/.*socket:\[\([0-9]*\)\].*/\1/p' | sort -u; }
fast_inodes=$(sockets_of "$echo_pid")
cyclone_inodes=$(sockets_of "${pids[0]}")
bad=0 count=0
while read -r sl local remote st queues timers retr uid timeout inode rest; do
  [ "$sl" = "sl" ] && continue
  addr=${local%%:*} raddr=${remote%%:*}
  if echo "$fast_inodes" | grep -qx "$inode"; then who=fast
  elif echo "$cyclone_inodes" | grep -qx "$inode"; then who=cyclone
  else continue; fi
  count=$((count + 1))
  echo "$who socket $inode local $local remote $remote"
  case "$who:$addr" in
    fast:0100007F|cyclone:0100007F) ;;
    cyclone:00000000) ;;
    *) echo "  -> not allowed"; bad=1;;
  esac
  case "$raddr" in 00000000|0100007F) ;; *) echo "  -> connected off loopback"; bad=1;; esac
done < /proc/net/udp
for i in $fast_inodes $cyclone_inodes; do
  if awk -v i="$i" 'NR > 1 && $10 == i {found=1} END {exit !found}' /proc/net/udp6; then
    echo "IPv6 UDP socket $i"; bad=1
  fi
done
# Groups other than 224.0.0.1 (010000E0, joined by the kernel on every multicast interface), read while both
# participants are alive: a group is left when its socket closes, so reading after they exit would prove nothing.
alive=0
kill -0 "$echo_pid" 2>/dev/null && kill -0 "${pids[0]}" 2>/dev/null && alive=1
groups=$(awk 'NF == 4 && $1 ~ /^[0-9A-F]{8}$/ {print $1}' /proc/net/igmp | grep -v '^010000E0$' || true)
[ "$alive" = 1 ] || { echo "a participant exited before the multicast check"; bad=1; }
if [ -n "$groups" ]; then echo "multicast groups joined: $groups"; cat /proc/net/igmp; bad=1; fi
wait "$echo_pid"
echo "UDP sockets checked: $count"
[ -n "$fast_inodes" ] && [ -n "$cyclone_inodes" ] || { echo "no sockets found: the check saw nothing"; bad=1; }
tx_after=$(tx_packets)
echo "$dev tx_packets before=$tx_before after=$tx_after"
[ "$tx_after" -eq "$tx_before" ] || bad=1
samples=$(wc -l <"$tmp/echo.out")
echo "samples echoed by Fast DDS from Cyclone: $samples"
[ "$samples" -gt 0 ] || { echo "the participants did not talk"; cat "$tmp/echo.err" "$tmp/cyclone.out"; bad=1; }
exit $bad

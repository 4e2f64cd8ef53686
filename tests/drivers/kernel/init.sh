#!/bin/busybox sh
# PID 1 of the kernel-test VM: brings up vcan, runs the checks, prints CHECK lines on the
# serial console, powers off. Every check prints PASS or FAIL (SKIP only where the kernel
# refuses the operation, with the reason).
/bin/busybox --install -s /bin
export PATH=/bin:/sbin:/usr/bin:/usr/sbin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
mount -t tmpfs tmp /tmp
cd /tmp
for m in can can-raw can-dev vcan sch_tbf; do insmod /modules/$m.ko || echo "CHECK module_$m FAIL insmod"; done
IP=/usr/sbin/ip
$IP link add dev vcan0 type vcan && $IP link set vcan0 mtu 72 && $IP link set up vcan0 || echo "CHECK vcan_setup FAIL"
$IP link add dev vcan1 type vcan && $IP link set up vcan1
echo "CHECK vcan_setup PASS $(uname -r), vcan0 mtu $(cat /sys/class/net/vcan0/mtu)"

P=/probe
field() { sed -n "s/.*[ ]$2=\([^ ]*\).*/\1/p" "$1" | tail -1; }

# 1 kHz streams, classic (6 channels, 2 frames a tick) and FD (16 channels, 1 frame): every
# setpoint sent is applied in order, none lost, repeated or stale.
stream() {  # name rate seconds [fd]
  $P node socketcan:vcan0 $(($3 + 1)) $4 > node.$1 &
  n=$!
  sleep 0.3
  $P host socketcan:vcan0 $3 $2 $4 > host.$1
  wait $n
  cat host.$1 node.$1
  sent=$(field host.$1 command_frames)
  ok=1
  for k in lost repeated sequence checksum order_errors; do [ "$(field node.$1 $k)" = 0 ] || ok=0; done
  [ "$(field node.$1 accepted)" = "$sent" ] && [ "${sent:-0}" -gt 0 ] || ok=0
  if [ $ok = 1 ]; then r=PASS; else r=FAIL; fi
  echo "CHECK stream_$1 $r sent=$sent accepted=$(field node.$1 accepted) lost=$(field node.$1 lost) repeated=$(field node.$1 repeated) order_errors=$(field node.$1 order_errors) tick_lateness_us p50=$(field host.$1 p50_us) p99=$(field host.$1 p99_us) max=$(field host.$1 max_us)"
}
stream classic_1khz 1000 4
stream fd_1khz 1000 3 fd
stream classic_200hz 200 3

# The node vents within its watchdog timeout when the host process is killed.
$P node socketcan:vcan0 4 > node.kill &
n=$!
sleep 0.3
$P host socketcan:vcan0 10 1000 > /dev/null &
h=$!
sleep 1.5
kill -9 $h
wait $n
vent=$(grep -m1 '^VENT' node.kill)
after=$(echo "$vent" | sed -n 's/.*after_last_host_frame_us=\([0-9]*\).*/\1/p')
# 150 ms watchdog + 1 ms node tick + up to 9 ms for scheduling in the emulated VM
if [ -n "$after" ] && [ "$after" -le 160000 ]; then r=PASS; else r=FAIL; fi
echo "CHECK vent_on_host_kill $r $vent"

$P filters vcan0
$P errframes vcan0

# ENOBUFS: a token-bucket qdisc with a 10-frame limit on vcan1 stands for a full controller queue.
if /usr/sbin/tc qdisc add dev vcan1 root tbf rate 8kbit burst 32 limit 160; then
  $P enobufs vcan1
else
  echo "CHECK enobufs_nonblocking FAIL tc qdisc add failed"
fi

# Our candump -l lines against can-utils' candump for the same traffic, byte for byte
# (both read the kernel's timestamp of the same frame).
/usr/bin/candump -L vcan0,0:0,#FFFFFFFF > real.log &
c=$!
$P dump socketcan:vcan0 10 > ours.log &
d=$!
sleep 0.5
$P traffic socketcan:vcan0
wait $d
sleep 0.2
kill $c
wait $c 2>/dev/null
echo "--- candump -L"; cat real.log; echo "--- swimbench"; cat ours.log; echo "---"
if [ -s real.log ] && cmp -s real.log ours.log; then r=PASS; else r=FAIL; fi
echo "CHECK candump_identical $r $(wc -l < real.log) lines"

echo "KERNEL-TESTS-DONE"
poweroff -f

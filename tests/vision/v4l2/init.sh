#!/bin/busybox sh
# PID 1 of the camera VM: loads vivid (the kernel's virtual V4L2 camera) and 9p, mounts this
# machine's root read-only from the host, and runs the probe and `swimbench track` from it
# (chroot), so the real dynamically linked programs and their libraries are what is tested.
/bin/busybox --install -s /bin
export PATH=/bin:/sbin:/usr/bin:/usr/sbin
# Waits up to $1 s for the node started in the background ($node) to exit, then kills it:
# sets waited (seconds) and rc (its exit status).
await_node() {
  waited=0
  while kill -0 $node 2>/dev/null && [ $waited -lt $1 ]; do sleep 1; waited=$((waited + 1)); done
  kill -9 $node 2>/dev/null
  wait $node; rc=$?
}
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
for m in $(cat /modules/v4l2.order); do
  case $m in
    vivid) insmod /modules/vivid.ko n_devs=1 node_types=0x1 input_types=0x0 || echo "CHECK module_vivid FAIL insmod" ;;
    *) insmod /modules/$m.ko 2>/dev/null || true ;;  # some are built in on other kernels
  esac
done
[ -e /dev/video0 ] && echo "CHECK vivid_device PASS $(uname -r) $(cat /sys/class/video4linux/video0/name)" \
  || echo "CHECK vivid_device FAIL no /dev/video0"
mkdir -p /host
if mount -t 9p -o trans=virtio,version=9p2000.L,ro,cache=loose host /host; then
  mount --bind /dev /host/dev && mount -t proc proc /host/proc && mount -t sysfs sys /host/sys
  echo "CHECK host_root PASS"
  args=$(cat /args)
  set -- $args
  probe=$1 swimbench=$2 calib=$3
  export HOME=/nonexistent
  chroot /host "$probe" /dev/video0
  chroot /host "$swimbench" track /dev/video0 --width 640 --height 480 --camera-fps 30 \
    --calib "$calib" --max-frames 20 --out /dev/null > /track.out 2>&1
  echo "track exit $?"; cat /track.out
  grep -q "20 frames from /dev/video0 (camera, 640x480" /track.out && echo "CHECK track_camera PASS" \
    || echo "CHECK track_camera FAIL"
  # The camera node: JPEG frames into an LCM log file (LCM's file provider: no network in
  # here), stamped with vivid's buffer times, then tracked from that log.
  mount -t tmpfs scratch /host/mnt
  chroot /host "$swimbench" camera /dev/video0 --width 640 --height 480 --fps 30 --jpeg 80 \
    --max-frames 30 --lcm-url "file:///mnt/camera.lcm?mode=w" > /camera.out 2>&1
  echo "camera exit $?"; cat /camera.out
  grep -q "30 frames published, .*driver time stamps" /camera.out && echo "CHECK camera_node PASS" \
    || echo "CHECK camera_node FAIL"
  chroot /host "$swimbench" track lcm-log:/mnt/camera.lcm --calib "$calib" --out /dev/null \
    > /camlog.out 2>&1
  cat /camlog.out
  grep -q "30 frames from /mnt/camera.lcm: 3[0-9] events (CAMERA)" /camlog.out \
    && echo "CHECK camera_jpeg_log PASS" || echo "CHECK camera_jpeg_log FAIL"
  # vivid drops a quarter of its buffers on request: the node must count them from the gaps in
  # the time stamps, and the tracker must see exactly that many frame numbers missing. Raw and
  # grey this time.
  chroot /host v4l2-ctl -d /dev/video0 -L | grep -i dropped
  chroot /host v4l2-ctl -d /dev/video0 -c percentage_of_dropped_buffers=25
  chroot /host "$swimbench" camera /dev/video0 --width 640 --height 480 --gray \
    --max-frames 40 --lcm-url "file:///mnt/dropping.lcm?mode=w" > /dropping.out 2>&1
  cat /dropping.out
  chroot /host "$swimbench" track lcm-log:/mnt/dropping.lcm --calib "$calib" --out /dev/null \
    > /droplog.out 2>&1
  cat /droplog.out
  dropped=$(sed -n 's/.* \([0-9]*\) dropped by the camera.*/\1/p' /dropping.out | tail -1)
  if [ -n "$dropped" ] && [ "$dropped" -ge 3 ] && [ "$dropped" -le 40 ] &&
     grep -q "40 frames from /mnt/dropping.lcm: .*, $dropped frame numbers missing" /droplog.out; then
    echo "CHECK camera_drops_counted PASS $dropped dropped of 40 published"
  else
    echo "CHECK camera_drops_counted FAIL dropped=$dropped"
  fi
  # vivid's frames are colour: with --gray each raw frame is 640 x 480 bytes, not three times that.
  grep -q "mean 307200 bytes a frame" /dropping.out && echo "CHECK camera_gray PASS" \
    || echo "CHECK camera_gray FAIL"
  # A camera that streams nothing from the start (vivid dropping every buffer): each grab waits
  # for a frame that never comes, so the node must give up on time, not on a count of waits
  # (OpenCV's own wait is 10 s a grab: 31 of them were over five minutes).
  chroot /host v4l2-ctl -d /dev/video0 -c percentage_of_dropped_buffers=100
  chroot /host "$swimbench" camera /dev/video0 --width 640 --height 480 --jpeg 80 \
    --lcm-url "file:///mnt/silent.lcm?mode=w" > /silent.out 2>&1 &
  node=$!
  await_node 40
  cat /silent.out
  grep -q "stopped delivering frames after 0" /silent.out && [ $rc = 1 ] && [ $waited -le 30 ] \
    && echo "CHECK camera_silent_from_start PASS exit $rc after ${waited} s" \
    || echo "CHECK camera_silent_from_start FAIL exit $rc after ${waited} s"
  # One that streams and then stops (every buffer dropped from then on): lost 3 s after its
  # last frame, plus at most one wait.
  chroot /host v4l2-ctl -d /dev/video0 -c percentage_of_dropped_buffers=0
  chroot /host "$swimbench" camera /dev/video0 --width 640 --height 480 --jpeg 80 \
    --lcm-url "file:///mnt/stalled.lcm?mode=w" > /stalled.out 2>&1 &
  node=$!
  waited=0
  while [ "$(wc -c 2>/dev/null < /host/mnt/stalled.lcm || echo 0)" -lt 100000 ] && [ $waited -lt 60 ]; do
    sleep 0.5; waited=$((waited + 1))
  done
  chroot /host v4l2-ctl -d /dev/video0 -c percentage_of_dropped_buffers=100
  await_node 40
  cat /stalled.out
  grep -q "stopped delivering frames after [1-9]" /stalled.out && [ $rc = 1 ] && [ $waited -le 10 ] \
    && echo "CHECK camera_stalled PASS exit $rc after ${waited} s" \
    || echo "CHECK camera_stalled FAIL exit $rc after ${waited} s"
  # Last, since it takes the device away: vivid's disconnect control unplugs the camera while
  # the node streams; the node must say so and exit 1 within seconds.
  chroot /host v4l2-ctl -d /dev/video0 -c percentage_of_dropped_buffers=0
  chroot /host "$swimbench" camera /dev/video0 --width 640 --height 480 --jpeg 80 \
    --lcm-url "file:///mnt/unplugged.lcm?mode=w" > /unplugged.out 2>&1 &
  node=$!
  # Unplug only once the node streams (about five JPEG frames logged): under load its start alone
  # can take four seconds, and an unplug before its first frame is another case than this one.
  waited=0
  while [ "$(wc -c 2>/dev/null < /host/mnt/unplugged.lcm || echo 0)" -lt 100000 ] && [ $waited -lt 60 ]; do
    sleep 0.5; waited=$((waited + 1))
  done
  sleep 1
  chroot /host v4l2-ctl -d /dev/video0 -c disconnect=1
  await_node 60
  cat /unplugged.out
  grep -q "stopped delivering frames" /unplugged.out && [ $rc = 1 ] \
    && echo "CHECK camera_unplugged PASS exit $rc after ${waited} s" \
    || echo "CHECK camera_unplugged FAIL exit $rc after ${waited} s"
else
  echo "CHECK host_root FAIL 9p mount"
fi
echo CAMERA-TESTS-DONE
poweroff -f

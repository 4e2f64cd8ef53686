#!/bin/busybox sh
# PID 1 of the camera VM: loads vivid (the kernel's virtual V4L2 camera) and 9p, mounts this
# machine's root read-only from the host, and runs the probe and `swimbench track` from it
# (chroot), so the real dynamically linked programs and their libraries are what is tested.
/bin/busybox --install -s /bin
export PATH=/bin:/sbin:/usr/bin:/usr/sbin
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
else
  echo "CHECK host_root FAIL 9p mount"
fi
echo CAMERA-TESTS-DONE
poweroff -f

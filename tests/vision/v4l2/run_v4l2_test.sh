#!/usr/bin/env bash
# Live V4L2 capture on a real kernel: boots Debian's stock kernel under qemu (TCG) with the vivid
# virtual camera and this machine's root shared read-only over 9p, then runs the camera probe
# (vision's FrameSource on /dev/video0), `swimbench track /dev/video0` and the camera node
# (`swimbench camera /dev/video0 --jpeg`, into an LCM log file) inside it. Fails,
# saying what is missing, when qemu, busybox-static or the kernel and its modules
# (scripts/fetch-kernel.sh) are not there: it never passes silently.
# Usage: run_v4l2_test.sh PROBE SWIMBENCH
set -euo pipefail
probe=$(realpath "$1") swimbench=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
kernel_dir=${SWIMBENCH_KERNEL_DIR:-/var/cache/swimbench/kernel}
missing=()
command -v qemu-system-x86_64 >/dev/null || missing+=("qemu-system-x86_64 (package qemu-system-x86)")
[ -x /bin/busybox ] && file -L /bin/busybox | grep -q "statically linked" || missing+=("static /bin/busybox (package busybox-static)")
[ -f "$kernel_dir/vmlinuz" ] || missing+=("kernel image in $kernel_dir (run scripts/fetch-kernel.sh)")
[ -f "$kernel_dir/modules/v4l2.order" ] || missing+=("vivid and 9p modules in $kernel_dir (run scripts/fetch-kernel.sh)")
if [ ${#missing[@]} -gt 0 ]; then
  printf 'camera VM test cannot run, missing:\n'; printf '  %s\n' "${missing[@]}"
  exit 1
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
root=$work/root
mkdir -p "$root"/{bin,proc,sys,dev,modules}
cp /bin/busybox "$root/bin/busybox"
cp "$here/init.sh" "$root/init"
chmod +x "$root/init"
cp "$kernel_dir"/modules/*.ko "$kernel_dir"/modules/v4l2.order "$root/modules/"
# A camera calibration for the track run (what it tracks does not matter here).
"$swimbench" render --out "$work/render" --frames 1 > /dev/null
echo "$probe $swimbench $work/render/calibration.yaml" > "$root/args"
(cd "$root" && find . | /bin/busybox cpio -o -H newc 2>/dev/null | gzip -1 > "$work/initramfs.gz")

log=$work/console.log
start=$(date +%s)
timeout 300 qemu-system-x86_64 -accel tcg -m 1024 -smp 2 -nographic -no-reboot -nic none \
  -kernel "$kernel_dir/vmlinuz" -initrd "$work/initramfs.gz" \
  -virtfs local,path=/,mount_tag=host,security_model=none,readonly=on,multidevs=remap \
  -append "console=ttyS0 quiet loglevel=3 panic=-1 rdinit=/init" > "$log" 2>&1 || true
echo "VM ran $(( $(date +%s) - start )) s ($(cat "$kernel_dir/version" 2>/dev/null))"
tr -d '\r' < "$log" | grep -v '^\s*$' | grep -E -v '^\[ *[0-9.]+\]' || true
expected=(vivid_device host_root v4l2_open v4l2_format v4l2_colour_bars v4l2_timing v4l2_resize
          v4l2_exposure_refusal_reported v4l2_missing_device track_camera camera_node
          camera_jpeg_log camera_drops_counted camera_gray camera_silent_from_start
          camera_stalled camera_unplugged)
status=0
for name in "${expected[@]}"; do
  line=$(tr -d '\r' < "$log" | grep -o -m1 "CHECK $name .*" || true)
  case "$line" in
    *" PASS"*) ;;
    "") echo "MISSING: $name"; status=1 ;;
    *) status=1 ;;
  esac
done
grep -q "CHECK .* FAIL" "$log" && status=1
grep -q CAMERA-TESTS-DONE "$log" || { echo "the VM did not finish its checks"; status=1; }
[ $status = 0 ] && echo "all camera checks passed"
exit $status

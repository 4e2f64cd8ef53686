#!/usr/bin/env bash
# Boots Debian's stock kernel under qemu (TCG) with a small initramfs and runs the SocketCAN
# checks of init.sh over vcan. Fails, saying what is missing, when qemu, busybox-static,
# can-utils or the kernel (scripts/fetch-kernel.sh) are not there: it never passes silently.
set -euo pipefail
probe=$1
here=$(cd "$(dirname "$0")" && pwd)
kernel_dir=${SWIMBENCH_KERNEL_DIR:-/var/cache/swimbench/kernel}
missing=()
command -v qemu-system-x86_64 >/dev/null || missing+=("qemu-system-x86_64 (package qemu-system-x86)")
[ -x /bin/busybox ] && file -L /bin/busybox | grep -q "statically linked" || missing+=("static /bin/busybox (package busybox-static)")
[ -x /usr/bin/candump ] || missing+=("candump (package can-utils)")
[ -x /usr/sbin/tc ] && [ -x /usr/sbin/ip ] || missing+=("ip and tc (package iproute2)")
[ -f "$kernel_dir/vmlinuz" ] || missing+=("kernel image in $kernel_dir (run scripts/fetch-kernel.sh)")
if [ ${#missing[@]} -gt 0 ]; then
  printf 'kernel tests cannot run, missing:\n'; printf '  %s\n' "${missing[@]}"
  exit 1
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
root=$work/root
mkdir -p "$root"/{bin,sbin,usr/bin,usr/sbin,proc,sys,dev,tmp,modules,lib64,lib/x86_64-linux-gnu}
cp /bin/busybox "$root/bin/busybox"
cp "$here/init.sh" "$root/init"
chmod +x "$root/init"
cp "$probe" "$root/probe"
cp "$kernel_dir"/modules/*.ko "$root/modules/"
for exe in /usr/bin/candump /usr/sbin/ip /usr/sbin/tc; do
  cp "$exe" "$root$exe"
  for lib in $(ldd "$exe" | grep -o '/[^ ]*\.so[^ ]*'); do cp -n "$lib" "$root$lib" 2>/dev/null || true; done
done
(cd "$root" && find . | /bin/busybox cpio -o -H newc 2>/dev/null | gzip -1 > "$work/initramfs.gz")

log=$work/console.log
start=$(date +%s)
timeout 170 qemu-system-x86_64 -accel tcg -m 512 -smp 2 -nographic -no-reboot -nic none \
  -kernel "$kernel_dir/vmlinuz" -initrd "$work/initramfs.gz" \
  -append "console=ttyS0 quiet loglevel=3 panic=-1 rdinit=/init" > "$log" 2>&1 || true
echo "VM ran $(( $(date +%s) - start )) s ($(cat "$kernel_dir/version" 2>/dev/null))"
tr -d '\r' < "$log" | grep -v '^\s*$' | grep -E -v '^\[ *[0-9.]+\]' || true
expected=(vcan_setup stream_classic_1khz stream_fd_1khz stream_classic_200hz vent_on_host_kill
          kernel_filters receive_timestamps error_frames enobufs_nonblocking candump_identical)
status=0
for name in "${expected[@]}"; do
  line=$(tr -d '\r' < "$log" | grep -o -m1 "CHECK $name .*" || true)
  case "$line" in
    *" PASS"*) ;;
    *" SKIP"*) [ "$name" = error_frames ] || { echo "not allowed to skip: $name"; status=1; } ;;
    "") echo "MISSING: $name"; status=1 ;;
    *) status=1 ;;
  esac
done
grep -q "CHECK .* FAIL" "$log" && status=1
grep -q KERNEL-TESTS-DONE "$log" || { echo "the VM did not finish its checks"; status=1; }
[ $status = 0 ] && echo "all kernel checks passed"
exit $status

#!/usr/bin/env bash
# Fetches Debian's stock kernel (the package linux-image-amd64 points to) and extracts the kernel
# image and the CAN modules the kernel tests boot under qemu, into a cache outside the repository:
#   ${SWIMBENCH_KERNEL_DIR:-/var/cache/swimbench/kernel}/{vmlinuz,modules/*.ko,version}
# The kernel is not installed on this machine: nothing here touches /boot or the boot loader.
set -euo pipefail

dir=${SWIMBENCH_KERNEL_DIR:-/var/cache/swimbench/kernel}
modules=(kernel/net/can/can.ko kernel/net/can/can-raw.ko kernel/drivers/net/can/dev/can-dev.ko
         kernel/drivers/net/can/vcan.ko kernel/net/sched/sch_tbf.ko)

package=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/^ *Depends: \(linux-image-[^ ]*\)$/\1/p' | head -1)
if [ -z "$package" ]; then
  echo "fetch-kernel: cannot resolve linux-image-amd64 (run apt-get update?)" >&2
  exit 1
fi
if [ -f "$dir/version" ] && [ "$(cat "$dir/version")" = "$package" ]; then
  echo "fetch-kernel: $package already in $dir"
  exit 0
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get download "$package" >/dev/null 2>&1) || {
  echo "fetch-kernel: apt-get download $package failed" >&2
  exit 1
}
dpkg-deb -x "$work"/"$package"_*.deb "$work/root"
release=${package#linux-image-}
mkdir -p "$dir/modules"
cp "$work/root/boot/vmlinuz-$release" "$dir/vmlinuz"
for m in "${modules[@]}"; do
  src="$work/root/lib/modules/$release/$m"
  if [ -f "$src.xz" ]; then xz -dc "$src.xz" > "$dir/modules/$(basename "$m")";
  else cp "$src" "$dir/modules/"; fi
done
echo "$package" > "$dir/version"
echo "fetch-kernel: $package -> $dir"

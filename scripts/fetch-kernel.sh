#!/usr/bin/env bash
# Fetches Debian's stock kernel (the package linux-image-amd64 points to) and extracts the kernel
# image and the modules the VM tests load, into a cache outside the repository:
#   ${SWIMBENCH_KERNEL_DIR:-/var/cache/swimbench/kernel}/{vmlinuz,modules/*.ko,modules/*.order,version}
# The CAN tests load can, can-raw, can-dev, vcan and sch_tbf; the camera test loads vivid (the
# kernel's virtual V4L2 camera) and 9p over virtio (to see this machine's files). Each *.order
# file lists one set's modules with their dependencies first (read from the modules' own
# `depends=` fields, as modprobe would). Nothing here touches /boot or the boot loader.
set -euo pipefail

dir=${SWIMBENCH_KERNEL_DIR:-/var/cache/swimbench/kernel}
declare -A sets=([can]="can can-raw can-dev vcan sch_tbf" [v4l2]="vivid virtio_pci 9pnet_virtio 9p")
layout=2  # bump when the sets change, so that an older cache is refreshed

package=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/^ *Depends: \(linux-image-[^ ]*\)$/\1/p' | head -1)
if [ -z "$package" ]; then
  echo "fetch-kernel: cannot resolve linux-image-amd64 (run apt-get update?)" >&2
  exit 1
fi
if [ -f "$dir/version" ] && [ "$(cat "$dir/version")" = "$package layout $layout" ]; then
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
tree=$work/root/lib/modules/$release/kernel
rm -rf "$dir/modules"
mkdir -p "$dir/modules"
cp "$work/root/boot/vmlinuz-$release" "$dir/vmlinuz"

module_file() {  # NAME -> path of NAME.ko (or .ko.xz) in the tree; - and _ are the same
  local f
  f=$(find "$tree" \( -name "$1.ko" -o -name "$1.ko.xz" -o -name "${1//_/-}.ko" -o -name "${1//_/-}.ko.xz" \
        -o -name "${1//-/_}.ko" -o -name "${1//-/_}.ko.xz" \) | head -1)
  [ -n "$f" ] || { echo "fetch-kernel: module $1 not in $package" >&2; exit 1; }
  echo "$f"
}
extract() {  # NAME -> $dir/modules/NAME.ko (decompressed)
  local f name=$1
  f=$(module_file "$name")
  case "$f" in
    *.xz) xz -dc "$f" > "$dir/modules/$(basename "${f%.xz}")" ;;
    *) cp "$f" "$dir/modules/" ;;
  esac
  basename "${f%.xz}" .ko
}
declare -A done_=()
resolve() {  # NAME: its dependencies, then itself, onto $order
  local name=$1 file deps d
  [ -n "${done_[$name]:-}" ] && return 0
  done_[$name]=1
  file=$(extract "$name")
  deps=$(grep -a -o 'depends=[^[:cntrl:]]*' "$dir/modules/$file.ko" | head -1 | cut -d= -f2 | tr , ' ')
  for d in $deps; do resolve "$d"; done
  order+=("$file")
}
for set in "${!sets[@]}"; do
  order=()
  done_=()
  for m in ${sets[$set]}; do resolve "$m"; done
  printf '%s\n' "${order[@]}" > "$dir/modules/$set.order"
done
echo "$package layout $layout" > "$dir/version"
echo "fetch-kernel: $package -> $dir ($(ls "$dir/modules" | grep -c '\.ko$') modules)"

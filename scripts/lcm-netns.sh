# Sourced (after `exec unshare -n ...`) by the scripts that run nodes in a network namespace of
# their own: loopback up with multicast and a multicast route, the LCM provider, a scratch folder
# $dir, and a trap so that no node outlives the script (ctest would wait on their output).
ip link set lo up
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo
# ttl=0 keeps every packet on the machine; a 4 MB receive buffer (this kernel's rmem_max), since a
# 640x480 camera frame is five 64 kB fragments.
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"
dir=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$dir"' EXIT

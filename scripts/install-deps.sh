#!/usr/bin/env bash
# Installs the Debian 12 packages swimbench needs, only those that are missing.
# Run as root (or with sudo). Safe to run again.
set -euo pipefail

packages=(
  cmake ninja-build g++ ccache pkg-config git
  libeigen3-dev        # linear algebra
  nlohmann-json3-dev   # gait files and --json output
  libcli11-dev         # command line
  libnlopt-cxx-dev     # co-optimisation
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev  # figures
  libopencv-calib3d-dev libopencv-videoio-dev libopencv-highgui-dev libopencv-contrib-dev  # vision
  liblcm-dev liblcm-bin libglib2.0-dev  # LCM messaging (lcm-gen, lcm-logger); glib for pkg-config lcm
  default-jdk-headless liblcm-java libjchart2d-java  # the Java types and lcm-spy (scripts/lcm-spy.sh)
  xvfb xauth           # lcm-spy's window is checked on a virtual display
  libcpp-httplib-dev   # the operator page's HTTP server (swimbench monitor)
  libyaml-cpp-dev      # the plant's configuration
  libsqlite3-dev sqlite3  # the trial store (sqlite3: to read it by hand)
  python3              # generated LCM modules decode logs in lab scripts (and a test)
  python3-dev pybind11-dev python3-numpy  # the Python module (docs/python.md)
  python3-pytest python3-pandas python3-matplotlib  # its tests, trials_frame, examples/analysis.py
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-format
  clang libclang-rt-14-dev  # libFuzzer targets for the CAN decoders
  # kernel tests: Debian's kernel under qemu, with busybox, can-utils' candump, ip and tc
  qemu-system-x86 busybox-static can-utils iproute2 file
  v4l-utils            # v4l2-ctl: the camera VM test makes vivid drop frames
  chromium             # `swimbench report` is checked in a real browser (headless screenshot)
  hyperfine            # scripts/bench-startup.sh: whole-process start-up timings
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The kernel the SocketCAN tests boot (extracted to a cache, not installed).
$SUDO bash "$(dirname "$0")/fetch-kernel.sh"

# The browser test of the operator page drives Debian's Chromium with puppeteer-core, from the
# npm registry at the version package-lock.json pins (it downloads no browser). Node.js and npm
# from Debian where the machine has no Node.js of its own.
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
fi
browser_tests="$(cd "$(dirname "$0")/.." && pwd)/tests/bench/browser"
if [ ! -d "$browser_tests/node_modules/puppeteer-core" ]; then
  PUPPETEER_SKIP_DOWNLOAD=1 npm ci --prefix "$browser_tests" --no-audit --no-fund --loglevel=error
fi

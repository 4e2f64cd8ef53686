#!/usr/bin/env bash
# Debian's lcm-spy with swimbench's message types, so that it decodes every channel.
#
#   scripts/lcm-spy.sh [--build DIR] [lcm-spy options, e.g. --lcm-url URL]
#
# DIR is the build folder holding lcmtypes/swimbench_lcm.jar (default build/release). Debian 12's
# own /usr/bin/lcm-spy passes -Xincgc, which OpenJDK 17 refuses; this starts the same class
# without it. Needs the packages liblcm-java and libjchart2d-java (scripts/install-deps.sh).
set -euo pipefail
build="$(dirname "$0")/../build/release"
if [ "${1:-}" = --build ]; then
  build=$2
  shift 2
fi
jar="$build/lcmtypes/swimbench_lcm.jar"
[ -f "$jar" ] || { echo "lcm-spy.sh: no $jar (build first, or give --build DIR)" >&2; exit 2; }
for j in /usr/share/java/lcm.jar /usr/share/java/jchart2d.jar; do
  [ -f "$j" ] || { echo "lcm-spy.sh: no $j (scripts/install-deps.sh installs it)" >&2; exit 2; }
done
exec java -Djava.net.preferIPv4Stack=true -Xmx128m -Xms64m -ea \
  -cp "/usr/share/java/lcm.jar:/usr/share/java/jchart2d.jar:$jar" lcm.spy.Spy "$@"

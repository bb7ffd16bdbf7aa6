# Sourced by start_sim and run_tests: installs what is missing from Debian 12's own archive (ROS 1 is
# packaged there: no /opt/ros, no rosdep), then builds romeo in Release in the git-ignored workspace
# .ws/ inside the checkout (build tree .ws/build, devel space .ws/devel). Idempotent: no apt call when
# everything is installed, an incremental build otherwise.

ROMEO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ROMEO_WS="$ROMEO_ROOT/.ws"
# pyenv's python3 comes first on PATH on some machines and lacks catkin_pkg.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"

ROMEO_DEBS=(
  build-essential cmake catkin ros-base-dev
  libnodeletlib-dev libnodelet-dev libnodeletlib-tools pluginlib-dev
  libtf2-ros-dev libtf2-geometry-msgs-dev libtf2-eigen-dev tf2-tools
  libstd-msgs-dev libstd-srvs-dev libgeometry-msgs-dev libnav-msgs-dev libsensor-msgs-dev libvisualization-msgs-dev
  libros-rosgraph-msgs-dev libdiagnostic-updater-dev libdiagnostic-msgs-dev python3-diagnostic-msgs
  python3-std-msgs python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-visualization-msgs
  # the lockstep's rospy tests and participants (romeo.lockstep): /sim_clock/start, /clock, /rosout
  python3-std-srvs python3-rosgraph-msgs
  liburdf-dev ros-robot-state-publisher liburdfdom-tools
  liboctomap-dev octomap-tools libeigen3-dev libgeographiclib-dev libyaml-cpp-dev libpng-dev librandom123-dev
  librostest-dev python3-rostest libgtest-dev libgmock-dev rosbash
  # rviz and its screenshot check (scripts/screenshot_check): Xvfb, software OpenGL, ImageMagick;
  # rospy and PyYAML drive the check.
  rviz xvfb xauth libgl1-mesa-dri imagemagick python3-rospy python3-yaml
  # the scenario runner's report pictures (src/romeo/scenario/report.py)
  python3-matplotlib
  # Clients not written here, in the tests: MRPT's CSickLaserSerial, CGyroKVHDSP3000 and CGPSInterface
  # and gpsd on the emulated lines (test_mrpt_sick, test_mrpt_gyro, test_gps_mrpt, test_gps_gpsd);
  # pynmea2 decodes the NMEA corpus (test/nmea_corpus_check) independently of our parser.
  gpsd gpsd-clients libmrpt-hwdrivers-dev python3-nmea2
)

romeo_install_debs() {
  local missing=()
  local p
  for p in "${ROMEO_DEBS[@]}"; do
    dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null | grep -q '^ii' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "romeo: installing ${#missing[@]} Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  # No fsync per file while unpacking (dpkg's --force-unsafe-io): a fresh machine installs about 1.5 GB
  # here, and a crash mid-install means reinstalling anyway.
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends -o Dpkg::Options::=--force-unsafe-io "${missing[@]}"
  case " ${missing[*]} " in *" gpsd "*) romeo_quiet_gpsd "${sudo[@]}" ;; esac
}

# Debian's gpsd starts a system daemon (socket 127.0.0.1:2947) and hands hot-plugged USB serial adapters
# (CP210x, PL2303, ...) to it. The tests start their own gpsd on their own port; on the vehicle those
# adapters carry the devices' lines, which gpsd would probe by writing to them. When this script is what
# installs gpsd, it turns both off. Arguments: the sudo prefix, if any.
romeo_quiet_gpsd() {
  if [ -f /etc/default/gpsd ]; then
    "$@" sed -i 's/^USBAUTO=.*/USBAUTO="false"/' /etc/default/gpsd
  fi
  if [ -d /run/systemd/system ]; then
    "$@" systemctl disable --now gpsd.socket gpsd.service >/dev/null 2>&1 || true
  fi
  echo "romeo: gpsd's system service and USB hot-plugging turned off (USBAUTO=\"false\" in /etc/default/gpsd)"
}

romeo_build() {
  # The package is built on its own (as catkin_make_isolated does), straight from the checkout: no
  # src/ symlink back into the checkout, so rosrun's and rospack's crawls meet no file-system loop.
  if [ ! -f "$ROMEO_WS/build/CMakeCache.txt" ]; then
    # catkin caches the test environment at the first configure and lists only folders that exist
    # then: without this one, tests run with an empty PYTHONPATH and cannot import romeo.msg.
    mkdir -p "$ROMEO_WS/devel/lib/python3/dist-packages"
    cmake -S "$ROMEO_ROOT" -B "$ROMEO_WS/build" \
      -DCATKIN_DEVEL_PREFIX="$ROMEO_WS/devel" -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON \
      -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
  fi
  cmake --build "$ROMEO_WS/build" -- -j"$(nproc)"
  # setup.bash reads unset variables; it must not run under `set -u`.
  set +u
  # shellcheck disable=SC1091
  source "$ROMEO_WS/devel/setup.bash"
}

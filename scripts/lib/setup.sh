# Shared by scripts/demo, scripts/test and scripts/record_bag: install what is missing, then build.
# Sourced, not run. Everything happens relative to the repository root.

FM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
FM_BUILD="${FM_BUILD:-$FM_ROOT/build}"
# Debian's python has catkin_pkg; a pyenv/venv python3 earlier on PATH does not.
export PATH="/usr/bin:$PATH"

fm_log() { printf '[fleet_mapping] %s\n' "$*" >&2; }

# Packages from scripts/debian-packages.txt that dpkg does not report as installed.
fm_missing_packages() {
  local pkg
  for pkg in $(grep -v '^\s*#' "$FM_ROOT/scripts/debian-packages.txt"); do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || echo "$pkg"
  done
}

# Install the missing Debian packages (sudo when not root).
fm_install_deps() {
  local missing sudo=""
  missing="$(fm_missing_packages | tr '\n' ' ')"
  [ -z "${missing// /}" ] && return 0
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  fm_log "installing Debian packages: $missing"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing
}

# Configure (Release unless told otherwise) and build the package standalone into build/.
fm_build() {
  local jobs
  jobs="${FM_JOBS:-$(nproc)}"
  cmake -S "$FM_ROOT" -B "$FM_BUILD" -DCMAKE_BUILD_TYPE="${FM_BUILD_TYPE:-Release}" \
    -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING="${FM_TESTING:-ON}" >/dev/null
  cmake --build "$FM_BUILD" -- -j"$jobs" "$@"
}

# Make the built package visible to rosrun/roslaunch.
fm_source_devel() {
  # shellcheck disable=SC1091
  set +u
  source "$FM_BUILD/devel/setup.bash"
  set -u
}

# ROS settings for runs on this machine only: logs under build/, and a hostname that always resolves
# (ROS otherwise advertises the machine's hostname, which a fresh or containerised machine may not resolve).
fm_local_ros_env() {
  export ROS_HOME="${ROS_HOME:-$FM_BUILD/ros_home}"
  export ROS_LOG_DIR="${ROS_LOG_DIR:-$FM_BUILD/ros_log}"
  [ -n "${ROS_IP:-}" ] || export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
}

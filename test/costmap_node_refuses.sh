#!/usr/bin/env bash
# costmap_node refuses a bad configuration at start, with a reason, and exits 1: an unknown plugin type (named, with
# the layers there are) and a malformed footprint. Arg: the build directory.
set -eo pipefail
build=$(cd "$1" && pwd)
source "$(dirname "$0")/helpers/roscore.sh"
node="$build/devel/lib/fleet_mapping/costmap_node"
failed=0
# expect NAME WANT...: the node exits 1 and its output holds every WANT.
expect() {
  local name=$1; shift
  local out status=0
  out=$(timeout 20 "$node" __name:=costmap 2>&1) || status=$?
  for want in "$@"; do
    if [ "$status" -ne 1 ] || ! grep -qF -- "$want" <<<"$out"; then
      echo "FAIL $name: exit $status, wanted '$want' in:"; echo "$out"; failed=1; return
    fi
  done
  echo "ok   $name: exit 1, $(grep -F -- "$1" <<<"$out" | head -1 | cut -c1-160)"
}
rosparam set /costmap/robot_radius 0.2
rosparam set /costmap/plugins '[{name: static_layer, type: "fleet_mapping::StaticLayer"}, {name: mine, type: "my::NoSuchLayer"}]'
expect "unknown plugin type" "my::NoSuchLayer" "fleet_mapping::StaticLayer" "fleet_mapping::InflationLayer"
rosparam set /costmap/plugins '[{name: static_layer, type: "fleet_mapping::StaticLayer"}]'
rosparam delete /costmap/robot_radius
rosparam set /costmap/footprint '[[0.2, 0.1], [0.2]]'
expect "malformed footprint" "~footprint"
exit $failed

#!/usr/bin/env bash
# A third party's costmap layer (examples/fm_example_layer), built on its own against this build's devel space and
# loaded by fleet_mapping's costmap_node through pluginlib: fleet_mapping is not rebuilt. Arg: the build directory.
set -eo pipefail
build=$(cd "$1" && pwd)
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export PATH=/usr/bin:$PATH
source "$build/devel/setup.bash"
out="$build/fm_example_layer"
cmake -S "$root/examples/fm_example_layer" -B "$out" -DPYTHON_EXECUTABLE=/usr/bin/python3 >"$out.log" 2>&1 ||
  { cat "$out.log"; exit 1; }
cmake --build "$out" >>"$out.log" 2>&1 || { cat "$out.log"; exit 1; }
source "$out/devel/setup.bash"
rostest fm_example_layer keep_out.test

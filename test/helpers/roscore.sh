# Sourced by the shell tests: the build's environment and a roscore of their own on a random port, stopped on exit.
# Needs $build (the build directory).
export PATH=/usr/bin:$PATH
source "$build/devel/setup.bash"
port=$(( 20000 + RANDOM % 20000 ))
export ROS_MASTER_URI="http://localhost:$port"
roscore -p "$port" >/dev/null 2>&1 &
core=$!
trap 'kill $core 2>/dev/null; wait $core 2>/dev/null || true' EXIT
for _ in $(seq 50); do rosparam list >/dev/null 2>&1 && break; sleep 0.2; done

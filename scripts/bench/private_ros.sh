# Sourced by benchmark groups that need ROS: a private roscore on a free port, a temporary
# directory in $dir, and cleanup of both (and of every background job) on exit.
dir=$(mktemp -d)
port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI=http://localhost:$port
cleanup() { kill $(jobs -p) 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$dir"; }
trap cleanup EXIT
roscore -p "$port" > "$dir/roscore.log" 2>&1 &
until rosnode list > /dev/null 2>&1; do sleep 0.2; done

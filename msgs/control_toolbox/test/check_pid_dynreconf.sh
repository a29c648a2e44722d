#!/usr/bin/env bash
# Proof that control_toolbox.cfg.ParametersConfig works with dynamic_reconfigure here:
# a roscore of our own on 127.0.0.1 and a random port, a Server(ParametersConfig, namespace=/x/pid),
# then `rosrun dynamic_reconfigure dynparam get/set` against it. Exit 0 when p changes to 5.0.
# Run in a `source env.sh` shell:  bash msgs/control_toolbox/test/check_pid_dynreconf.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
port=$((20000 + RANDOM % 30000))
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1
out=$(mktemp -d)  # roscore and server output
ns=/x/pid
core_pid="" server_pid=""
cleanup() {
  [[ -n $server_pid ]] && kill "$server_pid" 2>/dev/null || true
  [[ -n $core_pid ]] && kill "$core_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT

roscore -p "$port" >"$out/roscore.out" 2>&1 & core_pid=$!
for _ in $(seq 100); do rosparam get /run_id >/dev/null 2>&1 && break; sleep 0.1; done
python3 "$here/pid_server.py" "$ns" >"$out/pid_server.out" 2>&1 & server_pid=$!
for _ in $(seq 100); do rosservice list 2>/dev/null | grep -qx "$ns/set_parameters" && break; sleep 0.1; done

get_p() { rosrun dynamic_reconfigure dynparam get "$ns" 2>/dev/null | python3 -c "import ast,sys; print(ast.literal_eval(sys.stdin.read())['p'])"; }
before=$(get_p)
rosrun dynamic_reconfigure dynparam set "$ns" p 5.0 2>/dev/null
after=$(get_p)
param=$(rosparam get "$ns/p")
echo "dynparam get $ns p: before $before, after set p 5.0: $after (param server: $param)"
[[ $before == 10.0 && $after == 5.0 && $param == 5.0 ]]

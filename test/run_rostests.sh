#!/usr/bin/env bash
# Run every test/ros/*.test with rostest (own master on a random port, loopback), collect results.
# ROSTEST_JOBS (default 2) tests run at a time, the slowest of the last run first (in a fresh
# checkout, of test/ros/seconds.txt); a test named in EXCLUSIVE runs with nothing beside it, and
# two tests named in RENDERING never run side by side. ROSTEST_ONLY=<name> runs one.
set -uo pipefail
cd "$(dirname "$0")/.."
export ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_HOME="$PWD/build/.ros_home"
results="$PWD/build/test_results"
logs="$PWD/build/test_logs"
mkdir -p "$results" "$logs"   # each test overwrites its own files: runs may overlap
# No test is run twice: a rostest that fails, fails the suite. The behaviour tests (walk_sim,
# turn_base_sim, fall_recovery_sim, jump_sim, bench_walk_ros) step the paused world with
# /gazebo/step_physics and repeat bit for bit. One test stays timing-dependent: course_mover_sim
# runs the course's own script unchanged in its own process (it paces itself with rospy.Rate and
# reacts to joint_states as they come; nothing can step it), against a world at 3x real time and
# within a wall-time budget, so its timing depends on the machine's load: it runs alone. Its first
# failure is printed below like any other.
EXCLUSIVE=" course_mover_sim "
# Tests that draw with the CPU (rviz and Chromium on Mesa's llvmpipe, the demo's TinyRenderer
# frames in one worker per core): two of them side by side took 116 + 29 s where each alone took
# 28 + 10 s (variant_screenshots, urdf_visualize), so each runs beside a test that does not draw.
RENDERING=" urdf_visualize variant_screenshots joint_state_publisher_gui web_view demo_pictures "
jobs_max=${ROSTEST_JOBS:-2}
shopt -s nullglob
tests=(test/ros/*.test)
[[ -n "${ROSTEST_ONLY:-}" ]] && tests=(test/ros/${ROSTEST_ONLY}.test)
times="$results/rostest_seconds.txt"   # "wall-s name cpu-s" per test, from the last run
order=$times; [[ -f $order ]] || order=test/ros/seconds.txt   # a quiet run's, for a fresh checkout
names=()   # slowest first by the last run's wall seconds (new tests first), else by name
while read -r _ name; do names+=("$name"); done < <(
  for t in "${tests[@]}"; do
    name=$(basename "$t" .test)
    echo "$(awk -v n="$name" '$2 == n {print $1}' "$order" 2>/dev/null | head -1 || true) $name"
  done | awk '{print ($2 == "" ? 999999 " " $1 : $0)}' | sort -k1,1nr -k2,2)
: >"$times.new"
passed=0; failed=0; failed_names=()

cpu_ticks() {  # ticks=CPU (user + system, clock ticks) of this shell's finished children
  local stat; read -r -a stat <"/proc/$BASHPID/stat"; ticks=$((stat[15] + stat[16]))
}
run_one() {  # rostest says SUCCESS with "TESTS: 0" when the test node never reported: a failure
  timeout 600 rostest --results-base-dir "$results" my_gurdy_description "$1.test" >"$logs/$1.log" 2>&1 \
    && ! grep -q 'TESTS: 0$' "$logs/$1.log"
}
job() {  # one test in a background shell; its outcome in $logs/$1.status: rc wall-s cpu-s
  local name=$1 start=$SECONDS ticks ticks0 rc=0
  cpu_ticks; ticks0=$ticks
  run_one "$name" || rc=1
  cpu_ticks
  echo "$rc $((SECONDS - start)) $(awk -v t=$((ticks - ticks0)) -v hz="$(getconf CLK_TCK)" \
    'BEGIN {printf "%.0f", t / hz}')" >"$logs/$name.status"
}
report() {  # print a finished test's outcome
  local name=$1 rc wall cpu
  read -r rc wall cpu <"$logs/$name.status"
  echo "-- rostest $name ($wall s wall, $cpu s CPU)"
  echo "$wall $name $cpu" >>"$times.new"
  if [[ $rc == 0 ]]; then
    passed=$((passed+1)); grep -E '^ \* RESULT|SUMMARY|TESTS' "$logs/$name.log" | tail -3
  else
    failed=$((failed+1)); failed_names+=("$name")
    echo "   FAILED (log: build/test_logs/$name.log); first failure:"
    grep -m1 -A12 -E '\[(FAILURE|ERROR)\]|FAILURE!|^Traceback' "$logs/$name.log" | sed 's/^/   | /'
    tail -20 "$logs/$name.log" | sed 's/^/   : /'
  fi
}

suite_start=$SECONDS
declare -A running=()   # pid -> name
reap() {  # wait for one running test to finish and report it
  local pid
  wait -n "${!running[@]}"
  for pid in "${!running[@]}"; do
    if ! kill -0 "$pid" 2>/dev/null; then
      wait "$pid" 2>/dev/null; report "${running[$pid]}"; unset "running[$pid]"
    fi
  done
}
# Tests that need a file beside the checkout: skipped, with the reason, where it is absent.
declare -A needs=([course_mover_sim]=../shared/course/course_joint_mover.py)
skipped=(); pending=()
for name in "${names[@]}"; do
  if [[ -n "${needs[$name]:-}" && ! -f "${needs[$name]}" ]]; then
    echo "-- rostest $name: skipped: ${needs[$name]} is not beside this checkout"
    skipped+=("$name")
  else
    pending+=("$name")
  fi
done
rendering_runs() {
  local pid
  for pid in "${!running[@]}"; do [[ $RENDERING == *" ${running[$pid]} "* ]] && return 0; done
  return 1
}
while ((${#pending[@]})); do
  while ((${#running[@]} >= jobs_max)); do reap; done
  pick=-1   # the first pending test that may start now
  for i in "${!pending[@]}"; do
    [[ $RENDERING == *" ${pending[$i]} "* ]] && rendering_runs && continue
    pick=$i; break
  done
  if ((pick < 0)); then reap; continue; fi
  name=${pending[$pick]}; unset "pending[$pick]"; pending=("${pending[@]}")
  if [[ $EXCLUSIVE == *" $name "* ]]; then
    while ((${#running[@]})); do reap; done
    job "$name"; report "$name"
    continue
  fi
  job "$name" & running[$!]=$name
done
while ((${#running[@]})); do reap; done
echo "rostest wall time: $((SECONDS-suite_start)) s ($jobs_max at a time)"
echo "per rostest, wall s / CPU s: $(sort -rn "$times.new" | awk '{printf "%s %s/%s, ", $2, $1, $3}')"
# the tests not run this time keep their last figures
awk 'NR == FNR {seen[$2] = 1; print; next} !($2 in seen)' "$times.new" "$times" 2>/dev/null >"$times.tmp"
mv "$times.tmp" "$times"; rm -f "$times.new"
echo "rostest: $passed passed, $failed failed, ${#skipped[@]} skipped${skipped:+ (${skipped[*]})}"
((failed == 0)) || { echo "failed: ${failed_names[*]}"; exit 1; }

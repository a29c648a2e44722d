#!/usr/bin/env bash
# Run every test/ros/*.test with rostest (own master on a random port, loopback), collect results.
set -uo pipefail
cd "$(dirname "$0")/.."
export ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_HOME="$PWD/build/.ros_home"
results="$PWD/build/test_results"
logs="$PWD/build/test_logs"
mkdir -p "$results" "$logs"   # each test overwrites its own files: runs may overlap
shopt -s nullglob
tests=(test/ros/*.test)
[[ -n "${ROSTEST_ONLY:-}" ]] && tests=(test/ros/${ROSTEST_ONLY}.test)
passed=0; failed=0; failed_names=()
# No test is run twice: a rostest that fails, fails the suite. The behaviour tests (walk_sim,
# turn_base_sim, fall_recovery_sim, jump_sim, bench_walk_ros) step the paused world with
# /gazebo/step_physics and repeat bit for bit. One test stays timing-dependent: course_mover_sim
# runs the course's own script unchanged in its own process (it paces itself with rospy.Rate and
# reacts to joint_states as they come; nothing can step it), against a world at 3x real time and
# within a wall-time budget, so its timing depends on the machine's load. Its first failure is
# printed below like any other.
run_one() {  # rostest says SUCCESS with "TESTS: 0" when the test node never reported: a failure
  timeout 600 rostest --results-base-dir "$results" my_gurdy_description "$1.test" >"$logs/$1.log" 2>&1 \
    && ! grep -q 'TESTS: 0$' "$logs/$1.log"
}
times="$results/rostest_seconds.txt"; : >"$times"   # wall seconds per test, slowest first at the end
suite_start=$SECONDS
for t in "${tests[@]}"; do
  name=$(basename "$t" .test)
  echo "-- rostest $name"
  test_start=$SECONDS
  if run_one "$name"; then
    passed=$((passed+1)); grep -E '^ \* RESULT|SUMMARY|TESTS' "$logs/$name.log" | tail -3
  else
    failed=$((failed+1)); failed_names+=("$name")
    echo "   FAILED (log: build/test_logs/$name.log); first failure:"
    grep -m1 -A12 -E '\[(FAILURE|ERROR)\]|FAILURE!|^Traceback' "$logs/$name.log" | sed 's/^/   | /'
    tail -20 "$logs/$name.log" | sed 's/^/   : /'
  fi
  echo "$((SECONDS-test_start)) $name" >>"$times"; echo "   ($((SECONDS-test_start)) s wall)"
done
echo "rostest wall time: $((SECONDS-suite_start)) s; slowest: $(sort -rn "$times" | head -5 | awk '{printf "%s %ss, ", $2, $1}')"
echo "rostest: $passed passed, $failed failed"
((failed == 0)) || { echo "failed: ${failed_names[*]}"; exit 1; }

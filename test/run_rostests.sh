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
for t in "${tests[@]}"; do
  name=$(basename "$t" .test)
  echo "-- rostest $name"
  # rostest says SUCCESS with "TESTS: 0" when the test node never reported: count that as failed
  if timeout 600 rostest --results-base-dir "$results" my_gurdy_description "$(basename "$t")" >"$logs/$name.log" 2>&1 \
      && ! grep -q 'TESTS: 0$' "$logs/$name.log"; then
    passed=$((passed+1)); grep -E '^ \* RESULT|SUMMARY|TESTS' "$logs/$name.log" | tail -3
  else
    failed=$((failed+1)); failed_names+=("$name"); tail -40 "$logs/$name.log"
  fi
done
echo "rostest: $passed passed, $failed failed"
((failed == 0)) || { echo "failed: ${failed_names[*]}"; exit 1; }

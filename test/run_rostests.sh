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
passed=0; failed=0; failed_names=(); flaky=()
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
    # Physics driven from other processes has timing jitter: one more run, reported as flaky.
    cp "$logs/$name.log" "$logs/$name.first.log"
    echo "   failed once (log: build/test_logs/$name.first.log); running it again"
    grep -A1 '\[FAILURE\]\|\[ERROR\]' "$logs/$name.first.log" | head -6 | sed 's/^/   | /' 
    if run_one "$name"; then
      passed=$((passed+1)); flaky+=("$name"); echo "   passed on the second run: FLAKY"
    else
      failed=$((failed+1)); failed_names+=("$name"); tail -40 "$logs/$name.log"
    fi
  fi
  echo "$((SECONDS-test_start)) $name" >>"$times"; echo "   ($((SECONDS-test_start)) s wall)"
done
echo "rostest wall time: $((SECONDS-suite_start)) s; slowest: $(sort -rn "$times" | head -5 | awk '{printf "%s %ss, ", $2, $1}')"
((${#flaky[@]} == 0)) || echo "flaky (passed on a second run): ${flaky[*]}"
echo "rostest: $passed passed, $failed failed"
((failed == 0)) || { echo "failed: ${failed_names[*]}"; exit 1; }

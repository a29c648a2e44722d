#!/usr/bin/env bash
# The whole suite: ruff, unit tests without a roscore, the install-space test, then the rostests.
# Exit non-zero on any failure. The install-space test (mostly catkin_make on one core) runs
# beside the unit tests; its output follows theirs.
set -uo pipefail
cd "$(dirname "$0")/.."
rc=0
start=$SECONDS
mkdir -p build/test_logs
install_log=build/test_logs/install_space.log
python3 -m pytest -q -p no:cacheprovider test/install >"$install_log" 2>&1 &
install_pid=$!
# The unit tests in UNIT_JOBS worker processes (pytest-xdist; default 2, the cores of the machine
# the suite is sized for): 69 s in one process, 47 s in two on a quiet 2-core machine.
echo "== ruff (ruff.toml)"
ruff check --quiet . && echo "   ruff: no findings" || rc=1
echo "== unit tests (pytest, no roscore, ${UNIT_JOBS:=2} workers)"
python3 -m pytest -q -n "$UNIT_JOBS" test/unit || rc=1
echo "   (unit tests done at $((SECONDS-start)) s)"
echo "== install space (catkin_make install in a scratch workspace, spawn_gurdy.launch from it)"
wait $install_pid || rc=1
cat "$install_log"
echo "   (install-space test done at $((SECONDS-start)) s)"
echo "== rostests"
bash test/run_rostests.sh || rc=1
echo "suite: $((SECONDS-start)) s wall"
exit $rc

#!/usr/bin/env bash
# The whole suite: unit tests without a roscore, the install-space test, then the rostests.
# Exit non-zero on any failure.
set -uo pipefail
cd "$(dirname "$0")/.."
rc=0
echo "== unit tests (pytest, no roscore)"
python3 -m pytest -q test/unit || rc=1
echo "== install space (catkin_make install in a scratch workspace, spawn_gurdy.launch from it)"
python3 -m pytest -q test/install || rc=1
echo "== rostests"
bash test/run_rostests.sh || rc=1
exit $rc

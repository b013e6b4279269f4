#!/usr/bin/env bash
# Sets up, builds and runs every test: gtest and rostest (catkin run_tests) and pytest, then
# prints one line "N passed, N failed" and exits non-zero if anything failed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root"
set +u
source devel/setup.bash
set -u
results="$root/build/test_results"
rm -rf "$results"
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 run_tests || echo "run_tests: catkin reported a failure"
mkdir -p "$results/pytest"
/usr/bin/python3 -m pytest -q "$root/tests/pytest" --junitxml="$results/pytest/pytest.xml" ||
  echo "pytest: failures (counted below)"
exec /usr/bin/python3 "$root/scripts/summarize_test_results.py" "$results"

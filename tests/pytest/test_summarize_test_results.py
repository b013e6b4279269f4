"""scripts/summarize_test_results.py, the test command's last word: on result files written as
gtest, rosunit and pytest write them, it counts passes and failures, names each failure with
what it said (its message, the end of its traceback) and fails when a test failed or none ran.
"""
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SUMMARIZE = ROOT / "scripts" / "summarize_test_results.py"

GTEST = """<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="2" failures="1"><testsuite name="Steps" tests="2" failures="1">
  <testcase name="Fits" classname="Steps"/>
  <testcase name="TooLong" classname="Steps">
    <failure message="test_steps.cpp:12&#x0A;Expected: (gap) &lt; (0.3), actual: 0.41 vs 0.3" type=""/>
  </testcase>
</testsuite></testsuites>
"""

ROSUNIT = """<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="1" name="unittest.suite.TestSuite" tests="2">
<testcase classname="__main__.RouteRunTest" name="test_report"/>
<testcase classname="__main__.RouteRunTest" name="test_route"><failure type="AssertionError">False is not true : lost: McDonalds not recognised
plan: segment 5: walk until McDonalds on the LEFT
  File "/usr/lib/python3.11/unittest/case.py", line 57, in testPartExecutor
    yield
  File "tests/scripts/test_route_run.py", line 141, in test_route
    self.assertTrue(self.result.success, self.text())
</failure></testcase>
<testcase classname="__main__.RouteRunTest" name="test_skipped"><skipped/></testcase>
</testsuite>
"""


def summarize(folder):
    return subprocess.run([sys.executable, str(SUMMARIZE), str(folder)], capture_output=True, text=True,
                          timeout=60, check=False)


def test_failures_are_counted_and_say_why(tmp_path):
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "gtest-steps.xml").write_text(GTEST)
    (tmp_path / "rosunit-route.xml").write_text(ROSUNIT)
    run = summarize(tmp_path)
    assert run.returncode == 1
    lines = run.stdout.splitlines()
    assert lines[-1] == "2 passed, 2 failed"
    assert "FAILED: Steps.TooLong (pkg/gtest-steps.xml)" in lines
    assert "    Expected: (gap) < (0.3), actual: 0.41 vs 0.3" in lines
    route = lines.index("FAILED: __main__.RouteRunTest.test_route (rosunit-route.xml)")
    assert lines[route + 1:route + 3] == ["    False is not true : lost: McDonalds not recognised",
                                          "    plan: segment 5: walk until McDonalds on the LEFT"]
    assert lines[route + 3].strip().startswith('File "tests/scripts/test_route_run.py", line 141')
    assert "testPartExecutor" not in run.stdout  # the traceback's start is left out


def test_all_passed_exits_zero_and_nothing_ran_fails(tmp_path):
    (tmp_path / "pytest.xml").write_text('<testsuite><testcase classname="t" name="a"/></testsuite>')
    run = summarize(tmp_path)
    assert (run.returncode, run.stdout) == (0, "1 passed, 0 failed\n")
    empty = tmp_path / "empty"
    empty.mkdir()
    assert summarize(empty).returncode == 1


def test_an_unreadable_result_counts_as_a_failure(tmp_path):
    (tmp_path / "cut.xml").write_text("<testsuite><testcase")
    run = summarize(tmp_path)
    assert run.returncode == 1
    assert "FAILED: cut.xml (unreadable result:" in run.stdout
    assert run.stdout.splitlines()[-1] == "0 passed, 1 failed"

#!/usr/bin/python3
"""Adds up the JUnit XML files that gtest, rostest and pytest wrote under a folder.

Prints every failed test case with the first lines of what it said (CI keeps only the log's
tail, so the reason must be there) and then one line "N passed, N failed"; exits 1 if any test
failed or no test ran at all.
"""
import pathlib
import re
import sys
import xml.etree.ElementTree as ET


MESSAGE_LINES = 10  # of each failure's message
TRACE_LINES = 2  # of the end of its traceback
TRACEBACK = re.compile(r'^(Traceback |\s+File ")')


def failure_text(failures):
    """What a failed case said (its failure and error elements): each one's message (the
    attribute, or, as rosunit writes it, the text before the traceback), shortened, and the
    traceback's last lines."""
    lines = []
    for element in failures:
        text = [line for line in (element.text or "").splitlines() if line.strip()]
        start = next((i for i, line in enumerate(text) if TRACEBACK.match(line)), len(text))
        message = [line for line in (element.get("message") or "").splitlines() if line.strip()]
        message = message or text[:start]
        if len(message) > MESSAGE_LINES:
            message = message[:MESSAGE_LINES] + [f"... ({len(message) - MESSAGE_LINES} more lines)"]
        lines += message + text[start:][-TRACE_LINES:]
    return lines


def cases(path):
    """(name, passed, what a failure said) of every case not skipped in one result file."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as error:
        yield f"{path.name} (unreadable result: {error})", False, []
        return
    for case in root.iter("testcase"):
        if case.find("skipped") is None:
            failures = case.findall("failure") + case.findall("error")
            yield f"{case.get('classname', '')}.{case.get('name', '')}", not failures, failure_text(failures)


def main():
    folder = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build/test_results")
    passed = failed = 0
    for path in sorted(folder.rglob("*.xml")):
        for name, ok, said in cases(path):
            if ok:
                passed += 1
            else:
                failed += 1
                print(f"FAILED: {name} ({path.relative_to(folder)})")
                for line in said:
                    print(f"    {line}")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())

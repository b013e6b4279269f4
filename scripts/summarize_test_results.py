#!/usr/bin/python3
"""Adds up the JUnit XML files that gtest, rostest and pytest wrote under a folder.

Prints every failed test case and then one line "N passed, N failed"; exits 1 if any test
failed or no test ran at all.
"""
import pathlib
import sys
import xml.etree.ElementTree as ET


def cases(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as error:
        yield f"{path.name} (unreadable result: {error})", False
        return
    for case in root.iter("testcase"):
        failed = case.find("failure") is not None or case.find("error") is not None
        skipped = case.find("skipped") is not None
        if not skipped:
            yield f"{case.get('classname', '')}.{case.get('name', '')}", not failed


def main():
    folder = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build/test_results")
    passed = failed = 0
    for path in sorted(folder.rglob("*.xml")):
        for name, ok in cases(path):
            if ok:
                passed += 1
            else:
                failed += 1
                print(f"FAILED: {name} ({path.relative_to(folder)})")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Lists the JUnit result files under a directory that hold failures or errors, one line each with
the failing test cases and the first line of each message, so the end of a long ./test.sh log names
what failed.  usage: list_failures.py RESULT_DIR"""
import os
import sys
import xml.etree.ElementTree as ElementTree


def first_line(text, limit=160):
    line = (text or "").strip().splitlines()[0] if (text or "").strip() else ""
    return line[:limit]


def failing_cases(path):
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        return [("(unreadable result)", str(error))]
    cases = []
    for case in root.iter("testcase"):
        for problem in list(case.findall("failure")) + list(case.findall("error")):
            message = problem.get("message") or problem.text
            cases.append((case.get("name", "?"), first_line(message)))
    if not cases and int(root.get("failures", 0) or 0) + int(root.get("errors", 0) or 0) > 0:
        cases.append(("(suite)", "counts failures but names no test case"))
    return cases


def main():
    results = sys.argv[1] if len(sys.argv) > 1 else "build/test_results"
    failed_files = 0
    for directory, _, names in sorted(os.walk(results)):
        for name in sorted(names):
            if not name.endswith(".xml"):
                continue
            path = os.path.join(directory, name)
            cases = failing_cases(path)
            if not cases:
                continue
            failed_files += 1
            print("FAILED %s:" % os.path.relpath(path, results))
            for case, message in cases[:5]:
                print("  %s: %s" % (case, message))
    return 1 if failed_files else 0


if __name__ == "__main__":
    sys.exit(main())

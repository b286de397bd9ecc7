#!/usr/bin/python3
"""Prints the rostests that took longest (their JUnit files' time), and all rostests' total, so the
end of a ./test.sh log shows where the CI's 90 minutes go.  usage: slowest_tests.py RESULT_DIR [N]"""
import os
import sys
import xml.etree.ElementTree as ElementTree


def rostest_times(results):
    times = []
    for directory, _, names in os.walk(results):
        for name in names:
            if not (name.startswith("rostest-") and name.endswith(".xml")):
                continue
            try:
                seconds = float(ElementTree.parse(os.path.join(directory, name)).getroot().get("time", 0) or 0)
            except (ElementTree.ParseError, ValueError):
                continue
            times.append((seconds, name[len("rostest-"):-len(".xml")]))
    return sorted(times, reverse=True)


def main():
    results = sys.argv[1] if len(sys.argv) > 1 else "build/test_results"
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    times = rostest_times(results)
    if not times:
        return 0
    print("rostests: %d in %.0f s; slowest: %s" % (len(times), sum(t for t, _ in times),
                                                  ", ".join("%s %.0f s" % (n, t) for t, n in times[:count])))
    return 0


if __name__ == "__main__":
    sys.exit(main())

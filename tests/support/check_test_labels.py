# SPDX-License-Identifier: Apache-2.0
"""Every test of a build tree carries at least one label, each from the project's list.

    check_test_labels.py BUILD_DIR LABEL...

Asks ctest for the registered tests (GoogleTest cases included, as ctest discovers them) and fails
naming every test without a label or with one not in the list."""
import json
import subprocess
import sys


def main():
    build, allowed = sys.argv[1], set(sys.argv[2:])
    r = subprocess.run(["ctest", "--test-dir", build, "--show-only=json-v1"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    if r.returncode != 0:
        print("FAIL: ctest --show-only failed: " + r.stderr.decode(errors="replace"))
        return 1
    tests = json.loads(r.stdout)["tests"]
    problems = []
    for test in tests:
        labels = []
        for prop in test.get("properties", []):
            if prop["name"] == "LABELS":
                labels = prop["value"]
        if not labels:
            problems.append("%s has no label" % test["name"])
        for label in labels:
            if label not in allowed:
                problems.append("%s has label %r, not one of %s" % (test["name"], label,
                                                                    " ".join(sorted(allowed))))
    for p in problems:
        print("FAIL: " + p)
    if not tests:
        print("FAIL: no tests registered in " + build)
        return 1
    print("%d tests, %d without a proper label" % (len(tests), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Tables 6.2 and 6.3 as docs/results.md reports them on the fresh test persons 111-116: the
integrated recogniser on the construction domain (`werkbank eval actions --domain construction
--first-person 111`) and on the office domain (models from `werkbank actions train --domain
office --generated`). Each share must reach the reported one minus 0.01 (the runs are
deterministic on one machine; a drop means a change, not noise). Labelled `long` (about four
minutes on 2 cores): `ctest --test-dir build -L long`.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

MARGIN = 0.01
# name -> (pattern with the groups `got` and `total`, reported got, which match) as in
# docs/results.md.
ALL_ROW = r"^all\s+(?P<total>\d+)\s+(?P<got>\d+)\s+[0-9.]+\s+[0-9.]+$"
TABLE_6_2 = {
    "children": (ALL_ROW, 572, 0),  # the first "all" row
    "parents": (ALL_ROW, 206, 1),   # the second
    "Pick told from Place": (r"^Pick told from Place: (?P<got>\d+) of (?P<total>\d+)", 134, 0),
    "manipulated object":
        (r"^manipulated object \(Eq\. 6\.9\): (?P<got>\d+) of (?P<total>\d+) picks", 105, 0),
}
TABLE_6_3 = {
    "actions": (r"^all\s+(?P<total>\d+)\s+(?P<got>\d+)\s+[0-9.]+\s+\d+ of \d+$", 361, 0),
    # the share of the recognised actions whose object is right
    "object right": (r"^all\s+\d+\s+(?P<total>\d+)\s+[0-9.]+\s+(?P<got>\d+) of \d+$", 353, 0),
}


def check(name, text, table):
    failed = False
    for measure, (pattern, reported, index) in table.items():
        found = list(re.finditer(pattern, text, re.M))
        if len(found) <= index:
            print(f"FAIL: {name}: no '{measure}' line in the output")
            failed = True
            continue
        got, total = int(found[index]["got"]), int(found[index]["total"])
        want = reported / total
        print(f"{name}: {measure} {got} of {total} ({got / total:.3f}; reported {reported}, "
              f"{want:.3f})")
        if got / total < want - MARGIN:
            print(f"FAIL: {name}: {measure} below the reported share minus {MARGIN}")
            failed = True
    return failed


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--werkbank", required=True)
    args = parser.parse_args()
    w = args.werkbank
    construction = subprocess.run([w, "eval", "actions", "--domain", "construction",
                                   "--first-person", "111"],
                                  check=True, capture_output=True, text=True).stdout
    failed = check("Table 6.2", construction, TABLE_6_2)
    with tempfile.TemporaryDirectory() as tmp:
        models = os.path.join(tmp, "office.json")
        subprocess.run([w, "actions", "train", "--domain", "office", "--generated", "--out", models],
                       check=True, capture_output=True)
        office = subprocess.run([w, "eval", "actions", "--domain", "office", "--models", models,
                                 "--first-person", "111"],
                                check=True, capture_output=True, text=True).stdout
    failed = check("Table 6.3", office, TABLE_6_3) or failed
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

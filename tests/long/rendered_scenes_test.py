#!/usr/bin/env python3
"""The rendered-scene rows of docs/results.md ("Rendered scenes on a fresh test seed"): seed 41,
200 images per level, the shipped object model with its defaults. Each measure must reach the
reported value minus 0.005 (the recogniser is deterministic: a drop means a change, not noise).
Labelled `long` (about a minute): `ctest --test-dir build -L long`.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

# level -> (objects, recogniser precision, recall, type accuracy) as reported.
REPORTED = {"easy": (901, 1.000, 1.000, 1.000),
            "medium": (1479, 0.992, 0.952, 0.995),
            "hard": (1776, 0.960, 0.805, 0.983)}
MARGIN = 0.005


def recogniser_scores(text):
    part = text[text.index("recogniser:"):]
    value = lambda name: float(re.search(rf"^{name}: ([0-9.]+)$", part, re.M).group(1))
    objects = int(re.search(r"^objects: (\d+),", part, re.M).group(1))
    return objects, value("precision"), value("recall"), value("type accuracy")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--werkbank", required=True)
    args = parser.parse_args()
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for level, (objects, p, r, t) in REPORTED.items():
            folder = os.path.join(tmp, level)
            subprocess.run([args.werkbank, "sim", "table", "--out", folder, "--level", level,
                            "--count", "200", "--seed", "41"], check=True, stdout=subprocess.DEVNULL)
            out = subprocess.run([args.werkbank, "objects", "eval", "--images", folder, "--quiet"],
                                 check=True, capture_output=True, text=True).stdout
            got = recogniser_scores(out)
            print(f"{level}: objects {got[0]}, P {got[1]:.3f}, R {got[2]:.3f}, type {got[3]:.3f} "
                  f"(reported {objects}, {p:.3f}, {r:.3f}, {t:.3f})")
            if got[0] != objects or any(g < want - MARGIN for g, want in zip(got[1:], (p, r, t))):
                print(f"FAIL: {level} is below the reported row minus {MARGIN}")
                failed = True
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

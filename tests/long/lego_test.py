#!/usr/bin/env python3
"""The LEGO row of docs/results.md ("Real photos: LEGO bricks", the re-run with every training
started from the same random state): 5-fold cross-validation inside the shared folder, every
feature combination competing per fold. Each measure must reach the reported value minus 0.01
(the run is deterministic on one machine; the margin allows another OpenCV build's forest).
Labelled `long` (11 CPU minutes; 25-56 minutes of wall time on a shared 2-core machine): `ctest --test-dir build -L long`. Skips (exit 0
with a message) when the shared photos are absent.
"""
import argparse
import json
import os
import subprocess
import sys

# As reported: accuracy 0.900, precision 0.895, recall 0.973, type 0.900, colour 1.000.
REPORTED = {"accuracy": 0.900, "precision": 0.895, "recall": 0.973, "type_accuracy": 0.900,
            "colour_accuracy": 1.000}
BASELINE_ACCURACY = 0.604
MARGIN = 0.01


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--werkbank", required=True)
    parser.add_argument("--shared", default=os.environ.get(
        "WERKBANK_SHARED_DATA", os.path.join(os.path.dirname(__file__), "../../../shared/data")))
    args = parser.parse_args()
    folder = os.path.join(args.shared, "objects/lego-challenge/train")
    if not os.path.isdir(folder):
        print(f"skipped: the LEGO photos are not at {folder}")
        return 0
    out = subprocess.run([args.werkbank, "objects", "eval", "--images", folder, "--cross-validate",
                          "5", "--texture", "choose", "--appearance", "choose", "--json"],
                         check=True, capture_output=True, text=True).stdout
    run = json.loads(out)
    got = run["recogniser"]
    print(" ".join(f"{k} {got[k]:.3f} (reported {v:.3f})" for k, v in REPORTED.items()))
    print(f"baseline accuracy {run['baseline']['accuracy']:.3f} (reported {BASELINE_ACCURACY:.3f})")
    low = [k for k, v in REPORTED.items() if got[k] < v - MARGIN]
    if low:
        print(f"FAIL: below the reported row minus {MARGIN}: {', '.join(low)}")
        return 1
    if abs(run["baseline"]["accuracy"] - BASELINE_ACCURACY) > MARGIN:
        print("FAIL: the baseline moved")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

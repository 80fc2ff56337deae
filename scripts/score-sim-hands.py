#!/usr/bin/env python3
"""Scores a hands stream of a generated person camera against its true positions (issue 28).

`werkbank sim person --out DIR` writes DIR/hands-truth.jsonl beside the frames; the chain a
user types gives the hands stream:

    werkbank sim person --out DIR --person 7 [--world 2]
    werkbank skin run DIR --init global --jsonl | werkbank track - > DIR.hands.jsonl
    python3 scripts/score-sim-hands.py DIR/hands-truth.jsonl DIR.hands.jsonl

Prints, per hand and in all, the share of frames where the tracked hand of that label lies
within RADIUS pixels (default 8, a hand's radius is 9) of the true position, and the median
error over the frames where that hand was tracked.
"""
import argparse
import json
import math
import statistics


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("truth")
    ap.add_argument("hands")
    ap.add_argument("--radius", type=float, default=8.0)
    a = ap.parse_args()
    with open(a.truth) as f:
        truth = [json.loads(line) for line in f if line.strip()]
    stream = []
    with open(a.hands) as f:
        for line in f:
            j = json.loads(line)
            if j.get("stream") == "hands":
                stream.append(j)
    hits, errors = {"left": 0, "right": 0}, {"left": [], "right": []}
    frames = min(len(truth), len(stream))
    for t, h in zip(truth, stream):
        for side in ("left", "right"):
            found = [x for x in h.get("hands", []) if x.get("hand") == side]
            if not found:
                continue
            d = math.hypot(found[0]["x"] - t[side][0], found[0]["y"] - t[side][1])
            errors[side].append(d)
            hits[side] += d <= a.radius
    for side in ("left", "right"):
        med = statistics.median(errors[side]) if errors[side] else float("nan")
        print("%-5s within %.0f px: %.3f of %d frames (median error %.1f px over %d tracked)"
              % (side, a.radius, hits[side] / max(1, frames), frames, med, len(errors[side])))
    print("both  within %.0f px: %.3f" % (a.radius, (hits["left"] + hits["right"]) / max(1, 2 * frames)))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Scores hands streams of the Something-Else clips against their hand boxes (issue 29).

The command a user types writes one hands line per frame of a clip folder:

    werkbank skin run CLIPS/videos/4 --init global --jsonl | werkbank track - > 4.hands.jsonl

This script reads DIR/<clip>.hands.jsonl for the clips of a split (validation = the first five
clips in name order, test = the other eight, as `werkbank eval hands`) and prints, per clip and
in total, the share of annotated hand frames where the frame's hand centre lies inside the true
box (border included) and the median centre error (pixels, over frames with a hand). The
frame's hand: the hand with the highest hand score ("score"), the first listed when the line has
no scores; a frame without a hand is a miss. With --any, a frame is a hit when any of its hands
lies inside the box (the error is the nearer hand's).

    python3 scripts/score-hands.py --data ../shared/data/person/something-else --hands DIR \
        --clips test
"""
import argparse
import json
import math
import os
import statistics
import sys


def hand_boxes(annotations, clip):
    boxes = {}
    for frame in annotations[clip]:
        for label in frame.get("labels", []):
            if label.get("category") == "hand" and frame["name"] not in boxes:
                boxes[frame["name"]] = label["box2d"]
    return boxes


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", required=True, help="the something-else folder")
    parser.add_argument("--hands", required=True, help="folder of CLIP.hands.jsonl files")
    parser.add_argument("--clips", default="test",
                        help="validation, test, all, or clip names joined by commas (2,4)")
    parser.add_argument("--any", action="store_true", help="a hit when any hand is in the box")
    a = parser.parse_args()
    annotations = json.load(open(os.path.join(a.data, "annotations.json")))
    clips = sorted(annotations)
    sets = {"validation": clips[:5], "test": clips[5:], "all": clips}
    clips = sets.get(a.clips) or a.clips.split(",")
    unknown = [c for c in clips if c not in annotations]
    if unknown:
        sys.exit("no clip named " + ", ".join(unknown) + " in " + a.data)
    total_frames, total_hits, total_errors = 0, 0, []
    for clip in clips:
        folder = os.path.join(a.data, "videos", clip)
        frames = sorted(f for f in os.listdir(folder) if f.endswith(".jpg"))
        path = os.path.join(a.hands, clip + ".hands.jsonl")
        lines = [json.loads(l) for l in open(path) if '"stream":"hands"' in l]
        if len(lines) != len(frames):
            sys.exit(f"{path}: {len(lines)} hands lines for {len(frames)} frames")
        boxes = hand_boxes(annotations, clip)
        n, hits, errors = 0, 0, []
        for name, line in zip(frames, lines):
            box = boxes.get(clip + "/" + name)
            if box is None:
                continue
            n += 1
            hands = line["hands"]
            if not hands:
                continue
            inside = lambda h: box["x1"] <= h["x"] <= box["x2"] and box["y1"] <= h["y"] <= box["y2"]
            error = lambda h: math.hypot(h["x"] - (box["x1"] + box["x2"]) / 2,
                                         h["y"] - (box["y1"] + box["y2"]) / 2)
            if a.any:
                hits += any(inside(h) for h in hands)
                errors.append(min(error(h) for h in hands))
            else:
                hand = max(hands, key=lambda h: h.get("score", 0)) if any(
                    "score" in h for h in hands) else hands[0]
                hits += inside(hand)
                errors.append(error(hand))
        total_frames += n
        total_hits += hits
        total_errors += errors
        if n:
            median = statistics.median(errors) if errors else float("nan")
            print(f"{clip:>8}  {n:3d} hand frames  hit {hits / n:.2f}  median {median:6.1f} px")
    median = statistics.median(total_errors) if total_errors else float("nan")
    print(f"{a.clips:>8}  {total_frames:3d} hand frames  hit {total_hits / total_frames:.3f} "
          f"({total_hits}/{total_frames})  median {median:.1f} px")


if __name__ == "__main__":
    main()

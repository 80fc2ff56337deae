#!/usr/bin/env python3
"""Scripted recordings of a domain werkbank does not ship: a kitchen counter seen by the person
camera (192 x 144 px, 25 Hz), the right hand stirring a pot, salting with a shaker and wiping a
board, with parent-level label lines. They stand in for a user's own recordings in the guide's
worked example of a minimal domain file (docs/guide.md, "A new domain from a minimal file").

The motions are written here by hand (minimum-jerk reaches, circles, shakes and sweeps) and share
no rule or number with the recogniser. Run from anywhere; it rewrites r1.jsonl .. r6.jsonl beside
itself (seeded: the same files every time):  python3 data/examples/kitchen/make_recordings.py
"""
import json
import math
import os
import random

RATE = 25.0
HOME = (150.0, 125.0)


def minimum_jerk(s):
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def reach(frames, start, end):
    for i in range(frames):
        s = minimum_jerk((i + 1) / frames)
        yield (start[0] + (end[0] - start[0]) * s, start[1] + (end[1] - start[1]) * s)


def act(kind, frames, at, rng):
    """The hand's path over the object: it starts and ends at `at`."""
    size = rng.uniform(0.8, 1.2)
    for i in range(frames):
        s = minimum_jerk((i + 1) / frames)
        if kind == "stir":  # two circles of radius 7 px
            a = 2 * math.pi * 2 * s
            yield (at[0] + 7 * size * (math.cos(a) - 1), at[1] + 7 * size * math.sin(a))
        elif kind == "salt":  # three shakes up and down, 9 px
            yield (at[0], at[1] - 9 * size * abs(math.sin(3 * math.pi * s)))
        else:  # wipe: two sweeps left and right, 16 px
            yield (at[0] - 16 * size * math.sin(2 * math.pi * s), at[1])


def recording(seed):
    rng = random.Random(seed)
    objects = {
        "o1": ("pot", (rng.uniform(50, 70), rng.uniform(52, 66))),
        "o2": ("pot", (rng.uniform(88, 108), rng.uniform(48, 62))),
        "o3": ("shaker", (rng.uniform(122, 138), rng.uniform(34, 48))),
        "o4": ("board", (rng.uniform(62, 82), rng.uniform(94, 106))),
    }
    plan = [("stir", "o1"), ("stir", "o2"), ("salt", "o3"), ("wipe", "o4"), ("salt", "o3")]
    rng.shuffle(plan)
    speed = rng.uniform(0.8, 1.25)
    path, labels = [HOME] * int(RATE * 0.5), []
    for name, target in plan:
        at = objects[target][1]
        start = len(path)
        path += list(reach(int(RATE * rng.uniform(0.7, 1.0) / speed), HOME, at))
        path += list(act(name, int(RATE * rng.uniform(1.0, 1.4) / speed), at, rng))
        path += list(reach(int(RATE * rng.uniform(0.7, 1.0) / speed), at, HOME))
        labels.append((start, len(path), name, target))
        path += [HOME] * int(RATE * rng.uniform(0.3, 0.6))
    lines = []
    for start, end, name, target in labels:
        lines.append({"t": round(start / RATE, 2), "stream": "label", "end": round(end / RATE, 2),
                      "hand": "right", "parent": name, "object": target})
    for f, (x, y) in enumerate(path):
        t = round(f / RATE, 2)
        if f % int(RATE) == 0:  # the objects lie still: one objects line a second
            seen = [{"id": i, "type": ty, "x": round(p[0] + rng.gauss(0, 0.3), 1),
                     "y": round(p[1] + rng.gauss(0, 0.3), 1)} for i, (ty, p) in objects.items()]
            lines.append({"t": t, "stream": "objects", "objects": seen})
        lines.append({"t": t, "stream": "hands", "hands": [
            {"hand": "right", "x": round(x + rng.gauss(0, 0.3), 1),
             "y": round(y + rng.gauss(0, 0.3), 1)}]})
    return lines


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for k in range(1, 7):
        with open(os.path.join(here, f"r{k}.jsonl"), "w") as out:
            for line in recording(1000 + k):
                out.write(json.dumps(line, separators=(",", ":")) + "\n")


if __name__ == "__main__":
    main()

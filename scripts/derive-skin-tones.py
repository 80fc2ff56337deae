#!/usr/bin/env python3
"""Derives data/skin/skin-tones.json from the UCI Skin Segmentation rows (issue 28).

The simulated person camera (sim/person_camera.hpp, SkinTones) draws each person's skin from
this table: k cluster centres of the real skin pixels (label 1) in B, G, R, each with its
share of the pixels and its per-channel standard deviation. Numbers only, no pixels: the data
set itself stays in ../shared/data (research data is never copied into the repository).

    python3 scripts/derive-skin-tones.py ../shared/data/skin/uci/Skin_NonSkin.txt \
        > data/skin/skin-tones.json

Plain k-means (Lloyd), k = 6, started deterministically from the luminance sextiles, 50
iterations at most: the same file gives the same table.
"""
import json
import math
import sys

K = 6


def read_skin(path):
    rows = []
    with open(path, encoding="ascii") as f:
        for line in f:
            parts = line.split()
            if len(parts) == 4 and parts[3] == "1":
                rows.append(tuple(float(v) for v in parts[:3]))
    return rows


def luminance(p):
    b, g, r = p
    return 0.114 * b + 0.587 * g + 0.299 * r


def kmeans(rows, k):
    ordered = sorted(rows, key=luminance)
    centres = [ordered[(2 * i + 1) * len(ordered) // (2 * k)] for i in range(k)]
    labels = [0] * len(rows)
    for _ in range(50):
        changed = 0
        for n, p in enumerate(rows):
            best = min(range(k), key=lambda c: sum((p[j] - centres[c][j]) ** 2 for j in range(3)))
            if best != labels[n]:
                labels[n] = best
                changed += 1
        sums = [[0.0, 0.0, 0.0, 0] for _ in range(k)]
        for p, c in zip(rows, labels):
            for j in range(3):
                sums[c][j] += p[j]
            sums[c][3] += 1
        centres = [tuple(s[j] / s[3] for j in range(3)) if s[3] else centres[c]
                   for c, s in enumerate(sums)]
        if changed == 0:
            break
    return centres, labels


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: derive-skin-tones.py Skin_NonSkin.txt > data/skin/skin-tones.json")
    rows = read_skin(sys.argv[1])
    centres, labels = kmeans(rows, K)
    tones = []
    for c in range(K):
        members = [p for p, l in zip(rows, labels) if l == c]
        sigma = [math.sqrt(sum((p[j] - centres[c][j]) ** 2 for p in members) / len(members))
                 for j in range(3)]
        tones.append({
            "bgr": [round(v, 1) for v in centres[c]],
            "sigma": [round(v, 1) for v in sigma],
            "share": round(len(members) / len(rows), 4),
        })
    tones.sort(key=lambda t: luminance(t["bgr"]))
    print(json.dumps({
        "about": ("Skin tones of the simulated persons (issue 28): k-means (k = %d, Lloyd, "
                  "started from the luminance sextiles) of the %d skin pixels of the UCI Skin "
                  "Segmentation data set (Bhatt & Dhall, UCI ML Repository, CC BY 4.0), derived "
                  "by 'python3 scripts/derive-skin-tones.py Skin_NonSkin.txt': cluster centres, "
                  "per-channel standard deviations and shares, B, G, R; numbers only, no pixels."
                  % (K, len(rows))),
        "tones": tones,
    }, indent=2))


if __name__ == "__main__":
    main()

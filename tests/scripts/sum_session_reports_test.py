#!/usr/bin/env python3
"""scripts/sum-session-reports.py: on one report it gives that report's own measures; on two
hand-made reports the sums a reader can check by hand; a file that is no report fails naming it.

    python3 tests/scripts/sum_session_reports_test.py --werkbank build/app/werkbank
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "sum-session-reports.py")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def sums(*paths, as_json=True):
    r = subprocess.run([sys.executable, SCRIPT] + (["--json"] if as_json else []) + list(paths),
                       capture_output=True, text=True)
    return r, (json.loads(r.stdout) if as_json and r.returncode == 0 else None)


def session(matched, detected, truth, right, seconds_right, seconds, answers, questions, latencies):
    return {"matched_events": matched, "detected_events": detected, "truth_events": truth,
            "assembly_right": right, "seconds_right": seconds_right, "seconds": seconds,
            "answers_right": answers, "questions": questions,
            "hand_latencies": [{"kind": k, "seconds": s} for k, s in latencies]}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--werkbank", required=True)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        # One real report: its own measures back.
        real = os.path.join(tmp, "real.json")
        with open(real, "w") as out:
            subprocess.run([args.werkbank, "eval", "session", "--sessions", "2", "--level", "easy",
                            "--persons", "331", "332", "--seed", "21", "--json"],
                           stdout=out, stderr=subprocess.DEVNULL, check=True)
        report = json.load(open(real))
        r, s = sums(real)
        check(r.returncode == 0, f"one real report: exit {r.returncode} {r.stderr}")
        if s:
            for key in ("action_precision", "action_recall", "assembly_right", "dialog_right",
                        "hand_contents_right"):
                check(abs(s[key] - report[key]) < 1e-12, f"{key}: {s[key]} != {report[key]}")
            for kind in ("pick", "place", "put_screw"):
                mine, theirs = s["hand_latency"][kind], report["hand_latency"][kind]
                check(mine["events"] == theirs["events"] and mine["reached"] == theirs["reached"],
                      f"{kind} latency counts: {mine} != {theirs}")
                if mine["reached"]:
                    check(mine["median"] == theirs["median"], f"{kind} median: {mine} != {theirs}")
        # Two hand-made reports.
        a = {"level": "medium", "hand_latency": {}, "per_session": [
            session(4, 5, 6, True, 10, 20, 3, 4, [("pick", 1.2), ("pick", 1.4), ("put", 0.0)])]}
        b = {"level": "medium", "hand_latency": {}, "per_session": [
            session(2, 5, 2, False, 5, 20, 1, 4, [("pick", 1.0), ("screw", -1), ("place", 0.2)]),
            session(0, 0, 2, True, 15, 20, 4, 4, [("pick", -1)])]}
        paths = []
        for name, doc in (("a.json", a), ("b.json", b)):
            paths.append(os.path.join(tmp, name))
            json.dump(doc, open(paths[-1], "w"))
        r, s = sums(*paths)
        check(r.returncode == 0, f"two reports: exit {r.returncode} {r.stderr}")
        if s:
            check(s["sessions"] == 3, f"sessions {s['sessions']}")
            check(abs(s["action_precision"] - 6 / 10) < 1e-12, f"P {s['action_precision']}")
            check(abs(s["action_recall"] - 6 / 10) < 1e-12, f"R {s['action_recall']}")
            check(abs(s["assembly_right"] - 2 / 3) < 1e-12, f"assembly {s['assembly_right']}")
            check(abs(s["hand_contents_right"] - 30 / 60) < 1e-12, "hands")
            check(abs(s["dialog_right"] - 8 / 12) < 1e-12, "dialog")
            # Picks reached 1.0, 1.2, 1.4 (one of four not): the upper middle is 1.2.
            check(s["hand_latency"]["pick"] == {"events": 4, "reached": 3, "median": 1.2},
                  f"pick {s['hand_latency']['pick']}")
            check(s["hand_latency"]["put_screw"] == {"events": 2, "reached": 1, "median": 0.0},
                  f"put_screw {s['hand_latency']['put_screw']}")
        r, _ = sums(*paths, as_json=False)
        check(r.stdout.startswith("| medium (3 sessions) | 0.600 (6/10) | 0.600 (6/10) | 0.67 (2/3)"),
              f"row: {r.stdout}")
        # Not a report.
        bad = os.path.join(tmp, "bad.json")
        open(bad, "w").write('{"sessions": 3}')
        r, _ = sums(bad)
        check(r.returncode == 1 and "bad.json: not a report" in r.stderr, f"bad: {r.stderr}")
    if failures:
        sys.exit(1)
    print("sum-session-reports: all checks passed")


if __name__ == "__main__":
    main()

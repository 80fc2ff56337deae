#!/usr/bin/env python3
"""Sums reports of `werkbank eval session --json` (one per seed, say) into one row.

    for s in 11 12 13; do
      werkbank eval session --sessions 6 --seed $s --level medium --json > medium-$s.json
    done
    python3 scripts/sum-session-reports.py medium-*.json          # a table row
    python3 scripts/sum-session-reports.py --json medium-*.json   # the sums as JSON

Every measure is recomputed from the sessions' counts, not averaged over the files: action
precision and recall from the matched, detected and true events; the final assembly over
sessions; hand contents and dialog over seconds and questions; each latency's median over every
session's reached latencies of that kind ("put_screw": put and screw; the upper middle one,
as eval/ takes it), reached and events counted. On one
file it gives that file's own measures (tests/scripts/sum_session_reports_test.py checks it).
"""
import argparse
import json
import sys


def fail(message):
    print(f"sum-session-reports: {message}", file=sys.stderr)
    sys.exit(1)


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    except json.JSONDecodeError as e:
        fail(f"{path}:{e.lineno}: not JSON ({e.msg})")
    if not isinstance(report, dict) or not isinstance(report.get("per_session"), list):
        fail(f"{path}: not a report of `werkbank eval session --json` (no \"per_session\")")
    return report


def kind_of(latency_kind):
    return "put_screw" if latency_kind in ("put", "screw") else latency_kind


def ratio(a, b):
    return a / b if b else 0.0


def summed(reports):
    sessions = [s for r in reports for s in r["per_session"]]
    total = lambda key: sum(s[key] for s in sessions)
    matched, detected, truth = total("matched_events"), total("detected_events"), total("truth_events")
    latency = {}
    for kind in ("pick", "place", "put_screw"):
        seconds = [l["seconds"] for s in sessions for l in s["hand_latencies"]
                   if kind_of(l["kind"]) == kind]
        # As eval/'s report: reached = a latency >= 0 (-1: not before the next true event);
        # the median is the upper middle one of those.
        reached = sorted(x for x in seconds if x >= 0)
        latency[kind] = {
            "events": len(seconds),
            "reached": len(reached),
            "median": reached[len(reached) // 2] if reached else None,
        }
    return {
        "sessions": len(sessions),
        "levels": sorted({r.get("level", "") for r in reports}),
        "action_precision": ratio(matched, detected),
        "action_recall": ratio(matched, truth),
        "matched_events": matched, "detected_events": detected, "truth_events": truth,
        "assembly_right": ratio(total("assembly_right"), len(sessions)),
        "assemblies_right": total("assembly_right"),
        "hand_contents_right": ratio(total("seconds_right"), total("seconds")),
        "seconds_right": total("seconds_right"), "seconds": total("seconds"),
        "dialog_right": ratio(total("answers_right"), total("questions")),
        "answers_right": total("answers_right"), "questions": total("questions"),
        "hand_latency": latency,
    }


def row(s):
    def lat(kind):
        l = s["hand_latency"][kind]
        median = "-" if l["median"] is None else f"{l['median']:.1f} s"
        return f"{median}, {l['reached']} of {l['events']}"
    return (f"| {'/'.join(s['levels'])} ({s['sessions']} sessions) "
            f"| {s['action_precision']:.3f} ({s['matched_events']}/{s['detected_events']}) "
            f"| {s['action_recall']:.3f} ({s['matched_events']}/{s['truth_events']}) "
            f"| {s['assembly_right']:.2f} ({s['assemblies_right']}/{s['sessions']}) "
            f"| {s['hand_contents_right']:.3f} ({s['seconds_right']} of {s['seconds']} s) "
            f"| {s['dialog_right']:.3f} ({s['answers_right']}/{s['questions']}) "
            f"| {lat('pick')} | {lat('place')} | {lat('put_screw')} |")


def main():
    parser = argparse.ArgumentParser(
        description="Sum `werkbank eval session --json` reports into one row.")
    parser.add_argument("reports", nargs="+", help="report files (JSON)")
    parser.add_argument("--json", action="store_true", help="the sums as one JSON object")
    args = parser.parse_args()
    s = summed([load(p) for p in args.reports])
    print(json.dumps(s, sort_keys=True) if args.json else row(s))


if __name__ == "__main__":
    main()

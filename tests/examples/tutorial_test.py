#!/usr/bin/env python3
"""The tutorial's test (ctest examples.tutorial): docs/tutorial.md's commands, run verbatim.

Every ```sh block of docs/tutorial.md runs as run_examples.py runs it (a fresh temporary
directory, the binary first on PATH, $WERKBANK_REPO) and must print what its golden file in
tests/examples/golden/ recorded. And the ```text block right after an ```sh block (only blank
lines between them) is what the reader is told the commands print: it must be the block's
standard output, exactly (after the goldens' normalisation: <tmp>, <repo>).

  tutorial_test.py --binary build/app/werkbank [--docs-root .]
"""

import argparse
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import run_examples  # noqa: E402

DOCUMENT = "docs/tutorial.md"


def shown_outputs(text):
    """{line of an sh block's opening fence: the text block that follows it, or None}."""
    lines = text.splitlines()
    fences = []  # (line index, info, body)
    i = 0
    while i < len(lines):
        m = run_examples.FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        fence, info, start = m.group(2), m.group(3).strip(), i
        body = []
        i += 1
        while i < len(lines):
            close = run_examples.FENCE.match(lines[i])
            if close and close.group(2)[0] == fence[0] and close.group(3).strip() == "":
                break
            body.append(lines[i])
            i += 1
        fences.append((start, i, info, "\n".join(body) + "\n" if body else ""))
        i += 1
    shown = {}
    for k, (start, end, info, _) in enumerate(fences):
        if info != "sh":
            continue
        following = None
        if k + 1 < len(fences):
            n_start, _, n_info, n_body = fences[k + 1]
            if n_info == "text" and all(not l.strip() for l in lines[end + 1:n_start]):
                following = n_body
        shown[start + 1] = following
    return shown


def stdout_of(rendered):
    m = re.search(r"\n--- stdout\n(.*?)--- stderr\n", rendered, re.S)
    return m.group(1) if m else ""


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--binary", type=Path, required=True)
    parser.add_argument("--docs-root", type=Path, default=run_examples.DEFAULT_ROOT)
    parser.add_argument("--golden", type=Path, default=HERE / "golden")
    args = parser.parse_args()
    root = args.docs_root.resolve()
    text = (root / DOCUMENT).read_text(encoding="utf-8")
    blocks = run_examples.blocks_of(DOCUMENT, text)
    if len(blocks) < 5:
        print(f"tutorial: {DOCUMENT} has {len(blocks)} sh blocks; the first hour needs more")
        return 1
    existing = run_examples.goldens(args.golden)
    shown = shown_outputs(text)
    problems = 0
    for block in blocks:
        outcome = run_examples.run_block(block, args.binary.resolve(), root, 60)
        golden = existing.get(block.key)
        status = "ok"
        if golden is None:
            status = "MISSING"
            print(f"tutorial: no golden for {block.title()}; record with "
                  f"{run_examples.record_hint(f'{DOCUMENT}:{block.number}')}")
        elif outcome.rendered != golden.read_text(encoding="utf-8"):
            status = "DIFFERS"
            print(f"tutorial: {block.title()} prints something else than {golden.name}")
        expected = shown.get(block.line)
        if expected is not None and stdout_of(outcome.rendered) != expected:
            status = "SHOWN"
            print(f"tutorial: the text block after {block.title()} is not what it prints:\n"
                  f"--- shown\n{expected}--- printed\n{stdout_of(outcome.rendered)}")
        if status != "ok":
            problems += 1
        print(f"  {status:<8} {block.title()}  ({outcome.summary()})")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

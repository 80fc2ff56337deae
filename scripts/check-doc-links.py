#!/usr/bin/env python3
"""Checks that every relative link and every file path named in README.md and docs/*.md exists.

Links: [text](target) with a relative target, resolved from the document's folder; a
#fragment must be a heading (GitHub's anchor) or an <a id> of the target. Paths: `code`
spans that look like a repository path (a folder prefix and a file name, or a known folder
with a trailing slash), resolved from the repository's root; `werkbank/<module>/x.hpp` is
the header <module>/include/werkbank/<module>/x.hpp. Spans with placeholders (DIR, FILE,
N, …), build outputs (build/), temporary files (/tmp) and data outside the repository
(../shared) are not paths of the repository and are skipped.

Usage: python3 scripts/check-doc-links.py [FILE.md ...]   (exit 1 when something is missing)
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MODULES = {"core", "assembly", "reasoning", "perception", "sim", "db", "dialog", "speech",
           "pipeline", "eval", "web", "app", "scenarios"}
TOP = MODULES | {"data", "docs", "tests", "bench", "scripts", "cmake", ".ci"}
SKIP = re.compile(r"(^|/)(build|build-asan)/|^/|^\.\./|^~|\$|\*|<|>|…|\.\.\.|\{|\}|"
                  r"\b(DIR|FILE|NAME|LEVEL|PHOTO|NNNN|TARGET|STAGE|PLAN|F|M|N|S|X)\b|\|")
LATER = ()


def slug(heading):
    s = heading.strip().lower()
    s = re.sub(r"[`*_]", "", s)
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def anchors(path):
    text = path.read_text(encoding="utf-8")
    found, counts = set(), {}
    in_code = False
    for line in text.splitlines():
        if line.startswith("```"):
            in_code = not in_code
        if in_code:
            continue
        m = re.match(r"^#{1,6} (.*)$", line)
        if m:
            s = slug(m.group(1))
            n = counts.get(s, 0)
            counts[s] = n + 1
            found.add(s if n == 0 else f"{s}-{n}")
    found.update(re.findall(r'<a id="([^"]+)"', text))
    return found


def header(p):
    m = re.match(r"werkbank/(\w+)/(.+)$", p)
    if m and m.group(1) in MODULES:
        return f"{m.group(1)}/include/werkbank/{m.group(1)}/{m.group(2)}"
    return p


def looks_like_path(span):
    if " " in span or "=" in span or span.startswith("-") or "://" in span:
        return False
    first = span.split("/", 1)[0]
    if span.startswith("werkbank/") and span.endswith((".hpp", ".h")):
        return True
    if first not in TOP or "/" not in span:
        return False
    return True


def prose(text):
    """The text with every fenced block blanked out (its lines kept, so numbers stay)."""
    lines, in_code = [], False
    for line in text.splitlines():
        fence = line.startswith("```")
        lines.append("" if in_code or fence else line)
        if fence:
            in_code = not in_code
    return "\n".join(lines)


def check(md):
    problems = []
    text = prose(md.read_text(encoding="utf-8"))
    where = lambda offset: f"{md.relative_to(ROOT)}:{text.count(chr(10), 0, offset) + 1}"
    for m in re.finditer(r"\]\(([^)\s]+)\)", text):
        target = m.group(1)
        if re.match(r"^[a-z]+:", target):
            continue
        file, _, fragment = target.partition("#")
        dest = (md.parent / file).resolve() if file else md
        if not dest.exists():
            problems.append(f"{where(m.start())}: link to a missing file: {target}")
        elif fragment and dest.suffix == ".md" and fragment not in anchors(dest):
            problems.append(f"{where(m.start())}: no heading #{fragment} in {file or md.name}")
    # Code spans may run over a line break; a blank line ends a paragraph and any span.
    for m in re.finditer(r"`([^`]+)`", text):
        span = " ".join(m.group(1).split()).rstrip(".,;:")
        if "\n\n" in m.group(1):
            continue
        if not looks_like_path(span) or SKIP.search(span) or span.startswith(LATER):
            continue
        path = header(span.split("#")[0].split(":")[0])
        if not (ROOT / path).exists():
            problems.append(f"{where(m.start())}: no such path: {span}")
    return problems


def main():
    files = [pathlib.Path(a).resolve() for a in sys.argv[1:]] or \
        [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
    problems = [p for f in files for p in check(f)]
    for p in problems:
        print(p)
    print(f"{len(files)} documents, {len(problems)} missing links or paths")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

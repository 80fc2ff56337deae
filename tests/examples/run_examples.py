#!/usr/bin/env python3
"""Runs the documents' shell examples and compares their output with golden files.

Every fenced code block whose info string is exactly `sh` in README.md and docs/*.md (in
that order, each document from top to bottom) is an example. Each one runs as one bash script
in a fresh temporary directory, with the given werkbank binary first on PATH and
$WERKBANK_REPO naming the repository (examples name data files as $WERKBANK_REPO/data/...).
Its stdout, stderr and exit status, normalised (see normalise()), are compared with
golden/<document>-<block number>-<hash of the block's text>.txt. Blocks marked ```sh skip,
```text, ```console, ```bash and the like are not run. tests/examples/README.md says more.

  run_examples.py --binary build/app/werkbank               # compare (the ctest)
  run_examples.py --record --binary OLD/build/app/werkbank --repo OLD   # record goldens
"""

import argparse
import difflib
import hashlib
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
DEFAULT_ROOT = HERE.parent.parent


def record_hint(only=""):
    return ("python3 tests/examples/run_examples.py --record --binary BINARY --repo TREE" +
            (f" --only {only}" if only else "") + " (tests/examples/README.md says which)")


# Read by the block's bash before the block ($BASH_ENV, so that the block's line numbers are
# its own). Each failing command's exit status and its line go to stderr, so that a failure
# in the middle of a block is part of the output and the commands after it still run (no
# `set -e`); a pipeline fails when one of its commands does (pipefail), except that a command
# stopped by SIGPIPE (141) because a later one closed the pipe (`| head -4`) has not failed:
# whether it gets the signal depends on timing. The same holds for the block's exit status.
PREAMBLE = r"""__examples_failed() {  # LINE PIPESTATUS...
  local line=$1 n=$(($# - 1)) i=0 status=0 code
  shift
  for code in "$@"; do
    i=$((i + 1))
    if [ "$code" != 0 ] && { [ "$code" != 141 ] || [ "$i" = "$n" ]; }; then status=$code; fi
  done
  __examples_status=$status
  if [ "$status" != 0 ]; then echo "[examples] exit status $status at line $line" >&2; fi
}
trap '__examples_failed "$LINENO" "${PIPESTATUS[@]}"' ERR
trap '[ $? = 141 ] && [ "${__examples_status:-}" = 0 ] && exit 0' EXIT
set -o pipefail
unset BASH_ENV
"""


@dataclass
class Block:
    document: str  # relative to the documents' root, e.g. "README.md", "docs/guide.md"
    number: int  # 1, 2, ... among the document's `sh` blocks
    line: int  # the line of the opening fence
    text: str

    @property
    def digest(self):
        return hashlib.sha256(self.text.encode("utf-8")).hexdigest()[:8]

    @property
    def stem(self):  # "README", "docs-guide"
        stem = self.document[:-3] if self.document.endswith(".md") else self.document
        return stem.replace("/", "-")

    @property
    def golden_name(self):
        return f"{self.stem}-{self.number:02d}-{self.digest}.txt"

    @property
    def key(self):  # what finds the block's golden: a renumbered block keeps it
        return (self.stem, self.digest)

    def title(self):
        first = next((" ".join(l.split()) for l in self.text.splitlines() if l.strip()), "")
        if len(first) > 60:
            first = first[:57] + "..."
        return f"{self.document} block {self.number} (line {self.line}: {first})"


FENCE = re.compile(r"^( {0,3})(`{3,}|~{3,})(.*)$")


def blocks_of(document, text):
    """The `sh` blocks of one Markdown text, CommonMark's fences: ``` or ~~~ (three or
    more), indented by at most three spaces, closed by the same character at least as often;
    the opening fence's indentation is removed from the block's lines."""
    blocks = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m or (m.group(2)[0] == "`" and "`" in m.group(3)):
            i += 1
            continue
        indent, fence, info = len(m.group(1)), m.group(2), m.group(3).strip()
        start = i
        body = []
        i += 1
        while i < len(lines):
            close = FENCE.match(lines[i])
            if (close and close.group(2)[0] == fence[0] and len(close.group(2)) >= len(fence)
                    and close.group(3).strip() == ""):
                break
            line = lines[i]
            strip = len(line) - len(line.lstrip(" "))
            body.append(line[min(indent, strip):])
            i += 1
        i += 1
        if info == "sh":
            blocks.append(Block(document, len(blocks) + 1, start + 1, "\n".join(body) + "\n"))
    return blocks


def documents(root):
    found = [root / "README.md"] if (root / "README.md").is_file() else []
    found += sorted((root / "docs").glob("*.md"))
    return [p.relative_to(root).as_posix() for p in found]


def collect(root):
    blocks = []
    for document in documents(root):
        blocks += blocks_of(document, (root / document).read_text(encoding="utf-8"))
    return blocks


# Wall-clock figures: the only ones that change from one run of the same binary to the next.
# Each pattern is the format of the one output that prints them (the evaluations whose stage
# tables time every stage, `eval session` and `eval hands --json`, take minutes: not for a
# block). Their figures become <ms>, <s> and <time>.
WALL_CLOCK_PATTERNS = [
    # `werkbank objects eval --images DIR`: "1.6 ms per image", "ms per image: 114.6".
    (re.compile(r"\b\d+\.\d ms per image\b"), "<ms> ms per image"),
    (re.compile(r"\bms per image: \d+\.\d\b"), "ms per image: <ms>"),
    # `werkbank objects eval --images DIR --json`: "ms_per_image":23.316024.
    (re.compile(r'"ms_per_image": ?-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?'), '"ms_per_image":<ms>'),
    # `werkbank eval hands`'s last line: "(12.3 s)".
    (re.compile(r"^\(\d+\.\d s\)$", re.M), "(<s> s)"),
    # The database's times of recording (`db show`: "recorded 2026-12-24T12:19:48Z", `db list
    # --json` and `db export`: "recorded_at"), UTC to the second.
    (re.compile(r"\b\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ\b"), "<time>"),
]


def normalise(text, tmp, repo):
    """The temporary directory's path -> <tmp>, the repository's -> <repo> (both as given and
    resolved, longest first), then the wall-clock patterns above."""
    paths = sorted({(str(tmp), "<tmp>"), (os.path.realpath(tmp), "<tmp>"),
                    (str(repo), "<repo>"), (os.path.realpath(repo), "<repo>")},
                   key=lambda p: -len(p[0]))
    for path, name in paths:
        text = text.replace(path, name)
    for pattern, replacement in WALL_CLOCK_PATTERNS:
        text = pattern.sub(replacement, text)
    return text


@dataclass
class Outcome:
    rendered: str  # what the golden file holds
    seconds: float
    timed_out: bool

    def summary(self):  # "3.2 s, exit 1, 2 commands failed"
        end = self.rendered.rsplit("--- exit ", 1)[-1].strip()
        failed = self.rendered.count("\n[examples] exit status ")
        return (f"{self.seconds:.1f} s, " + ("timed out" if self.timed_out else f"exit {end}") +
                (f", {failed} command{'s' if failed > 1 else ''} failed" if failed else ""))


def environment(scratch, repo, home):
    """The inherited environment without werkbank's own variables (a block sets those it
    shows), with HOME in the block's directory (`werkbank db` without --db writes
    $HOME/.local/share/werkbank/werkbank.db) and a fixed locale and time zone."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("WERKBANK_") and k not in ("BASH_ENV", "ENV", "XDG_DATA_HOME",
                                                          "CDPATH", "LC_ALL", "LANG")}
    env["BASH_ENV"] = str(scratch / "preamble.sh")
    env["PATH"] = f"{scratch / 'bin'}{os.pathsep}{env.get('PATH', '/usr/bin:/bin')}"
    env["WERKBANK_REPO"] = str(repo)
    env["HOME"] = str(home)
    env["LC_ALL"] = "C.UTF-8"
    env["TZ"] = "UTC"
    return env


def section(name, data):
    text = data.decode("utf-8", errors="backslashreplace")
    if text and not text.endswith("\n"):
        text += "\n[no newline at end]\n"
    return f"--- {name}\n{text}"


def run_block(block, binary, repo, timeout):
    with tempfile.TemporaryDirectory(prefix="werkbank-examples-") as scratch:
        scratch = Path(scratch)
        work = scratch / "work"
        bin_dir = scratch / "bin"
        work.mkdir()
        bin_dir.mkdir()
        (bin_dir / "werkbank").symlink_to(binary)
        (scratch / "preamble.sh").write_text(PREAMBLE, encoding="utf-8")
        out_path, err_path = scratch / "stdout", scratch / "stderr"
        started = time.monotonic()
        timed_out = False
        with open(out_path, "wb") as out, open(err_path, "wb") as err:
            # bash -c: its messages name the script "block" ("block: line 3: …"), not a path.
            process = subprocess.Popen(["bash", "-c", block.text, "block"], cwd=work,
                                       stdin=subprocess.DEVNULL, stdout=out, stderr=err,
                                       env=environment(scratch, repo, work),
                                       start_new_session=True)
            try:
                status = process.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                timed_out = True
                status = None
            # The block's own process group: what it left running in the background too.
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            if timed_out:
                process.wait()
        seconds = time.monotonic() - started
        exit_line = f"timed out after {timeout} s" if timed_out else str(status)
        output = (section("stdout", out_path.read_bytes()) +
                  section("stderr", err_path.read_bytes()) + f"--- exit {exit_line}\n")
        return Outcome("--- block\n" + block.text + normalise(output, work, repo), seconds,
                       timed_out)


def goldens(directory):
    """(document stem with '-' for '/', digest) -> path, for every golden file."""
    found = {}
    for path in sorted(directory.glob("*.txt")):
        m = re.fullmatch(r"(.+)-(\d+)-([0-9a-f]{8})\.txt", path.name)
        if m:
            found[(m.group(1), m.group(3))] = path
    return found


def not_run(path, blocks):
    """The blocks that path lists (lines `DOCUMENT DIGEST  first line`, # comments) taken out
    of blocks: `sh` blocks of a document that predates the ```sh convention and cannot run
    in a temporary directory. An entry that matches no block is only reported."""
    if not path.is_file():
        return blocks
    listed = set()
    for line in path.read_text(encoding="utf-8").splitlines():
        words = line.split("#", 1)[0].split()
        if len(words) >= 2:
            listed.add((words[0], words[1]))
    kept = [b for b in blocks if (b.document, b.digest) not in listed]
    matched = {(b.document, b.digest) for b in blocks} & listed
    print(f"examples: {path.name}: {len(blocks) - len(kept)} blocks not run"
          + (f"; {len(listed - matched)} entries match no block" if listed - matched else ""))
    return kept


def selected(blocks, only):
    if not only:
        return blocks
    chosen = []
    for block in blocks:
        for item in only:
            document, _, number = item.partition(":")
            if block.document == document and (not number or int(number) == block.number):
                chosen.append(block)
                break
    return chosen


def record(blocks, args, golden_dir):
    golden_dir.mkdir(parents=True, exist_ok=True)
    existing = goldens(golden_dir)
    failures = 0
    for block in blocks:
        outcome = run_block(block, args.binary, args.repo, args.timeout)
        if outcome.timed_out:
            print(f"  TIMEOUT  {block.title()}: not recorded; shorten it or mark it ```sh skip")
            failures += 1
            continue
        old = existing.pop(block.key, None)
        if old is not None and old.name != block.golden_name:
            old.unlink()
        (golden_dir / block.golden_name).write_text(outcome.rendered, encoding="utf-8")
        print(f"  recorded {block.title()}  ({outcome.summary()}) as {block.golden_name}")
    if not args.only:
        for path in existing.values():
            print(f"  removed  {path.name} (no block to run has its text)")
            path.unlink()
    return failures


def compare(blocks, args, golden_dir):
    """Runs every block (one without a golden too, to show how it ends) and compares; prints
    a line per block, the unified diff of the first differing one, then every problem."""
    existing = goldens(golden_dir)
    problems, first_diff = [], None
    for block in blocks:
        outcome = run_block(block, args.binary, args.repo, args.timeout)
        golden = existing.get(block.key)
        expected = golden.read_text(encoding="utf-8") if golden else None
        if outcome.timed_out:
            status = "TIMEOUT"
            problems.append(f"{block.title()} timed out after {args.timeout:g} s: shorten it or "
                            f"mark it ```sh skip")
        elif golden is None:
            status = "MISSING"
            before = [p.name for (stem, _), p in existing.items()
                      if stem == block.stem and p.name.startswith(f"{stem}-{block.number:02d}-")]
            changed = f", its text changed since {before[0]} was recorded" if before else ""
            problems.append(f"no golden for {block.title()}{changed}; record with "
                            f"{record_hint(f'{block.document}:{block.number}')}")
        elif outcome.rendered != expected:
            status = "DIFFERS"
            problems.append(f"{block.title()} differs from {golden_dir.name}/{golden.name}")
            if first_diff is None:
                first_diff = "".join(difflib.unified_diff(
                    expected.splitlines(keepends=True), outcome.rendered.splitlines(keepends=True),
                    f"{golden_dir.name}/{golden.name}",
                    f"{block.document} block {block.number} now"))
        else:
            status = "ok"
        print(f"  {status:<8} {block.title()}  ({outcome.summary()})")
    if not args.only:
        keys = {b.key for b in blocks}
        for key, path in existing.items():
            if key not in keys:
                problems.append(f"{golden_dir.name}/{path.name} belongs to no `sh` block (the "
                                f"block changed or is gone): record again with {record_hint()}")
    if first_diff:
        print("\nthe first differing block (- golden, + now):\n" + first_diff, end="")
    for problem in problems:
        print(f"examples: {problem}")
    return len(problems)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--binary", type=Path, default=DEFAULT_ROOT / "build/app/werkbank",
                        help="the werkbank binary to run (default: build/app/werkbank)")
    parser.add_argument("--docs-root", type=Path, default=DEFAULT_ROOT,
                        help="where README.md and docs/ are read (default: this checkout)")
    parser.add_argument("--repo", type=Path,
                        help="$WERKBANK_REPO, normalised to <repo> (default: --docs-root); "
                             "the tree the binary was built from")
    parser.add_argument("--golden", type=Path, default=HERE / "golden",
                        help="the golden files' folder (default: tests/examples/golden)")
    parser.add_argument("--record", action="store_true",
                        help="write the goldens (and remove those of no block) instead of "
                             "comparing")
    parser.add_argument("--only", action="append", metavar="DOC[:N]",
                        help="only these blocks, e.g. README.md:3 or docs/guide.md (repeatable)")
    parser.add_argument("--not-run", type=Path, default=HERE / "not-run.txt",
                        help="a list of `sh` blocks not to run (default: "
                             "tests/examples/not-run.txt when it exists)")
    parser.add_argument("--timeout", type=float, default=60, help="seconds per block (60)")
    parser.add_argument("--list", action="store_true", help="list the blocks and their goldens")
    args = parser.parse_args()
    args.docs_root = args.docs_root.resolve()
    args.repo = (args.repo or args.docs_root).resolve()
    args.binary = args.binary.resolve()
    if not args.list and not os.access(args.binary, os.X_OK):
        print(f"examples: {args.binary}: no executable werkbank binary", file=sys.stderr)
        return 2
    blocks = selected(not_run(args.not_run, collect(args.docs_root)), args.only)
    if args.list:
        existing = goldens(args.golden)
        for block in blocks:
            have = "golden" if block.key in existing else "MISSING"
            print(f"  {have:<8} {block.golden_name}  {block.title()}")
        return 0
    mode = "record" if args.record else "compare"
    print(f"examples: {mode} {len(blocks)} `sh` blocks of {args.docs_root} "
          f"({', '.join(documents(args.docs_root))}) with {args.binary}, "
          f"WERKBANK_REPO={args.repo}")
    if shutil.which("bash") is None:
        print("examples: bash not found", file=sys.stderr)
        return 2
    failures = (record if args.record else compare)(blocks, args, args.golden.resolve())
    print(f"examples: {len(blocks)} blocks, " +
          (f"{failures} problem{'s' if failures > 1 else ''}" if failures else "all " +
           ("recorded" if args.record else "as recorded")))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

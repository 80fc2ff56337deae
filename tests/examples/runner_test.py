#!/usr/bin/env python3
"""A light test of run_examples.py: which blocks it finds, what it normalises, and record,
compare, a changed golden and a missing one on a two-document tree with a fake werkbank."""

import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_examples  # noqa: E402

RUNNER = Path(__file__).resolve().parent / "run_examples.py"

README = textwrap.dedent("""\
    # A tool
    ```sh
    werkbank hello "$WERKBANK_REPO/data/x"
    werkbank fail
    echo after; pwd
    werkbank fail | cat
    seq 1 100000 | head -1
    ```
    ```sh skip
    werkbank never
    ```
    ```text
    werkbank never
    ```
    ```bash
    werkbank never
    ```
    1. a list item
       ```sh
       werkbank indented
       ```
    """)

GUIDE = textwrap.dedent("""\
    ~~~~sh
    echo '```'
    werkbank inside-a-tilde-fence; no-such-command
    ~~~~
    """)

# Prints its arguments; `fail` says so on stderr and exits 3.
FAKE = textwrap.dedent("""\
    #!/usr/bin/env bash
    echo "werkbank $*"
    if [ "$1" = fail ]; then echo "werkbank fail: no" >&2; exit 3; fi
    """)


class Blocks(unittest.TestCase):
    def test_only_sh_blocks_in_document_order(self):
        blocks = run_examples.blocks_of("README.md", README)
        self.assertEqual([b.number for b in blocks], [1, 2])
        self.assertEqual(blocks[0].line, 2)
        self.assertEqual(blocks[1].text, "werkbank indented\n")
        self.assertNotIn("never", "".join(b.text for b in blocks))

    def test_tilde_fence_holds_backticks(self):
        (block,) = run_examples.blocks_of("docs/guide.md", GUIDE)
        self.assertEqual(block.text,
                         "echo '```'\nwerkbank inside-a-tilde-fence; no-such-command\n")
        self.assertRegex(block.golden_name, r"^docs-guide-01-[0-9a-f]{8}\.txt$")

    def test_normalise_paths_and_wall_clock_figures_only(self):
        text = textwrap.dedent("""\
            /tmp/w/x.db /repo/data/p
            1.6 ms per image
            ms per image: 114.6
            {"matched":8,"ms_per_image":137.007894,"objects":8}
              source:         typed, recorded 2026-12-24T12:19:48Z
            (12.3 s)
            t=12.3 s, 0.5 ms
            """)
        self.assertEqual(run_examples.normalise(text, "/tmp/w", "/repo"), textwrap.dedent("""\
            <tmp>/x.db <repo>/data/p
            <ms> ms per image
            ms per image: <ms>
            {"matched":8,"ms_per_image":<ms>,"objects":8}
              source:         typed, recorded <time>
            (<s> s)
            t=12.3 s, 0.5 ms
            """))


class RecordAndCompare(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        root = Path(self.dir.name)
        (root / "docs").mkdir()
        (root / "README.md").write_text(README)
        (root / "docs/guide.md").write_text(GUIDE)
        self.binary = root / "fake-werkbank"
        self.binary.write_text(FAKE)
        self.binary.chmod(0o755)
        self.root, self.golden = root, root / "golden"

    def tearDown(self):
        self.dir.cleanup()

    def run_examples(self, *extra):
        return subprocess.run([sys.executable, str(RUNNER), "--docs-root", str(self.root),
                               "--golden", str(self.golden), "--binary", str(self.binary),
                               "--not-run", str(self.root / "none"), *extra],
                              capture_output=True, text=True)

    def test_record_then_compare_then_a_changed_and_a_missing_golden(self):
        self.assertEqual(self.run_examples("--record").returncode, 0)
        readme_1 = next(self.golden.glob("README-01-*.txt"))
        self.assertEqual(readme_1.read_text(), textwrap.dedent("""\
            --- block
            werkbank hello "$WERKBANK_REPO/data/x"
            werkbank fail
            echo after; pwd
            werkbank fail | cat
            seq 1 100000 | head -1
            --- stdout
            werkbank hello <repo>/data/x
            werkbank fail
            after
            <tmp>
            werkbank fail
            1
            --- stderr
            werkbank fail: no
            [examples] exit status 3 at line 2
            werkbank fail: no
            [examples] exit status 3 at line 4
            --- exit 0
            """))
        self.assertEqual(len(list(self.golden.glob("*.txt"))), 3)
        passed = self.run_examples()
        self.assertEqual(passed.returncode, 0, passed.stdout)

        readme_1.write_text(readme_1.read_text().replace("after", "before"))
        changed = self.run_examples()
        self.assertEqual(changed.returncode, 1)
        self.assertIn("-before\n+after\n", changed.stdout)
        self.assertIn("README.md block 1 (line 2: werkbank hello", changed.stdout)

        readme_1.unlink()
        missing = self.run_examples()
        self.assertEqual(missing.returncode, 1)
        self.assertIn("no golden for README.md block 1 (line 2: werkbank hello", missing.stdout)
        self.assertIn("record with python3 tests/examples/run_examples.py --record",
                      missing.stdout)


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/env python3
"""`werkbank report`'s page in headless Chromium (issue 15).

Records a run with the command of docs/guide.md (gesture models trained on generated persons, then
`werkbank serve --sim`'s simulated session through every stage, recorded, then reported):
  werkbank gestures train --generated --out M
  werkbank run --sim --models M --dialog --observations data/sessions/hand-questions.jsonl \
    --record R
  werkbank report R --out report.html
(or takes a recording given with --run), opens the report in headless Chromium (Debian's
chromium + chromium-driver, python3-selenium), takes a screenshot and checks that:
  - the page has no script errors (the browser's log has no SEVERE entry);
  - the screenshot is not blank: most of it is not the background, and it has many colours;
  - every section is there with its picture: the timeline, hands, table, the assemblies'
    pictures and liaison graphs, the trajectories over the recorded frame, the end
    probabilities (one line per parent model), the stage timings.
Saves the screenshot (--screenshot FILE; docs/guide.md shows docs/report.png).

Exit code 77 (ctest: skipped) with a message when Chromium, its driver or selenium is absent.
Usage: report_browser_test.py --werkbank BIN [--run DIR] [--screenshot FILE] [--work DIR]
"""
import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

# The live view's test has the browser setup (and its skip with exit code 77).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser_test import find_browser, start_browser  # noqa: E402


def run(command):
    print("$ " + " ".join(command))
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise SystemExit("failed (%d): %s\n%s" % (done.returncode, " ".join(command), done.stderr))
    return done.stdout


QUESTIONS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data",
                         "sessions", "hand-questions.jsonl")


def record_run(werkbank, work):
    models, recording = (os.path.join(work, n) for n in ("models.json", "run"))
    run([werkbank, "gestures", "train", "--generated", "--out", models])
    shutil.rmtree(recording, ignore_errors=True)
    run([werkbank, "run", "--sim", "--models", models, "--dialog", "--observations", QUESTIONS,
         "--record", recording])
    return recording


def png_pixels(data):
    """(width, height, rows of RGB(A) bytes) of an 8-bit RGB or RGBA PNG, decoded by hand (no
    imaging library needed)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), "unexpected PNG format"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def blank_check(png):
    """The share of pixels that are not the page's white background, and the number of
    distinct colours (sampled every 4th pixel of every 4th row)."""
    width, height, channels, rows = png_pixels(png)
    colours, ink, seen = set(), 0, 0
    for y in range(0, height, 4):
        row = rows[y]
        for x in range(0, width, 4):
            pixel = row[x * channels:x * channels + 3]
            colours.add(pixel)
            seen += 1
            if min(pixel) < 235:
                ink += 1
    return ink / max(seen, 1), len(colours)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--werkbank", required=True)
    parser.add_argument("--run", default="", help="a recording to report (default: record one)")
    parser.add_argument("--screenshot", default="")
    parser.add_argument("--work", default="", help="folder for the recording (default: a temp)")
    args = parser.parse_args()
    chromium, driver_path = find_browser()
    from selenium.webdriver.common.by import By

    started = time.time()
    work = args.work or tempfile.mkdtemp(prefix="werkbank-report-")
    os.makedirs(work, exist_ok=True)
    recording = args.run or record_run(args.werkbank, work)
    page = os.path.join(work, "report.html")
    print(run([args.werkbank, "report", recording, "--out", page]).strip())
    print("%.1f s: report written" % (time.time() - started))

    browser = start_browser(chromium, driver_path, "1100,1500")
    try:
        browser.get("file://" + os.path.abspath(page))
        failures, passed = [], []

        def check(condition, what):
            print(("ok   " if condition else "FAIL ") + what)
            (passed if condition else failures).append(what)

        headings = [h.text for h in browser.find_elements(By.TAG_NAME, "h2")]
        for section in ("Recognised actions over time", "Hand contents over time",
                        "Table contents over time", "Assemblies", "Hand trajectories",
                        "End probabilities", "Dialog", "Stage timings"):
            check(section in headings, "section %r shown" % section)
        svgs = browser.find_elements(By.CSS_SELECTOR, "svg")
        check(len(svgs) >= 8, "%d SVG pictures (>= 8)" % len(svgs))
        recognised = browser.find_elements(By.CSS_SELECTOR, "circle.recognised")
        check(len(recognised) > 0, "%d recognised actions on the timeline" % len(recognised))
        assemblies = browser.find_elements(By.CSS_SELECTOR, "figure.assembly svg.assembly")
        check(len(assemblies) > 0, "%d assembly pictures" % len(assemblies))
        frame = browser.find_elements(By.CSS_SELECTOR, "svg[aria-label='hand trajectories'] image")
        check(len(frame) == 1, "the trajectories drawn over the recorded frame")
        lines = browser.find_elements(
            By.CSS_SELECTOR, "svg[aria-label='end probabilities over time'] polyline")
        check(len(lines) == 3, "%d end-probability curves (3 parent models)" % len(lines))
        if not args.run:
            turns = browser.find_elements(By.CSS_SELECTOR, "table.transcript tr.turn")
            check(len(turns) == 10, "%d dialog turns shown (the 10 questions asked)" % len(turns))
        # Every picture is rendered with a size (an SVG error would leave it 0 x 0).
        sizes = [s.size for s in svgs]
        check(all(s["width"] > 0 and s["height"] > 0 for s in sizes), "every SVG has a size")
        height = browser.execute_script("return document.documentElement.scrollHeight")
        browser.set_window_size(1100, min(max(height + 160, 800), 8000))
        png = browser.get_screenshot_as_png()
        ink, colours = blank_check(png)
        check(ink > 0.05, "the screenshot is not blank (%.1f %% of it drawn)" % (100 * ink))
        check(colours > 50, "the screenshot has %d colours (> 50)" % colours)
        severe = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
        check(not severe, "no script errors %s" % (severe or ""))
        if args.screenshot:
            with open(args.screenshot, "wb") as f:
                f.write(png)
            print("screenshot: " + args.screenshot)
    finally:
        browser.quit()
    print("%.1f s in all" % (time.time() - started))
    print("report page: %d checks passed, %d failed" % (len(passed), len(failures)))
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The browser's camera as the person camera (issue 29, item 3), tested as a person would use it.

Makes an MJPEG file of a real clip (the Something-Else frames of ../shared/data/person, each
frame twice: Chromium's fake camera plays a file at 30 frames per second, the clip was taken at
12) in the test's folder, starts `werkbank serve --camera browser --record DIR` and opens the
page in headless Chromium whose fake camera plays that file (--use-fake-device-for-media-stream
--use-file-for-fake-video-capture). The page asks for the webcam, shows it and posts its frames
to /api/camera; the test checks that:
  - the page shows the webcam and has no script errors;
  - the server received the frames at the clip's size (13201: 320x240) and ran the person camera
    chain on them: /api/person shows a frame of that size with its hands;
  - the hands that arrived (the recording's hands stream) are the clip's hands: a hand in most
    frames, and the hands lie in the clip's annotated hand boxes about as often as those the
    same chain finds in the clip's own files (`werkbank run --person CLIP --fps 12 --record`).

Exit code 77 (ctest: skipped) with a message when Chromium, its driver, selenium or the shared
data is absent. Usage: camera_browser_test.py --werkbank BIN --work DIR [--clip NAME]
  [--data FOLDER] (default: $WERKBANK_SHARED_DATA or the repository's ../shared/data)
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser_test import SKIP, find_browser, get_json, skip, start_browser, wait_for  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def clip_folder(data, clip):
    base = os.path.join(data, "person", "something-else")
    folder = os.path.join(base, "videos", clip)
    if not os.path.isdir(folder) or not os.path.exists(os.path.join(base, "annotations.json")):
        skip("the Something-Else clip %s is not at %s (../shared/data/person; set "
             "WERKBANK_SHARED_DATA)" % (clip, folder))
    return base, folder


def make_mjpeg(folder, path, repeat=2):
    """The clip's JPEG files one after another (the MJPEG file Chromium's fake camera reads)."""
    frames = sorted(f for f in os.listdir(folder) if f.endswith(".jpg"))
    with open(path, "wb") as out:
        for name in frames:
            data = open(os.path.join(folder, name), "rb").read()
            for _ in range(repeat):
                out.write(data)
    return len(frames)


def jpeg_size(path):
    """(width, height) of a baseline or progressive JPEG file, from its frame header."""
    data = open(path, "rb").read()
    i = 2
    while i + 9 < len(data):
        marker, length = data[i + 1], int.from_bytes(data[i + 2:i + 4], "big")
        if 0xC0 <= marker <= 0xCF and marker not in (0xC4, 0xC8, 0xCC):
            return (int.from_bytes(data[i + 7:i + 9], "big"),
                    int.from_bytes(data[i + 5:i + 7], "big"))
        i += 2 + length
    raise SystemExit(path + ": no JPEG frame header")


def hand_boxes(base, clip):
    annotations = json.load(open(os.path.join(base, "annotations.json")))
    boxes = []
    for frame in annotations[clip]:
        for label in frame.get("labels", []):
            if label.get("category") == "hand":
                boxes.append(label["box2d"])
    return boxes


def hands_lines(record):
    path = os.path.join(record, "hands.jsonl")
    return [json.loads(l) for l in open(path) if l.strip()]


def in_some_box(hand, boxes):
    return any(b["x1"] <= hand["x"] <= b["x2"] and b["y1"] <= hand["y"] <= b["y2"] for b in boxes)


def summary(lines, boxes):
    """(frames, share with a hand, share of hands inside one of the clip's hand boxes)."""
    with_hand = [l for l in lines if l.get("hands")]
    hands = [h for l in with_hand for h in l["hands"]]
    inside = sum(1 for h in hands if in_some_box(h, boxes))
    return (len(lines), len(with_hand) / max(1, len(lines)), inside / max(1, len(hands)))


def run_on_files(werkbank, folder, record):
    done = subprocess.run([werkbank, "run", "--person", folder, "--fps", "12", "--record", record],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return hands_lines(record)


def start_server(werkbank, record):
    server = subprocess.Popen(
        [werkbank, "serve", "--camera", "browser", "--port", "0", "--record", record],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = server.stdout.readline()
    match = re.search(r"(http://127\.0\.0\.1:\d+/)", line)
    if not match:
        server.kill()
        raise SystemExit("werkbank serve did not print its address: " + line + server.stderr.read())
    return server, match.group(1)


def stop_server(server):
    server.terminate()
    try:
        code = server.wait(timeout=15)
    except subprocess.TimeoutExpired:
        server.kill()
        raise AssertionError("werkbank serve --camera browser did not stop on SIGTERM")
    assert code == 0, "werkbank serve exited with %d: %s" % (code, server.stderr.read())


def watch_page(browser, url, frames_wanted):
    """Loads the page, waits for its webcam and for `frames_wanted` frames at the server."""
    from selenium.webdriver.common.by import By
    browser.get(url)
    wait_for(lambda: "live" in browser.find_element(By.ID, "status").text, 10,
             "the page to connect to /api/events")
    assert browser.find_element(By.ID, "webcam-panel").is_displayed(), "the webcam is not shown"
    size = wait_for(lambda: browser.execute_script(
        "const v = document.getElementById('webcam'); return v.videoWidth && "
        "[v.videoWidth, v.videoHeight];"), 10, "the webcam's picture in the page")
    print("webcam shown in the page:", size)
    camera = wait_for(lambda: (lambda c: c["received"] >= frames_wanted and c)(
        get_json(url + "api/health")["camera"]), 60, "%d frames at the server" % frames_wanted)
    person = get_json(url + "api/person")
    errors = browser.execute_script("return window.werkbank.errors")
    severe = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not errors and not severe, (errors, severe)
    return camera, person


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--werkbank", required=True)
    parser.add_argument("--work", required=True, help="the test's folder (made, emptied)")
    parser.add_argument("--clip", default="13201", help="a validation clip (eval hands' split)")
    parser.add_argument("--data", default=os.environ.get("WERKBANK_SHARED_DATA") or
                        os.path.join(REPO, "..", "shared", "data"))
    parser.add_argument("--frames", type=int, default=60, help="frames the server must receive")
    args = parser.parse_args()
    chromium, driver_path = find_browser()
    base, folder = clip_folder(args.data, args.clip)
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    mjpeg = os.path.join(args.work, args.clip + ".mjpeg")
    count = make_mjpeg(folder, mjpeg)
    size = jpeg_size(os.path.join(folder, sorted(os.listdir(folder))[0]))
    boxes = hand_boxes(base, args.clip)
    print("fake camera: %s (%d frames %dx%d of clip %s, each twice), %d hand boxes" %
          (mjpeg, count, size[0], size[1], args.clip, len(boxes)))

    started = time.time()
    browser = start_browser(chromium, driver_path, "1400,1000", (
        "--use-fake-device-for-media-stream", "--use-fake-ui-for-media-stream",
        "--use-file-for-fake-video-capture=" + mjpeg))
    record = os.path.join(args.work, "served")
    try:
        server, url = start_server(args.werkbank, record)
        try:
            camera, person = watch_page(browser, url, args.frames)
        finally:
            stop_server(server)
    finally:
        browser.quit()
    print("%.1f s: camera at the server: %s" % (time.time() - started, json.dumps(camera)))
    # The page sends the camera's frames as they are (at most 427 pixels wide).
    assert (camera["last_width"], camera["last_height"]) == size, (camera, size)
    assert person and (person["width"], person["height"]) == size, (person, size)
    print("last person view: %d regions, hands %s" %
          (len(person["regions"]), json.dumps(person["hands"])))

    served = summary(hands_lines(record), boxes)
    files = summary(run_on_files(args.werkbank, folder, os.path.join(args.work, "files")), boxes)
    print("hands frames at the server: %d, with a hand %.2f, hands in a true box %.2f" % served)
    print("the clip's files (werkbank run --person, same chain): %d, %.2f, %.2f" % files)
    assert served[0] >= args.frames * 0.8, served  # the chain took most frames it was sent
    assert served[1] >= 0.8, "a hand in too few of the frames that arrived: %.2f" % served[1]
    assert served[2] >= files[2] - 0.15, (
        "the served hands lie in the clip's hand boxes less often (%.2f) than those found in its "
        "files (%.2f)" % (served[2], files[2]))
    print("ok: the browser's camera test passed in %.1f s" % (time.time() - started))


if __name__ == "__main__":
    main()

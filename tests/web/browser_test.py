#!/usr/bin/env python3
"""The live web view tested as a person would use it (issue 16).

Starts `werkbank serve --sim --loop --guided` on a free port, opens the page in headless Chromium
(Debian's chromium + chromium-driver, python3-selenium) and checks that:
  - the page loads with no script errors;
  - the hand contents shown change when the simulated person picks a part;
  - the construction plan being guided is shown with the step due marked;
  - the action models' context areas are drawn around the hands;
  - the table camera's image is shown with a labelled box per part;
  - typing "what is in my left hand?" shows the dialog's answer about what the left hand
    held when it answered;
  - updates arrive at least 10 times per second;
  - after a reload the page shows the same scene and the conversation again;
and saves a screenshot (--screenshot FILE; README.md shows docs/web-view.png).

Exit code 77 (ctest: skipped) with a message when Chromium, its driver or selenium is absent.
Usage: browser_test.py --werkbank BIN [--screenshot FILE [--picture]] [--seed N] [--speed X]
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
import urllib.error
import urllib.request

SKIP = 77


def skip(message):
    print("SKIP: " + message)
    sys.exit(SKIP)


def find_browser():
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver = shutil.which("chromedriver") or (
        "/usr/bin/chromedriver" if os.path.exists("/usr/bin/chromedriver") else None)
    if not chromium or not driver:
        skip("chromium and chromium-driver are not installed (scripts/install-deps.sh)")
    try:
        import selenium  # noqa: F401
    except ImportError:
        skip("python3-selenium is not installed for " + sys.executable +
             " (scripts/install-deps.sh; the test runs /usr/bin/python3)")
    return chromium, driver


def start_browser(chromium, driver_path, window_size, extra_flags=()):
    """Headless Chromium through its driver, with the browser's log kept (script errors);
    `extra_flags` go to Chromium too (camera_browser_test.py's fake camera)."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=" + window_size, "--disable-extensions", "--no-first-run",
                 *extra_flags):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(driver_path), options=options)


def start_server(werkbank, seed, speed):
    server = subprocess.Popen(
        [werkbank, "serve", "--sim", "--loop", "--guided", "--seed", str(seed), "--port", "0", "--speed",
         str(speed)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = server.stdout.readline()
    match = re.search(r"(http://127\.0\.0\.1:\d+/)", line)
    if not match:
        server.kill()
        raise SystemExit("werkbank serve did not print its address: " + line +
                         server.stderr.read())
    return server, match.group(1)


def get_json(url):
    with urllib.request.urlopen(url, timeout=5) as r:
        return json.loads(r.read())


def wait_for(condition, timeout, what):
    end = time.time() + timeout
    while time.time() < end:
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))


def words_of(content):
    """The colour and type words of what a hand holds ({"part": "red-round-bolt"} -> red, bolt)."""
    token = content.get("part") or content.get("assembly") or ""
    first = re.sub(r"[\[\]()#0-9]", " ", token).split()[0]  # the first part's colour-type
    colour = first.split("-")[0]
    kind = first.split("-")[-1]
    return colour, kind


def take_consistent_picture(browser, path, attempts=8):
    """For the README: a moment with a partial assembly in the left hand, the question asked
    about it and answered, all of one round. The screenshot is kept only when the hands shown
    are still the ones the answer was about (the session runs on while it is taken)."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    for attempt in range(attempts):
        wait_for(lambda: "partial" in browser.find_element(By.ID, "hand-left").text, 60,
                 "a partial assembly in the left hand")
        browser.execute_script("window.werkbank.lastReply = null")
        round_before = browser.execute_script("return window.werkbank.scene.round")
        box = browser.find_element(By.ID, "say")
        box.clear()
        box.send_keys("what is in my left hand?" + Keys.ENTER)
        reply = wait_for(lambda: browser.execute_script("return window.werkbank.lastReply"), 10,
                         "the dialog's reply")
        wait_for(lambda: browser.find_element(By.ID, "reply").text.startswith(reply["reply"]), 5,
                 "the reply shown")
        browser.save_screenshot(path)
        left = reply["hands"]["left"]
        shown = browser.find_element(By.ID, "hand-left").text
        same_round = browser.execute_script("return window.werkbank.scene.round") == round_before
        expected = "%s: %s (partial)" % (left["id"], left.get("assembly")) if left else None
        if left and left.get("kind") == "partial" and shown == expected and same_round:
            print("picture: round %d, left hand %s, reply %r (attempt %d)" %
                  (round_before, shown, reply["reply"], attempt + 1))
            return
        print("picture attempt %d: the page moved on (%r, expected %r, same round: %s)" %
              (attempt + 1, shown, expected, same_round))
        time.sleep(0.5)
    raise AssertionError("no consistent moment for the picture in %d attempts" % attempts)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--werkbank", required=True)
    parser.add_argument("--screenshot", default="")
    parser.add_argument("--picture", action="store_true",
                        help="take the screenshot while the left hand holds a partial assembly")
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--speed", type=float, default=2)
    args = parser.parse_args()
    chromium, driver_path = find_browser()
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    started = time.time()
    # The browser first (its start is the slow part), then the session, so the page sees it
    # from its beginning.
    browser = start_browser(chromium, driver_path, "1400,1350")
    print("%.1f s: browser started" % (time.time() - started))
    try:
        server, url = start_server(args.werkbank, args.seed, args.speed)
    except BaseException:
        browser.quit()
        raise
    try:
        # The page asks for the person and table views at load; before the session's first
        # ones they are a 404, which Chromium logs as an error: load it once they exist.
        def views_exist():
            try:
                return get_json(url + "api/person") and get_json(url + "api/table")
            except urllib.error.HTTPError:
                return False
        wait_for(views_exist, 20, "the session's first person and table views")
        browser.get(url)
        wait_for(lambda: "live" in browser.find_element(By.ID, "status").text, 10,
                 "the page to connect to /api/events")

        # The hand contents shown change when the simulated person picks a part.
        seen = []
        def left_hand_changed():
            text = browser.find_element(By.ID, "hand-left").text
            if not seen or seen[-1] != text:
                seen.append(text)
            return len(seen) >= 2 and any(re.match(r"[pa]\d+: ", s) for s in seen)
        wait_for(left_hand_changed, 20, "the left hand's contents to change")
        print("%.1f s: left hand shown:" % (time.time() - started), " -> ".join(seen))

        # Guided mode: the plan shown with its steps, those done ticked and the step due
        # marked, as /api/guide has it, once the person has done a step of it.
        def guide_shown():
            guide = get_json(url + "api/guide")
            if not guide or guide["current"] < 1:
                return False
            steps = browser.find_elements(By.CSS_SELECTOR, "#guide-steps li")
            due = browser.find_elements(By.CSS_SELECTOR, "#guide-steps li.current")
            done = browser.find_elements(By.CSS_SELECTOR, "#guide-steps li.done")
            return (len(steps) == len(guide["steps"]) and len(due) == 1 and
                    len(done) == guide["current"] and
                    due[0].text == "\u25b6 " + guide["steps"][guide["current"]]["said"] and
                    guide["name"] in browser.find_element(By.ID, "guide-name").text) and guide
        guide = wait_for(guide_shown, 30, "the guided plan with the step due")
        print("%.1f s: guided: the %s, step %d of %d due: %s" %
              (time.time() - started, guide["name"], guide["current"] + 1, len(guide["steps"]),
               guide["steps"][guide["current"]]["said"]))

        # The action models' context areas are drawn around the hands: one shape per area of
        # the person-camera view, each named after a model of the construction domain.
        def areas_drawn():
            return browser.execute_script(
                "const p = window.werkbank.person; if (!p || !p.context_areas.length) return null;"
                "const shapes = document.querySelectorAll('#person-overlay .context-area');"
                "return [p.context_areas.length, shapes.length,"
                "        Array.from(shapes, (e) => e.textContent)];")
        areas = wait_for(lambda: (lambda a: a and a[0] == a[1] and a)(areas_drawn()), 10,
                         "the context areas drawn")
        models = ("Pick down", "Approach", "Move away")
        assert all(any(m in title for m in models) for title in areas[2]), areas
        print("context areas drawn:", areas[1], "|", "; ".join(sorted(set(areas[2]))))

        # The table camera's image (the scene's table drawn by sim/'s table camera) with one
        # labelled box per part of /api/table's image.
        def table_drawn():
            return browser.execute_script(
                "const t = window.werkbank.table; if (!t || !t.image || !t.image.parts.length)"
                "  return null;"
                "const img = document.getElementById('table-frame');"
                "const parts = document.querySelectorAll('#table-overlay .table-part');"
                "return [!document.getElementById('table-camera').hidden, img.naturalWidth,"
                "        t.image.parts.length, parts.length,"
                "        Array.from(parts, (e) => e.textContent)];")
        table = wait_for(lambda: (lambda d: d and d[0] and d[1] == 640 and d[2] == d[3] and d)(
            table_drawn()), 10, "the table camera's image with the parts' boxes")
        print("table camera: %d parts boxed: %s" % (table[3], "; ".join(table[4])))

        # Updates are pushed at least 10 times per second while a session runs (one second
        # that lies wholly inside a round; between two rounds the scene rests for 2 s).
        rates = []
        for _ in range(20):  # the pause between two rounds lasts 2 s
            if not get_json(url + "api/health")["running"]:
                time.sleep(0.5)
                continue
            before = browser.execute_script("return window.werkbank.messages")
            time.sleep(1.0)
            after = browser.execute_script("return window.werkbank.messages")
            if get_json(url + "api/health")["running"]:
                rates.append(after - before)
                break
        print("updates in one second of a running session:", rates)
        assert rates and rates[-1] >= 10, "updates per second: %s" % rates

        # Typing the question shows the right answer.
        box = browser.find_element(By.ID, "say")
        box.send_keys("what is in my left hand?" + Keys.ENTER)
        reply = wait_for(lambda: browser.execute_script("return window.werkbank.lastReply"), 10,
                         "the dialog's reply")
        shown = wait_for(lambda: (browser.find_element(By.ID, "reply").text or "").strip() != "…"
                         and browser.find_element(By.ID, "reply").text, 5, "the reply shown")
        print("reply:", shown, "| hands then:", json.dumps(reply["hands"]))
        assert shown.startswith(reply["reply"]), (shown, reply["reply"])
        left = reply["hands"]["left"]
        if left:
            colour, kind = words_of(left)
            assert colour in shown and kind in shown, (shown, left)
        else:
            assert "empty" in shown or "nothing" in shown, shown

        # No script errors.
        errors = browser.execute_script("return window.werkbank.errors")
        severe = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
        assert not errors and not severe, (errors, severe)

        # A reload shows the same scene and the conversation again.
        browser.refresh()
        wait_for(lambda: "live" in browser.find_element(By.ID, "status").text, 10,
                 "the reloaded page to connect")
        # The turn is shown in full while its round lasts, and counted once another began.
        def transcript_shows_turn():
            text = browser.find_element(By.ID, "transcript").text
            if get_json(url + "api/scene")["round"] == reply["round"]:
                return "what is in my left hand?" in text
            return "1 turn in earlier rounds" in text
        wait_for(transcript_shows_turn, 5, "the transcript after the reload")
        # The session runs on: compare with /api/scene as it is at each look.
        def left_hand_as_scene():
            left = get_json(url + "api/scene")["scene"]["hands"]["left"]
            expected = "empty" if left is None else left["id"]
            return expected in browser.find_element(By.ID, "hand-left").text
        wait_for(left_hand_as_scene, 5,
                 "the reloaded page to show the left hand as /api/scene has it")

        if args.screenshot:
            if args.picture:
                take_consistent_picture(browser, args.screenshot)
            else:
                browser.save_screenshot(args.screenshot)
            print("screenshot:", args.screenshot)
        severe = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
        assert not severe, severe
        health = get_json(url + "api/health")
        print("health:", json.dumps(health))
    finally:
        browser.quit()
        server.terminate()
        try:
            code = server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
            raise AssertionError("werkbank serve did not stop on SIGTERM")
    assert code == 0, "werkbank serve exited with %d: %s" % (code, server.stderr.read())
    print("ok: browser test passed in %.1f s" % (time.time() - started))


if __name__ == "__main__":
    main()

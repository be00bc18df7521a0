#!/usr/bin/python3
"""A real browser drives `fracaleido preview` (label browser; docs/preview.md).

Starts the server on a copy of timelines/sphere-fold-morph.yaml, opens the URL it printed in
headless Chromium (Selenium with Debian's chromedriver), and checks what a user would see: a
picture appears; scrubbing the time bar changes it; dragging a value's slider changes it and
shows the override; "Write" puts it into the file, changing that value's line and no other byte;
saving a broken file shows its file:line:col error over the last picture; fixing it brings the
picture back; dragging on the picture orbits the camera and the wheel dollies it. Then, outside the browser: without the token, with a
foreign Host, or a POST from a foreign Origin, the server answers 403.

usage: browser_preview_test.py SOURCE_DIR FRACALEIDO [--screenshots DIR]
(runs with the system's python3, where Debian's python3-selenium is)
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains

SOURCE, FRACALEIDO = sys.argv[1], sys.argv[2]
SHOTS = sys.argv[sys.argv.index("--screenshots") + 1] if "--screenshots" in sys.argv else None
TIMEOUT = 90


def wait_for(what, check, timeout=TIMEOUT):
    end = time.time() + timeout
    while time.time() < end:
        value = check()
        if value:
            return value
        time.sleep(0.05)
    sys.exit("timed out waiting for " + what)


def status_of(url, headers=None, data=None):
    request = urllib.request.Request(url, headers=headers or {}, data=data)
    try:
        with urllib.request.urlopen(request, timeout=30) as response:
            return response.status
    except urllib.error.HTTPError as e:
        return e.code


folder = tempfile.mkdtemp()
timeline = os.path.join(folder, "t.yaml")
shutil.copy(os.path.join(SOURCE, "timelines", "sphere-fold-morph.yaml"), timeline)
good = open(timeline).read()
server = subprocess.Popen([FRACALEIDO, "preview", timeline, "--port", "0", "--resolution", "320x180"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
driver = None
try:
    line = server.stdout.readline()
    match = re.search(r"open (http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]{32}))", line)
    if not match:
        sys.exit("no URL printed: %r %s" % (line, server.stderr.read() if server.poll() is not None else ""))
    url, port, token = match.group(1), match.group(2), match.group(3)
    base = "http://127.0.0.1:%s" % port

    options = Options()
    options.add_argument("--headless=new")
    options.add_argument("--no-sandbox")
    options.add_argument("--window-size=1400,1000")
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.get(url)
    shown = lambda: driver.execute_script("return window.fracaleidoPreview && window.fracaleidoPreview.shown")

    first = wait_for("the first full-size picture", lambda: (s := shown()) and s["level"] >= 1 and s)
    print("first picture: level %d, %dx%d" % (first["level"], first["width"], first["height"]))
    if (first["width"], first["height"]) != (320, 180):
        sys.exit("the picture is %dx%d, not the preview size" % (first["width"], first["height"]))

    # The camera path from above and from the side: drawn, one position per frame, no warning.
    painted = """
        const c = document.getElementById(arguments[0]), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0, red = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0) { ++n; if (d[i] > 180 && d[i + 1] < 140) ++red; }
        return [n, red];"""
    path = wait_for("the camera path", lambda: driver.execute_script("return window.fracaleidoPreview.path"))
    if len(path["positions"]) != driver.execute_script("return window.fracaleidoPreview.info.frames"):
        sys.exit("the path has %d positions, not one per frame" % len(path["positions"]))
    for view in ("above", "side"):
        if driver.execute_script(painted, view)[0] < 30:
            sys.exit("the camera path from %s is not drawn" % view)
    if path["warnings"] or driver.find_element("id", "pathwarnings").text:
        sys.exit("path warnings for a camera that stays clear: %r" % path["warnings"])
    print("camera path: %d positions, drawn from above and from the side, no warning" % len(path["positions"]))

    # Scrub to frame 90 (3 s): the sphere fold's radius has moved, so has the picture.
    driver.execute_script("const t = document.getElementById('time'); t.value = 90;"
                          "t.dispatchEvent(new Event('input'));")
    scrubbed = wait_for("the picture at 3 s",
                        lambda: (s := shown()) and abs(s["t"] - 3.0) < 1e-6 and s["level"] >= 1 and s)
    if scrubbed["checksum"] == first["checksum"]:
        sys.exit("scrubbing to 3 s did not change the picture")
    print("scrubbed to 3 s: the picture changed")

    # Drag fractal.scale's slider: an override, and a new picture.
    moved = driver.execute_script("""
        const row = document.querySelector('.row[data-path="fractal.scale"]');
        const slider = row.querySelector('input[type=range]');
        slider.value = (+slider.value * 0.93).toString();
        slider.dispatchEvent(new Event('input'));
        return slider.value;""")
    edited = wait_for("the picture with the new scale",
                      lambda: (s := shown()) and s["generation"] > scrubbed["generation"] and s["level"] >= 1 and s)
    if edited["checksum"] == scrubbed["checksum"]:
        sys.exit("moving fractal.scale's slider did not change the picture")
    overrides = driver.find_element("id", "overrides").text
    if "fractal.scale=" not in overrides:
        sys.exit("the override is not shown: %r" % overrides)
    print("slider: fractal.scale=%s, the picture changed (%s)" % (moved, overrides))
    wait_for("the refined picture", lambda: (s := shown()) and s["level"] == 2)
    if SHOTS:
        os.makedirs(SHOTS, exist_ok=True)
        driver.save_screenshot(os.path.join(SHOTS, "preview-page.png"))

    # Write: the file changes in that value's line only, byte for byte elsewhere.
    driver.find_element("id", "write").click()
    written = wait_for("the file to be written", lambda: (t := open(timeline).read()) != good and t)
    old_lines, new_lines = good.split("\n"), written.split("\n")
    changed = [i for i, (a, b) in enumerate(zip(old_lines, new_lines)) if a != b]
    if len(old_lines) != len(new_lines) or len(changed) != 1 or "scale: %s" % moved not in new_lines[changed[0]]:
        sys.exit("write changed more than fractal.scale's line: %s" % [(old_lines[i], new_lines[i]) for i in changed])
    print("write: line %d '%s' -> '%s', every other byte the same" % (changed[0] + 1, old_lines[changed[0]].strip(),
                                                                      new_lines[changed[0]].strip()))
    wait_for("the overrides to go", lambda: driver.find_element("id", "overrides").text == "")
    good = written

    # Drag on the picture: the camera orbits round look_at (an override of camera.position).
    # First the picture of the file as written (its save is read again: a new generation).
    info = lambda: driver.execute_script("return window.fracaleidoPreview.info")
    before = wait_for("the written file's picture",
                      lambda: (s := shown()) and s["generation"] == info()["generation"] and s["level"] >= 1 and s)
    ActionChains(driver).drag_and_drop_by_offset(driver.find_element("id", "picture"), 120, 0).perform()
    wait_for("the drag's override", lambda: "camera.position=" in driver.find_element("id", "overrides").text)
    orbited = wait_for("the orbited picture",
                       lambda: (s := shown()) and s["generation"] == info()["generation"] and s["level"] >= 1 and
                       s["generation"] > before["generation"] and s)
    if orbited["checksum"] == before["checksum"]:
        sys.exit("dragging did not change the picture")
    # The wheel: a step towards look_at of a fifth of the DE at the camera.
    position = driver.execute_script("return window.fracaleidoPreview.info.values.camera.position")
    driver.execute_script("document.getElementById('picture').dispatchEvent("
                          "new WheelEvent('wheel', {deltaY: -100, cancelable: true}))")
    wait_for("the dolly", lambda: driver.execute_script(
        "return window.fracaleidoPreview.info.values.camera.position") != position)
    moved_to = driver.execute_script("return window.fracaleidoPreview.info.values.camera.position")
    print("camera: orbited by a drag, dollied by the wheel from %s to %s" % (position, moved_to))
    driver.find_element("id", "reset").click()
    wait_for("the overrides to go", lambda: driver.find_element("id", "overrides").text == "")

    # A camera inside the fractal: the path views mark it and say so.
    driver.execute_script("""fetch('/api/override', {method: 'POST', credentials: 'same-origin',
        headers: {'Content-Type': 'application/x-www-form-urlencoded'},
        body: 'path=camera.position&value=' + encodeURIComponent('[0.5, 0.5, 0.5]')});""")
    warning = wait_for("the path warning", lambda: "enters the fractal" in
                       (t := driver.find_element("id", "pathwarnings").text) and t)
    if driver.execute_script(painted, "above")[1] == 0 and driver.execute_script(painted, "side")[1] == 0:
        sys.exit("the path views do not mark the warned stretch in red")
    print("path warning shown: %s" % warning.splitlines()[0][:100])
    if SHOTS:
        driver.save_screenshot(os.path.join(SHOTS, "preview-path-warning.png"))
    driver.find_element("id", "reset").click()
    wait_for("the overrides to go", lambda: driver.find_element("id", "overrides").text == "")
    wait_for("the warning to go", lambda: driver.find_element("id", "pathwarnings").text == "")

    # A broken save: its location is shown, the last picture stays.
    with open(timeline, "w") as f:
        f.write(good.replace("fractal:", "fractal:\n  iterations: many", 1))
    error = wait_for("the error", lambda: (e := driver.find_element("id", "error")).is_displayed() and e.text)
    if not re.search(re.escape(timeline) + r":\d+:\d+: error: fractal\.iterations", error):
        sys.exit("the error does not name the file, line, column and key: %r" % error)
    print("broken file: %s" % error.splitlines()[0])
    if SHOTS:
        driver.save_screenshot(os.path.join(SHOTS, "preview-error.png"))

    # Fixed: the error goes, a picture of the new generation comes.
    before = shown()["generation"]
    with open(timeline, "w") as f:
        f.write(good)
    wait_for("the error to go", lambda: not driver.find_element("id", "error").is_displayed())
    wait_for("a picture after the fix", lambda: (s := shown()) and s["generation"] > before and s["level"] >= 1)
    print("fixed: the picture is back")

    # The door, as another site or a rebinding DNS name would knock.
    refusals = {
        "no token": status_of(base + "/api/version"),
        "foreign Host": status_of(base + "/api/version?token=" + token, {"Host": "evil.example:" + port}),
        "foreign Origin": status_of(base + "/api/override?token=" + token, {"Origin": "http://evil.example"},
                                    b"path=fractal.scale&value=2"),
        "no Origin": status_of(base + "/api/override?token=" + token, {}, b"path=fractal.scale&value=2"),
    }
    print("refusals: %s" % refusals)
    if any(code != 403 for code in refusals.values()):
        sys.exit("expected 403 for each")
    if status_of(base + "/api/version?token=" + token) != 200:
        sys.exit("the token itself is refused")
finally:
    if driver:
        driver.quit()
    server.terminate()
    server.wait(timeout=30)
    shutil.rmtree(folder, ignore_errors=True)
print("browser preview: every check passed")

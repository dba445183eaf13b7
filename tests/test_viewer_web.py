"""A recording opened in Rerun's web viewer, in headless Chromium: the blueprint's views are on screen, with their data.

The viewer paints everything on one canvas (no DOM to query), so the views are
found by their colours (`viewer/style.py`) in the part of the screen the blueprint
gives them: the world's terrain and flags top left, the control lanes below it, the
first condition's action lanes and Q-values top right, the conditions' reward lines
bottom right. Needs Playwright
(`pip install playwright`) and Debian's chromium (`apt-get install chromium`).
"""

import re
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from blendbench.viewer import style
from blendbench.viewer.files import viewer_executable
from cli_helpers import run_cli

CHROMIUM = Path("/usr/bin/chromium")
WEBGL_IN_SOFTWARE = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]
WAIT_S = 180  # for the viewer to load and draw, in software, on a shared machine
LANE_TINT = 0.22  # a state lane's colour, blended this far towards the white background
VIEWS = {  # view: its part of the screen (x from, to; y from, to: shares, from the blueprint's), and colours it shows
    "world": ((0.0, 0.5), (0.05, 0.7), {"terrain": style.TERRAIN_COLOR, "pad flags": style.PAD_COLOR}),
    "who was in control": ((0.0, 0.5), (0.78, 1.0), {"pilot": style.CONTROL_COLORS[0], "copilot": style.CONTROL_COLORS[1]}),
    "hoai: actions, Q-values": ((0.6, 1.0), (0.05, 0.5), {"left": style.ACTION_COLORS[1], "main": style.ACTION_COLORS[3]}),
    "reward and return": ((0.6, 1.0), (0.78, 1.0), {"hoai": style.condition_color(0), "abeta": style.condition_color(1)}),
}


@pytest.fixture(scope="module")
def playwright_api():
    if not CHROMIUM.is_file():
        pytest.skip(f"no {CHROMIUM} (Debian's chromium package) to open the web viewer in")
    return pytest.importorskip("playwright.sync_api", reason="Playwright is not installed (pip install playwright)")


def serve(path: Path, log: Path) -> tuple[subprocess.Popen, str]:
    """`rerun --serve-web` of `path` on free ports (its log to `log`), and the address of its web viewer, from the log."""
    with open(log, "w") as sink:
        server = subprocess.Popen([viewer_executable(), "--serve-web", "--web-viewer-port", "0", "--port", "0", str(path)],
                                  stdout=sink, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and server.poll() is None:
        found = re.search(r"connect at (http://\S+)", re.sub(r"\x1b\[[0-9;]*m", "", log.read_text()))
        if found:
            return server, found.group(1)
        time.sleep(0.2)
    server.kill()
    raise AssertionError(f"rerun --serve-web hosted no web viewer within 30 s: {log.read_text()}")


def missing(screenshot: np.ndarray) -> list[str]:
    """`view: colour` for each view's colour not found in its part of `screenshot` (an RGB array)."""
    height, width = screenshot.shape[:2]
    absent = []
    for view, ((x0, x1), (y0, y1), colours) in VIEWS.items():
        part = screenshot[int(y0 * height):int(y1 * height), int(x0 * width):int(x1 * width)]
        absent += [f"{view}: {name}" for name, colour in colours.items() if not _shows(part, int(colour))]
    return absent


def _shows(pixels: np.ndarray, rgba: int, tolerance: int = 12, at_least: int = 20) -> bool:
    """Whether at least `at_least` pixels have the colour, as a line paints it or as a state lane does (22% lighter)."""
    rgb = np.array([(rgba >> 24) & 255, (rgba >> 16) & 255, (rgba >> 8) & 255])
    return any(int(np.all(np.abs(pixels.astype(int) - shade) <= tolerance, axis=-1).sum()) >= at_least
               for shade in (rgb, rgb + (255 - rgb) * LANE_TINT))


def test_the_web_viewer_shows_the_blueprints_views(tmp_path, playwright_api):
    from PIL import Image

    recording = tmp_path / "two.rrd"
    out = run_cli("comparison.conditions=[{name: hoai}, {name: abeta, beta: 0.5}]", "episodes=2", "logger=rerun",
                  f"logger.path={recording}", "leaderboard.write=false", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    server, address = serve(recording, tmp_path / "serve.log")
    shot = tmp_path / "viewer.png"
    absent = list(VIEWS)
    try:
        with playwright_api.sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=WEBGL_IN_SOFTWARE)
            page = browser.new_page(viewport={"width": 1600, "height": 1000})
            page.goto(f"{address}&renderer=webgl")
            deadline = time.monotonic() + WAIT_S  # the viewer's wasm loads, then the recording streams in
            while absent and time.monotonic() < deadline:
                page.wait_for_timeout(2000)
                try:
                    page.screenshot(path=str(shot))
                except playwright_api.TimeoutError:  # a busy machine: software WebGL drew no frame in 30 s
                    continue
                absent = missing(np.asarray(Image.open(shot).convert("RGB")))
            browser.close()
    finally:
        server.kill()
        server.wait()
    assert not absent, f"not on screen after {WAIT_S} s: {', '.join(absent)} (the last screenshot: {shot})"

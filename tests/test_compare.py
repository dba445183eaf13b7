"""`blendbench-compare DIR` (issue 27, item 2) on a tiny sweep made through the real `blendbench -m`, and the start-up of
`blendbench-publish` and `blendbench-compare` (item 5: no heavy import before it is used)."""

import base64
import csv
import importlib.util
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest

from cli_helpers import run_cli

BIN = Path(sys.executable).parent
CHROMIUM = Path("/usr/bin/chromium")


class Page(HTMLParser):
    """What a report holds: its headings, its table cells, its images' sources, every external reference."""

    def __init__(self):
        super().__init__()
        self.headings, self.cells, self.images, self.external, self._open = [], [], [], [], None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "img":
            self.images.append(attrs["src"])
        if tag in ("script", "link") or any(str(v).startswith(("http:", "https:", "//")) for v in attrs.values()):
            self.external.append((tag, attrs))
        if tag == "td":
            self.cells.append("")
        self._open = tag if tag in ("h1", "h2", "h3", "td") else self._open

    def handle_endtag(self, tag):
        self._open = None if tag == self._open else self._open

    def handle_data(self, data):
        if self._open in ("h1", "h2", "h3"):
            self.headings.append(data)
        elif self._open == "td":
            self.cells[-1] += data  # a cell's text, its <sub> included


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    """Two arbitrators (the pilot alone, Aβ at 0.5) and the copilot alone × 10 episodes, laggy pilot, in one folder."""
    root = tmp_path_factory.mktemp("compare")
    board = f"leaderboard.path={root / 'b' / 'lunarlander.csv'}"
    for arbitrators in (["+arbitrator=bl,abeta", "beta=0.5"], ["+arbitrator=ai"]):
        done = run_cli("-m", *arbitrators, "pilot=laggy", "episodes=10", "bootstrap=100", board, cwd=root)
        assert done.returncode == 0, done.stderr
    return root / "b"


def compare(*args):
    return subprocess.run([str(BIN / "blendbench-compare"), *map(str, args)], capture_output=True, text=True, timeout=300)


def paired_csv(folder: Path) -> list[dict]:
    with (folder / "lunarlander-paired.csv").open() as f:
        return list(csv.DictReader(f))


def test_compare_prints_the_paired_verdicts_and_writes_a_report_that_needs_no_network(sweep):
    done = compare(sweep)
    assert done.returncode == 0, done.stderr
    assert "rendering " in done.stdout and "## The paper's H1, tested paired" in done.stdout
    [row] = [line for line in done.stdout.splitlines() if line.startswith("| laggy | 0.5 |")]
    assert row.count("p<sub>Holm</sub>") == 4 and row.endswith(("| does not hold |", "| **holds** |"))
    page = Page()
    page.feed((sweep / "report.html").read_text())
    assert "The paper's H1, tested paired" in page.headings and "pilot = laggy" in page.headings
    assert {"bl", "ai", "abeta beta=0.5"} <= set(page.cells)
    verdicts = [c for c in page.cells if "pHolm" in c]  # <sub>Holm</sub> kept as a tag, not escaped text
    assert len(verdicts) == 4 and all(c.endswith((": n.s.", ": better", ": worse")) for c in verdicts)
    [image] = page.images  # laggy's β plot, inlined
    assert image.startswith("data:image/png;base64,") and base64.b64decode(image.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    assert page.external == []
    assert not (sweep / "README.md").exists()


def test_compare_is_the_render_of_publish_render_only(sweep):
    assert compare(sweep).returncode == 0
    by_compare = paired_csv(sweep)
    done = subprocess.run([str(BIN / "blendbench-publish"), "--out", str(sweep), "--render-only"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert paired_csv(sweep) == by_compare and {r["baseline"] for r in by_compare} == {"bl", "ai"}
    (sweep / "README.md").unlink()


def test_compare_against_a_baseline_you_name(sweep):
    done = compare(sweep, "--baseline", "abeta beta=0.5")
    assert done.returncode == 0, done.stderr
    assert "| pilot | condition | reward vs abeta beta=0.5 | success vs abeta beta=0.5 | on pad vs abeta beta=0.5 |" in done.stdout
    rows = paired_csv(sweep)
    assert {r["baseline"] for r in rows} == {"abeta beta=0.5"} and {r["condition"] for r in rows} == {"bl", "ai"}
    assert len(rows) == 2 * 4  # bl and ai, each on the 4 metrics


def test_an_unknown_baseline_or_folder_is_one_line(sweep, tmp_path):
    for args, words in (([sweep, "--baseline", "abeta beta=0.9"], "its labels: abeta beta=0.5, ai, bl"),
                        ([tmp_path / "none"], "is not a folder"), ([tmp_path], "no task board with per-episode records")):
        done = compare(*args)
        assert done.returncode == 2 and done.stderr.count("\n") == 1 and words in done.stderr, done.stderr


@pytest.mark.skipif(importlib.util.find_spec("playwright") is None or not CHROMIUM.exists(),
                    reason="needs Playwright (pip install playwright) and Debian's chromium at /usr/bin/chromium")
def test_the_report_opens_in_a_headless_browser_offline(sweep):
    from playwright.sync_api import sync_playwright

    assert compare(sweep).returncode == 0
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM))
        context = browser.new_context(offline=True)
        page = context.new_page()
        page.goto((sweep / "report.html").as_uri())
        assert page.locator("table").count() >= 2 and page.locator("h2", has_text="pilot = laggy").count() == 1
        assert page.evaluate("Array.from(document.images).every(img => img.complete && img.naturalWidth > 0)")
        browser.close()


def test_the_page_escapes_text_keeps_sub_and_names_a_missing_image(tmp_path):
    from blendbench.reports.html import page

    png = b"\x89PNG\r\n\x1a\n"
    (tmp_path / "a.png").write_bytes(png)
    html = page(["# A <b> & c", "", "| x | y |", "|---|---|", "| `ida` | p<sub>Holm</sub> 0.01: **better** |", "",
                 "![plot](a.png)", "", "![gone](gone.png)", "", "- one", "- two"], tmp_path, "t")
    assert "<h1>A &lt;b&gt; &amp; c</h1>" in html
    assert "<td><code>ida</code></td><td>p<sub>Holm</sub> 0.01: <strong>better</strong></td>" in html
    assert f'src="data:image/png;base64,{base64.b64encode(png).decode()}"' in html
    assert "(missing image: gone.png)" in html and "<ul>\n<li>one</li>\n<li>two</li>\n</ul>" in html


def test_help_loads_no_heavy_module():
    """`--help` of publish and compare imports neither scipy, matplotlib nor pyarrow (the render and the sweeps load them)."""
    code = ("import sys, blendbench.cli.publish, blendbench.cli.compare; "
            "print(sorted(m for m in ('scipy', 'matplotlib', 'pyarrow', 'blendbench.reports.sections') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.stdout.strip() == "[]", done.stderr
    for command in ("blendbench-publish", "blendbench-compare"):
        done = subprocess.run([str(BIN / command), "--help"], capture_output=True, text=True, timeout=120)
        assert done.returncode == 0 and "examples:" in done.stdout and "it writes" in done.stdout, done.stderr

"""report.html in a real browser (Debian's Chromium, headless): it loads without console errors,
every figure is there and drawn, the headings are in the paper's order; a full-page screenshot is
kept under target/ as CI's artifact."""

import os
import re
import shutil
import subprocess
import tempfile
from html.parser import HTMLParser
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[4]
RIDELAB = os.environ.get("RIDELAB", str(ROOT / "target" / "release" / "ridelab"))
CHROMIUM = os.environ.get("CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--enable-logging=stderr", "--v=0"]


class Page(HTMLParser):
    """The h2 headings and, per <figure>, how many drawing elements its SVG has."""

    def __init__(self):
        super().__init__()
        self.headings, self.figures, self._in_h2, self._fig = [], [], False, None

    def handle_starttag(self, tag, attrs):
        if tag == "h2":
            self._in_h2 = True
            self.headings.append("")
        elif tag == "figure":
            self._fig = 0
        elif self._fig is not None and tag in ("path", "polyline", "line", "rect", "circle", "text"):
            self._fig += 1

    def handle_endtag(self, tag):
        if tag == "h2":
            self._in_h2 = False
        elif tag == "figure":
            self.figures.append(self._fig)
            self._fig = None

    def handle_data(self, data):
        if self._in_h2:
            self.headings[-1] += data


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    if CHROMIUM is None:
        pytest.fail("no chromium: install Debian's chromium (.ci/run does) or set CHROMIUM")
    out = tmp_path_factory.mktemp("report")
    r = subprocess.run([RIDELAB, "reproduce", "--quick", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out / "report.html"


def chromium(*args):
    with tempfile.TemporaryDirectory() as profile:
        return subprocess.run([CHROMIUM, *FLAGS, f"--user-data-dir={profile}", *args],
                              capture_output=True, text=True, timeout=180)


def test_the_report_loads_with_every_figure_in_the_papers_order(report):
    r = chromium("--dump-dom", report.as_uri())
    assert r.returncode == 0, r.stderr[-2000:]
    errors = [l for l in r.stderr.splitlines() if "CONSOLE" in l and re.search(r"error|Uncaught", l, re.I)]
    assert errors == [], errors
    page = Page()
    page.feed(r.stdout)
    svgs = list(report.parent.rglob("*.svg"))
    assert len(page.figures) == len(svgs) >= 20
    assert all(n and n > 10 for n in page.figures), page.figures
    order = ["Contents", "The paper's statements", "Options", "Fig. 2b", "Fig. 4", "Fig. 6", "Fig. 7", "Fig. 8",
             "Fig. 11", "Beyond the paper: the seat by the standards", "Beyond the paper: what damper",
             "Parameters used"]
    firsts = [next(i for i, h in enumerate(page.headings) if h.startswith(o)) for o in order]
    assert firsts == sorted(firsts), page.headings
    # The seat-test table as the browser built it: a header and EM1-EM9 × two test persons, with
    # a column per controller and a number in every cell.
    section = r.stdout[r.stdout.index('id="seat_test"'):]
    table = section[section.index("<table"):section.index("</table>")]
    rows = re.findall(r"<tr>(.*?)</tr>", table, re.S)
    assert len(rows) == 19, len(rows)
    assert all(len(re.findall(r"<td>", row)) == 10 for row in rows[1:]), rows[1]
    assert all(re.search(r"\d\.\d{3}", row) for row in rows[1:])
    # The design study's table: the paper's two rows and six searched designs, nine columns each,
    # after its verdict.
    section = r.stdout[r.stdout.index('id="study"'):]
    assert "What control buys" in section[:section.index("<table")]
    table = section[section.index("<table"):section.index("</table>")]
    rows = re.findall(r"<tr>(.*?)</tr>", table, re.S)
    assert len(rows) == 9, len(rows)
    assert all(len(re.findall(r"<td", row)) == 9 for row in rows[1:]), rows[1]


def test_a_full_page_screenshot_is_kept(report):
    shot = ROOT / "target" / "report-screenshot.png"
    shot.parent.mkdir(exist_ok=True)
    r = chromium(f"--screenshot={shot}", "--window-size=1280,24000", "--hide-scrollbars", report.as_uri())
    assert r.returncode == 0, r.stderr[-2000:]
    assert shot.stat().st_size > 100_000

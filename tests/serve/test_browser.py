"""The whole flow in headless Chromium (Debian's ``chromium``, driven by Playwright): log
in, open a problem, see the preview as you type, check a right, a wrong and a hostile
answer, and the instructor's gradebook. Screenshots are saved in the test's temporary
folder."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys

import pytest

from .conftest import RIGHT
from .live import ROOT, serving

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
#: Debian's Chromium in a container: no sandbox, GPU, network services or first-run UI.
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]

playwright = pytest.importorskip("playwright.sync_api", reason="Playwright is not installed "
                                 "(pip install '.[test]'): the browser tests are NOT run")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (Debian: "
                                "apt-get install chromium): the browser tests are NOT run")


@pytest.fixture(scope="module")
def classroom(problems, tmp_path_factory):
    """A server with tokens for ada and the instructor: ``(server, tokens)``."""
    folder = tmp_path_factory.mktemp("class")
    db = f"sqlite:///{folder / 'class.sqlite'}"
    roster = folder / "roster.csv"
    roster.write_text("student,name\nada,Ada Lovelace\n")
    issued = subprocess.run([sys.executable, "-m", "dynsym", "serve", str(problems),
                             "--db", db, "--issue-tokens", str(roster)], cwd=ROOT,
                            capture_output=True, text=True, check=True)
    prof = issued.stdout.split("instructor token: ")[1].strip()
    ada = (folder / "roster.tokens.csv").read_text().splitlines()[1].split(",")[-1]
    with serving(problems, db) as server:
        yield server, {"ada": ada, "prof": prof}


@pytest.fixture(scope="module")
def browser():
    with playwright.sync_playwright() as driver:
        chromium = driver.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


def _log_in(page, url, token):
    page.goto(url + "/login")
    page.fill("#token", token)
    page.click("button[type=submit]")


def _answer(page, name, text, typed=False):
    """Type (key by key) or paste ``text`` into the input of ``name``; its block."""
    box = page.locator(f'input.answer[data-name="{name}"]')
    if typed:
        box.fill("")
        box.press_sequentially(text, delay=5)
    else:
        box.fill(text)
    return page.locator(f'.find[data-name="{name}"]')


def test_a_student_checks_answers_and_the_instructor_sees_them(classroom, browser, tmp_path):
    server, tokens = classroom
    page = browser.new_page(viewport={"width": 1000, "height": 1400})
    alerts = []
    page.on("dialog", lambda dialog: (alerts.append(dialog.message), dialog.dismiss()))
    _log_in(page, server.url, tokens["ada"])
    page.click('a[href="/problems/slotted"]')
    page.wait_for_selector(".find .tex .katex")           # the finds set by KaTeX
    assert page.locator("h1").inner_text() == "Example 1.6 -- Slotted guide"

    find = _answer(page, "v", "[-3, 3*sqrt(3), 0", typed=True)
    find.locator(".preview.error").wait_for()
    assert find.locator(".preview").inner_text().startswith("column 1: '[' is never closed")
    find = _answer(page, "v", RIGHT["v"])
    find.locator(".preview .katex").wait_for()
    assert find.locator(".preview annotation").text_content() == \
        r"\left( -3, \  3 \sqrt{3}, \  0\right)"             # KaTeX keeps the source
    _answer(page, "a", "36*N.y")                            # the sign is wrong
    hostile = "<img src=x onerror=alert(1)><script>alert(2)</script>"
    _answer(page, "sdot", hostile)
    _answer(page, "a_n", RIGHT["a_n"]).locator(".preview .katex").wait_for()
    page.screenshot(path=tmp_path / "preview.png", full_page=True)

    page.click("button[type=submit]")
    playwright.expect(page.locator("#score")).to_have_text(re.compile("^score: "))
    results = {name: page.locator(f'.find[data-name="{name}"] .result')
               for name in ("v", "a", "sdot", "a_n")}
    assert results["v"].inner_text() == "correct (score 1): correct (symbolic)"
    assert "sign error" in results["a"].inner_text()
    assert results["a"].get_attribute("class") == "result wrong"
    assert "unusable answer" in results["sdot"].inner_text()
    assert page.locator("#score").inner_text() == "score: 0.5"
    assert alerts == [] and page.locator(".find img").count() == 0
    page.screenshot(path=tmp_path / "feedback.png", full_page=True)

    teacher = browser.new_page(viewport={"width": 1200, "height": 800})
    _log_in(teacher, server.url, tokens["prof"])
    teacher.wait_for_selector("#gradebook")
    row = teacher.locator("#gradebook tbody tr").first.inner_text()
    assert row.startswith("ada\tslotted\t0.5\t0.5\t1")
    assert "sdot: unusable answer" in row and "a: component N.y is wrong: sign error" in row
    teacher.screenshot(path=tmp_path / "gradebook.png", full_page=True)
    with teacher.expect_download() as download:
        teacher.click('a[href="/instructor/gradebook.csv?format=canvas"]')
    assert download.value.suggested_filename == "gradebook-canvas.csv"
    page.close()
    teacher.close()


def test_math_in_the_statement_is_set_by_katex(classroom, browser, tmp_path):
    server, tokens = classroom
    page = browser.new_page(viewport={"width": 900, "height": 500})
    _log_in(page, server.url, tokens["ada"])
    page.goto(server.url + "/problems/spin")
    title = page.locator("h1 .katex annotation")
    title.wait_for(state="attached")
    assert title.text_content() == r"\omega = 3"
    assert page.locator("h1").inner_text().startswith("A disc spins at")
    page.screenshot(path=tmp_path / "statement.png")
    page.close()

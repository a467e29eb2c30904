"""report.html opened in a real headless Chromium (Debian's chromium and chromium-driver; .ci/run installs them)."""

from __future__ import annotations

import os
import shutil

import pytest
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

from vdstudy.report.render import render_report

from .test_report import _results, study  # noqa: F401 (study is a fixture)

CHROMIUM, CHROMEDRIVER = shutil.which("chromium"), shutil.which("chromedriver")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)

MISSING = "needs Chromium and its driver (Debian: apt-get install chromium chromium-driver; .ci/run installs them)"


@pytest.fixture
def browser(tmp_path):
    """Headless Chromium driven through chromedriver (both given by path: Selenium fetches nothing). Skipped
    without them, except where VDSTUDY_REQUIRE_BROWSER=1 (CI): there a missing browser fails the test."""
    if not (CHROMIUM and CHROMEDRIVER):
        if os.environ.get("VDSTUDY_REQUIRE_BROWSER") == "1":
            pytest.fail(f"a browser is required here (VDSTUDY_REQUIRE_BROWSER=1): {MISSING}")
        pytest.skip(MISSING)
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in (*FLAGS, f"--user-data-dir={tmp_path / 'chromium-profile'}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(options=options, service=Service(CHROMEDRIVER))
    yield driver
    driver.quit()


def test_report_renders_tables_and_figures_without_console_errors(tmp_path, study, browser):  # noqa: F811
    out = tmp_path / "out" / "report.html"
    render_report(study, _results(tmp_path, study), out)
    browser.get(out.as_uri())
    assert browser.title == "Quarter car over three obstacles"
    table = browser.find_element(By.CSS_SELECTOR, "table.paper-table")
    assert table.is_displayed() and table.size["height"] > 100
    cells = [cell.text for cell in table.find_elements(By.CSS_SELECTOR, "tbody td")]
    assert cells[:3] == ["-20.3", "-21", "+0.7"]  # suspension, 1st obst., min: ours, the paper's, ours − paper
    figure = browser.find_element(By.CSS_SELECTOR, "figure svg")
    assert figure.is_displayed() and figure.size["width"] > 300 and figure.size["height"] > 200
    assert len(figure.find_elements(By.CSS_SELECTOR, "path")) > 50  # curves, axes and labels drawn as paths
    assert [h.text for h in browser.find_elements(By.CSS_SELECTOR, "h2")][:2] == [
        "What was run",
        "Extremes per obstacle",
    ]
    assert table.value_of_css_property("border-top-style") == "solid"  # the inlined stylesheet applies
    errors = [entry for entry in browser.get_log("browser") if entry["level"] in ("SEVERE", "WARNING")]
    assert errors == []

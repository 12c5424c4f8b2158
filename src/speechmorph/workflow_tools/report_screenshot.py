"""A screenshot of Snakemake's HTML report, opened in headless chromium (Playwright), showing one
result with its caption: how a reader sees the report without a desktop browser.

    python -m speechmorph.workflow_tools.report_screenshot report.html out.png --category MMM --result figure_6-1

Makes the report first with ``snakemake all --report report.html`` (the run's ``--configfile``).
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path


def screenshot(report: Path, out: Path, category: str, result: str, *, width: int = 1400, height: int = 1000) -> str:
    """Open ``report``, the ``category``'s ``result`` (a substring of its path) with its caption;
    write ``out`` (PNG) and return the caption's text."""
    from playwright.sync_api import sync_playwright

    chromium = shutil.which("chromium")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
        page = browser.new_page(viewport={"width": width, "height": height})
        page.goto(Path(report).resolve().as_uri())
        page.get_by_text(category, exact=True).click()
        row = page.locator("tr", has_text=result).first
        buttons = row.locator("a, button")
        buttons.nth(buttons.count() - 1).click()             # the result's page: its caption and path
        page.wait_for_timeout(1000)
        shown = page.get_by_text("PATH").locator("xpath=following-sibling::*[1]").locator("a, button")
        if shown.count():
            shown.first.click()                               # show the result beside it (a zipped report loads it)
        page.wait_for_timeout(2500)
        caption = page.get_by_text("DESCRIPTION").locator("xpath=following-sibling::*[1]").inner_text()
        page.screenshot(path=str(out))
        browser.close()
    return caption


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("report", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--category", required=True, help="a category of the report's results, e.g. MMM")
    ap.add_argument("--result", required=True, help="part of the result's file name, e.g. figure_6-1")
    args = ap.parse_args(argv)
    print(f"wrote {args.out}; caption: {screenshot(args.report, args.out, args.category, args.result)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

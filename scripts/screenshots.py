"""Screenshots of two run pages of an HTML report, for the README and the
docs: the best vertical jump and the best broad jump in the database, each
page whole at 1400 px wide, in headless chromium (Debian's chromium,
chromium-driver, python3-selenium).

    PYTHONPATH=build/python python3 scripts/screenshots.py out/html out/jumpsweep.db --out out/screenshots

Writes vertical.png and broad.png (a task with no ok run is skipped, said so).
"""
import argparse
import os
import sys

import jumpsweep as js

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("html", help="the report's folder (jumpsweep report --format html --out DIR)")
parser.add_argument("db")
parser.add_argument("--out", default="out/screenshots")
parser.add_argument("--width", type=int, default=1400)
args = parser.parse_args()

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

store = js.Store(args.db)
pages = {}
for task in ("vertical", "broad"):
    best = store.query(where=["status = ok", f"task = {task}"], columns=["key", "performance_m"],
                       order_by="-performance_m", limit=1)
    if best.empty:
        print(f"screenshots: no ok {task} run in {args.db}: skipped")
        continue
    page = os.path.join(args.html, "runs", best["key"][0][:12] + ".html")
    if not os.path.exists(page):
        sys.exit(f"screenshots: {page} is missing: is {args.html} the report of {args.db}?")
    pages[task] = page

os.makedirs(args.out, exist_ok=True)
opts = webdriver.ChromeOptions()
opts.binary_location = "/usr/bin/chromium"
for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
          f"--window-size={args.width},1000"):
    opts.add_argument(a)
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
try:
    for task, page in pages.items():
        driver.get("file://" + os.path.abspath(page))
        height = driver.execute_script("return document.documentElement.scrollHeight;")
        driver.set_window_size(args.width, min(height + 100, 16000))
        shot = os.path.join(args.out, f"{task}.png")
        driver.save_screenshot(shot)
        print(f"screenshots: {shot} ({os.path.basename(page)}, {args.width} x {height} px)")
finally:
    driver.quit()

#!/usr/bin/python3
"""Checks an HTML report against the CSV report of the same database.

html_report_check.py numbers HTML_DIR CSV_DIR
    Every paper table of HTML_DIR/index.html equals CSV_DIR/tableN.csv cell
    by cell (engine and paper text), every link in a table cell is an
    existing run page, every link of index.html resolves, and every row and
    column of a paper table with two or more distinct runs has its
    comparison page compare/<table>-row<R>.html or -col<C>.html listing
    exactly those runs (data-runs) in the table's order.
html_report_check.py static HTML_DIR
    Every page (index.html, runs/*.html, compare/*.html) refers to nothing
    on the network (no http:, https: or // address in a src, href or url(),
    none in the assets or the runs' data files), runs no script but the
    shared one and, on a run page, its own data file (each <script> is
    src="[../]assets/report.js" or src="<key12>.js", relative and present),
    links only the shared style sheet, and every run page with its data file
    is at most RUN_PAGE_BYTES (24 KB).
html_report_check.py paged HTML_DIR PER_PAGE DB
    A report written with --runs-per-page PER_PAGE: see check_paged.
html_report_check.py browser HTML_DIR SCREENSHOT [DB]
    Opens index.html and every run page in headless chromium (selenium):
    no console errors, every <img> loaded (naturalWidth > 0), a screenshot
    of index.html; prints the page's render time. At window widths 1400 and
    800 px no page is wider than the window (scrollWidth <= innerWidth).
    The checks run after the page's script: every run page with a stored
    time series has its six plots drawn (svg.plot, each with a path of
    points), the motion's animation (svg.motion with data-frames >= 2, its
    leg moving between two looks 0.3 s apart), the film strip and its phase
    timeline (svg.phases). With DB (the report's database) the film strip's
    figure is the engine's: heel and toe heights in each key frame are the
    stored gap_heel_m and gap_toe_m (report.js repeats the figure's
    geometry). With DB (the
    report's database, read with sqlite3): each run page's summary card shows
    the run's performance_m (4 decimals; data-value-m within 1e-12), and
    each ok run's value in index.html's "All runs" is its performance_m
    (broad runs: the distance). Each comparison page (compare/*.html) has
    a legend row per run it lists, each row's value the run's performance_m
    (with DB), each of its plots a line per run, a film strip per run, and
    links that resolve. Each heat map of index.html has one best cell
    (td.best), whose value is the largest of the map's cells, and a colour
    scale in m; with DB each ok co-design run whose design holds
    spring.stiffness and spring.activation_angle_deg is marked (a.codesign)
    on a heat map over those keys, in the row and column nearest its design.
    The comparison pages and index.html are checked for layout as the run
    pages are. Exit 77 without chromium, chromedriver or selenium.
"""
import csv
import json
import os
import re
import sqlite3
import sys
import time
from html.parser import HTMLParser


class PaperTables(HTMLParser):
    """The tables with class paper-table: {id: [[label, engine, paper, ...], ...]} and their links."""

    def __init__(self):
        super().__init__()
        self.tables, self.links = {}, []
        self.table = None   # id of the paper table being read
        self.row = None     # the row being read
        self.field = None   # "label", "engine", "paper-value": what text goes where
        self.text = ""

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        classes = (a.get("class") or "").split()
        if tag == "table" and "paper-table" in classes:
            self.table = a["id"]
            self.tables[self.table] = []
        if self.table is None:
            return
        if tag == "tr":
            self.row = []
        elif tag == "th" and self.row is not None:
            self.field, self.text = "label", ""
        elif tag == "span" and ("engine" in classes or "paper-value" in classes):
            self.field, self.text = ("engine" if "engine" in classes else "paper-value"), ""
        elif tag == "a" and "href" in a:
            self.links.append(a["href"])

    def handle_endtag(self, tag):
        if self.table is None:
            return
        if tag == "table":
            self.table = None
        elif tag == "tr" and self.row is not None:
            self.tables[self.table].append(self.row)
            self.row = None
        elif (tag == "th" and self.field == "label") or (tag == "span" and self.field in ("engine", "paper-value")):
            self.row.append(self.text)
            self.field = None

    def handle_data(self, data):
        if self.field:
            self.text += data


def check_numbers(html_dir, csv_dir):
    p = PaperTables()
    with open(os.path.join(html_dir, "index.html"), encoding="utf-8") as f:
        p.feed(f.read())
    failures, cells = [], 0
    names = sorted(n for n in os.listdir(csv_dir) if n.endswith(".csv"))
    if not names:
        failures.append("no CSV tables in " + csv_dir)
    for name in names:
        table = name[:-4]
        with open(os.path.join(csv_dir, name), encoding="utf-8") as f:
            rows = [r for r in csv.reader(line for line in f if not line.startswith("# "))]
        header, body = rows[0], rows[1:]
        html_rows = p.tables.get(table)
        if html_rows is None:
            failures.append(f"{table}: not in index.html")
            continue
        # The HTML header row holds the corner and column names; its body the cells.
        html_body = html_rows[1:]
        if len(html_body) != len(body):
            failures.append(f"{table}: {len(html_body)} rows in HTML, {len(body)} in CSV")
        for r, (h, c) in enumerate(zip(html_body, body)):
            if h != c:
                failures.append(f"{table} row {r}: HTML {h} != CSV {c}")
            cells += len(c) - 1
        if len(html_rows[0]) != 1 + (len(header) - 1) // 2:
            failures.append(f"{table}: header {html_rows[0]} vs CSV {header}")
    run_links = [l for l in p.links if l.startswith("runs/")]
    # Every link of the page (tables, heat maps, status, comparisons) must resolve.
    with open(os.path.join(html_dir, "index.html"), encoding="utf-8") as f:
        index = f.read()
    all_links = re.findall(r'href="((?:runs|compare)/[^"#]+)"', index)
    failures += check_compare_groups(html_dir, index)
    for link in sorted(set(p.links + all_links)):
        if not os.path.isfile(os.path.join(html_dir, link)):
            failures.append(f"link {link} does not resolve to a file")
    if not run_links:
        failures.append("no table cell links to a run")
    for f in failures:
        print("FAIL:", f)
    print(f"numbers: {cells} cells of {len(names)} tables equal the CSV; {len(run_links)} cell links "
          f"and {len(all_links)} links in all resolve")
    return 1 if failures else 0


def check_compare_groups(html_dir, index):
    """Each paper table's rows and columns with >= 2 distinct runs (a set
    already listed not repeated, "Best" rows left out) have their comparison
    page listing those runs, in order (engine/report/html_compare.cpp)."""
    failures = []
    for table, body in re.findall(r'<table class="paper-table" id="([^"]+)">.*?<tbody>(.*?)</tbody>', index, re.S):
        # Row numbers count every row (a "Best" row included), as the engine's do.
        rows = [(number, [re.findall(r'href="runs/([0-9a-f]{12})\.html"', c)
                          for c in re.findall(r"<td>(.*?)</td>", cells, re.S)])
                for number, (label, cells) in enumerate(
                    re.findall(r'<tr><th scope="row">(.*?)</th>(.*?)</tr>', body, re.S), 1)
                if not label.startswith("Best")]
        groups, seen = [(f"{table}-row{number}", [k for c in cells for k in c]) for number, cells in rows], []
        width = max((len(c) for _, c in rows), default=0)
        for col in range(width):
            groups.append((f"{table}-col{col + 1}", [k for _, c in rows if col < len(c) for k in c[col]]))
        for name, keys in groups:
            keys = list(dict.fromkeys(keys))
            if len(keys) < 2 or keys in seen:
                continue
            seen.append(keys)
            page = os.path.join(html_dir, "compare", name + ".html")
            if not os.path.isfile(page):
                failures.append(f"no comparison page compare/{name}.html for the runs {keys}")
                continue
            with open(page, encoding="utf-8") as f:
                m = re.search(r'<div id="compare" data-runs="([^"]*)">', f.read())
            listed = m.group(1).split(",") if m else []
            if listed != keys:
                failures.append(f"compare/{name}.html lists {listed}, the table's runs {keys}")
            if f'href="compare/{name}.html"' not in index:
                failures.append(f"index.html does not link compare/{name}.html")
    return failures


WIDTHS = (1400, 800)  # px
RUN_PAGE_BYTES = 24 * 1024  # a run page's bound: its own data only (reproduce.sh's are 15-20 KB)
NETWORK = re.compile(r"""(?:src|href)\s*=\s*["']?\s*(?:[a-z]+:)?//|url\(\s*["']?\s*(?:[a-z]+:)?//|https?:""", re.I)
SCRIPT = re.compile(r"<script\b([^>]*)>", re.I)


def check_static(html_dir):
    """No network reference, no script but the shared one and the data, run pages within bounds."""
    failures = []
    pages = [("", os.path.join(html_dir, "index.html"))] + [
        ("../", os.path.join(html_dir, d, n)) for d in ("runs", "compare")
        for n in sorted(os.listdir(os.path.join(html_dir, d))) if n.endswith(".html")]
    data_files = [os.path.join("runs", n) for n in sorted(os.listdir(os.path.join(html_dir, "runs")))
                  if n.endswith(".js")]
    assets = os.path.join(html_dir, "assets")
    if not os.path.isfile(os.path.join(assets, "report.js")) or not os.path.isfile(os.path.join(assets, "report.css")):
        failures.append("no assets/report.js and assets/report.css")
    for name in [os.path.join("assets", n) for n in sorted(os.listdir(assets))] if os.path.isdir(assets) else []:
        with open(os.path.join(html_dir, name), encoding="utf-8") as f:
            text = f.read()
        for bad in ("http:", "https:", "fetch(", "XMLHttpRequest", "@import", "import("):
            if bad in text:
                failures.append(f"{name}: refers to the network ({bad})")
    for name in data_files:
        with open(os.path.join(html_dir, name), encoding="utf-8") as f:
            text = f.read()
        if not (text.startswith("jumpsweepRun({") and text.endswith("});\n")):
            failures.append(f"{name}: not a data file (jumpsweepRun({{...}});)")
            continue
        try:
            json.loads(text[len("jumpsweepRun("):-len(");\n")])
        except ValueError as e:
            failures.append(f"{name}: its data is not JSON: {e}")
    for root, page in pages:
        with open(page, encoding="utf-8") as f:
            text = f.read()
        rel = os.path.relpath(page, html_dir)
        for m in NETWORK.finditer(text):
            failures.append(f"{rel}: a network reference: {text[m.start():m.start() + 60]!r}")
        own_data = os.path.basename(page)[:-len(".html")] + ".js" if rel.startswith("runs") else None
        for m in SCRIPT.finditer(text):
            attrs = m.group(1).strip()
            src = re.fullmatch(r'src="([^"]*)"', attrs)
            if src and src.group(1) in (root + "assets/report.js", own_data) and \
                    os.path.isfile(os.path.join(os.path.dirname(page), src.group(1))):
                continue
            failures.append(f"{rel}: a script other than the shared one and the data: <script {attrs}>")
        for m in re.finditer(r"<link\b([^>]*)>", text):
            if m.group(1).strip() != f'rel="stylesheet" href="{root}assets/report.css"':
                failures.append(f"{rel}: a link other than the shared style sheet: <link {m.group(1)}>")
        size = len(text.encode("utf-8"))
        if own_data and os.path.isfile(os.path.join(html_dir, "runs", own_data)):
            size += os.path.getsize(os.path.join(html_dir, "runs", own_data))
        if own_data and size > RUN_PAGE_BYTES:
            failures.append(f"{rel}: {size} bytes with its data, more than {RUN_PAGE_BYTES}")
    for f in failures:
        print("FAIL:", f)
    sizes = [os.path.getsize(p) for r, p in pages if r and "runs" in p]
    print(f"static: {len(pages)} pages and {len(data_files)} data files, no network reference, scripts "
          f"only assets/report.js and the run's data; run pages {min(sizes)}-{max(sizes)} bytes without "
          f"their data (bound {RUN_PAGE_BYTES} with it)")
    return 1 if failures else 0


def check_layout(driver, page, failures):
    """No element makes the page wider than the window, at each width."""
    for width in WIDTHS:
        driver.set_window_size(width, 1000)
        # The resize reaches the page asynchronously: on a loaded machine the
        # first script can still see the old width (and miss an overflow at
        # 800 px, or measure 1400 px at 800). Wait until the window is within
        # 50 px of the width asked for (the window's frame, if any).
        for _ in range(100):
            if width - 50 <= driver.execute_script("return window.innerWidth;") <= width:
                break
            time.sleep(0.05)
        sw, iw, wide = driver.execute_script(
            "const w = window.innerWidth;"
            "const wide = Array.from(document.body.querySelectorAll('*'))"
            "  .filter(e => e.getBoundingClientRect().right > w + 0.5)"
            "  .slice(0, 3).map(e => e.tagName.toLowerCase() + (e.className ? '.' + e.className : ''));"
            "return [document.documentElement.scrollWidth, w, wide];")
        if sw > iw:
            failures.append(f"{page}: at {width} px the page is {sw} px wide (window {iw}): {wide}")


def check_motion(driver, page, db, failures):
    """The run page's animation and summary card, against the database."""
    key12 = os.path.basename(page)[:-len(".html")]
    samples = perf = None
    if db:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
        samples = con.execute("SELECT count(*) FROM samples WHERE substr(run_key, 1, 12) = ?",
                              (key12,)).fetchone()[0]
        row = con.execute("SELECT performance_m FROM results WHERE substr(run_key, 1, 12) = ?",
                          (key12,)).fetchone()
        perf = row[0] if row else None
        con.close()
    drawn = samples is None or samples >= 2
    look = ("const m = document.querySelector('svg.motion');"
            "const leg = m && m.querySelector('.m-leg');"
            "return [m ? Number(m.getAttribute('data-frames')) : 0, leg ? leg.getAttribute('points') : null];")
    frames, first = driver.execute_script(look)
    time.sleep(0.3)
    _, second = driver.execute_script(look)
    if drawn and (frames < 2 or not first or first == second):
        failures.append(f"{page}: no animation of the motion ({frames} frames; the leg at "
                        f"{first!r}, 0.3 s later {second!r})")
    panels = driver.execute_script("return document.querySelectorAll('#film figure.frame svg .m-leg').length;")
    if drawn and panels < 4:
        failures.append(f"{page}: no film strip ({panels} frames)")
    plots = driver.execute_script(
        "return Array.from(document.querySelectorAll('#plots svg.plot')).filter(s =>"
        "  Array.from(s.querySelectorAll('path')).some(p => /^M[-0-9.]+ [-0-9.]+L/.test(p.getAttribute('d') || '')))"
        ".length;")
    if drawn and plots != 6:
        failures.append(f"{page}: {plots} of 6 plots drawn")
    bands = driver.execute_script("return document.querySelectorAll('svg.phases text').length;")
    if drawn and bands < 5:
        failures.append(f"{page}: no phase timeline ({bands} labels)")
    if db and drawn:
        check_figure(driver, page, db, key12, failures)
    if perf is None:
        return
    shown, full = driver.execute_script(
        "const v = document.querySelector('.card .card-value');"
        "return v ? [v.textContent, v.getAttribute('data-value-m')] : [null, null];")
    if shown != f"{perf:.4f}" or full is None or abs(float(full) - perf) > 1e-12:
        failures.append(f"{page}: summary card value {shown} ({full}), database performance_m {perf}")


def check_figure(driver, page, db, key12, failures):
    """The film strip's figure, drawn by report.js from the stored pose,
    against the engine's own kinematics as stored: in each key frame the
    heel's and the toe's height are the step's gap_heel_m and gap_toe_m
    (within 1 mm: the drawing is in whole mm of the plane). (A pulley
    spring's length, c + r_knee q_knee + r_ankle q_ankle, is not the drawn
    distance between its ends, so the spring is not compared.)"""
    drawn = driver.execute_script(
        "const d = (window.jumpsweepRuns || {})[arguments[0]] || {};"
        "if (!d.figure || !d.figure.keys) return [];"
        "const k = d.figure.keys, steps = [k.start, k.crouch].concat(k.takeoff >= 0 ? [k.takeoff] : [])"
        "  .concat([k.apex, k.end]);"
        "return Array.from(document.querySelectorAll('#film figure.frame svg')).map((s, i) => {"
        "  const f = s.querySelector('.m-foot');"
        "  if (!f) return [steps[i], null];"
        "  const foot = f.getAttribute('points').split(' ')"
        "    .map(p => p.split(',').map(Number));"
        "  return [steps[i], foot]; });", key12)
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    for step, foot in drawn:
        if foot is None:
            failures.append(f"{page}: a film strip frame without its foot")
            continue
        row = con.execute("SELECT gap_heel_m, gap_toe_m FROM samples "
                          "WHERE substr(run_key, 1, 12) = ? AND k = ?", (key12, step)).fetchone()
        if row is None:
            failures.append(f"{page}: no stored step {step} for the film strip's frame")
            continue
        heel_z, toe_z = -foot[0][1] / 1000, -foot[1][1] / 1000  # SVG y = -z, mm
        for name, drawn_z, stored in (("heel", heel_z, row[0]), ("toe", toe_z, row[1])):
            if abs(drawn_z - stored) > 1e-3:
                failures.append(f"{page}: the film strip's {name} at step {step} is {drawn_z:.4f} m "
                                f"high, the engine's {stored:.4f} m")
    con.close()


def check_chooser(driver, index, db, failures, chosen="compare/chosen.html"):
    """index.html's chooser (or an all-runs page's, its comparison page at
    `chosen`): a box on every row of "All runs"; ticking the first two ok
    runs and pressing the button opens the comparison page with those two,
    which check_compare then checks as any comparison page."""
    driver.get("file://" + os.path.abspath(index))
    rows, boxes, keys = driver.execute_script(
        "const rows = Array.from(document.querySelectorAll('#all-runs tbody tr'));"
        "const ok = rows.filter(tr => tr.cells[2] && tr.cells[2].textContent === 'ok');"
        "return [rows.length, document.querySelectorAll('#all-runs tbody input[type=checkbox]').length,"
        "        ok.slice(0, 2).map(tr => tr.querySelector('input').value)];")
    if boxes != rows:
        failures.append(f"All runs: {boxes} boxes for {rows} rows")
    if len(keys) < 2:
        return
    for key in keys:
        driver.find_element("css selector", f'#all-runs input[value="{key}"]').click()
    driver.find_element("css selector", "#chooser button").click()
    time.sleep(0.5)
    url = driver.current_url
    target = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(index)), chosen))
    if url != "file://" + target + "#" + ",".join(keys):
        failures.append(f"the chooser with {keys} ticked opened {url}")
        return
    check_compare(driver, target, db, failures)


def check_compare(driver, page, db, failures):
    """A comparison page: a legend row per run listed, each value the run's
    performance_m (with DB), a line per run in every plot, a film strip per
    run, and every link resolving."""
    rel = os.path.relpath(page, os.path.dirname(os.path.dirname(page)))
    listed, legend, plots, films, links = driver.execute_script(
        "const box = document.getElementById('compare');"
        "const keys = box ? box.getAttribute('data-runs').split(',').filter(k => k) : [];"
        "const legend = Array.from(document.querySelectorAll('table.compare-legend tbody tr')).map(tr =>"
        "  [tr.querySelector('a').textContent, tr.querySelector('td.value').textContent, null]);"
        "const plots = Array.from(document.querySelectorAll('#compare-plots svg.plot')).map(s =>"
        "  [s.querySelector('text').textContent, Array.from(s.querySelectorAll('path')).filter(p =>"
        "    /^M[-0-9.]+ [-0-9.]+L/.test(p.getAttribute('d') || '')).length]);"
        "const films = document.querySelectorAll('#compare .film').length;"
        "const links = Array.from(document.querySelectorAll('#compare a[href]')).map(a => a.href);"
        "return [keys, legend, plots, films, links];")
    if not listed:  # compare/chosen.html without a choice
        return
    perf = {}
    if db:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
        perf = {k[:12]: p for k, p in con.execute("SELECT run_key, performance_m FROM results")}
        con.close()
    if [k for k, _, _ in legend] != listed:
        failures.append(f"{rel}: legend {[k for k, _, _ in legend]}, the page lists {listed}")
    for key, shown, full in legend:
        p = perf.get(key)
        if db and (p is None or shown != f"{p:.4f}"):
            failures.append(f"{rel}: legend value {shown} for {key}, database performance_m {p}")
    if len(plots) != 10:
        failures.append(f"{rel}: {len(plots)} of 10 plots")
    for title, lines in plots:
        if lines != len(listed):
            failures.append(f"{rel}: {title}: {lines} lines for {len(listed)} runs")
    if films != len(listed):
        failures.append(f"{rel}: {films} film strips for {len(listed)} runs")
    for link in links:
        path = link.split("#")[0]
        if not path.startswith("file://") or not os.path.isfile(path[len("file://"):]):
            failures.append(f"{rel}: link {link} does not resolve")


def check_heat_maps(driver, db, failures):
    """index.html's heat maps: one best cell each, the largest value, a
    colour scale in m; each ok co-design run over spring.stiffness and
    spring.activation_angle_deg marked in the nearest cell of a map over
    those keys."""
    maps = driver.execute_script(
        "return Array.from(document.querySelectorAll('table.heat')).map(t => {"
        "  const value = td => parseFloat(td.querySelector('a').textContent);"
        "  const cells = Array.from(t.querySelectorAll('tbody td')).filter(td => td.querySelector('a:not(.codesign)'));"
        "  const values = cells.map(value).filter(Number.isFinite);"
        "  const best = Array.from(t.querySelectorAll('td.best')).map(value);"
        "  const scale = t.nextElementSibling;"
        "  const marks = Array.from(t.querySelectorAll('tbody td a.codesign')).map(a => {"
        "    const td = a.parentElement, tr = td.parentElement;"
        "    return [a.getAttribute('href'), t.tHead.rows[0].cells[0].textContent, tr.cells[0].textContent,"
        "            t.tHead.rows[0].cells[td.cellIndex].textContent,"
        "            Array.from(t.tBodies[0].rows).map(r => r.cells[0].textContent),"
        "            Array.from(t.tHead.rows[0].cells).slice(1).map(c => c.textContent)]; });"
        "  return [t.caption.textContent, values.length ? Math.max(...values) : null, best,"
        "          scale && scale.className === 'heat-scale' ? scale.textContent : '', marks]; });")
    if not maps:
        failures.append("index.html: no heat maps")
    marked = {}
    for caption, top, best, scale, marks in maps:
        name = caption[:60]
        if top is not None and (len(best) != 1 or abs(best[0] - top) > 1e-12):
            failures.append(f"heat map {name}: best cells {best}, the largest value {top}")
        if top is not None and not re.search(r"[-0-9.]+ m(?![A-Za-z]).*[-0-9.]+ m(?![A-Za-z])", scale):
            failures.append(f"heat map {name}: no colour scale in m ({scale!r})")
        for href, corner, row, col, rows, cols in marks:
            marked.setdefault(href, []).append((corner, row, col, rows, cols))
    if not db:
        return
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    optima = con.execute(
        "SELECT substr(r.key, 1, 12), s.design_json FROM runs r JOIN results s ON s.run_key = r.key "
        "WHERE r.status = 'ok' AND json_extract(r.spec_json, '$.design') IS NOT NULL "
        "AND json_extract(s.design_json, '$.\"spring.stiffness\"') IS NOT NULL "
        "AND json_extract(s.design_json, '$.\"spring.activation_angle_deg\"') IS NOT NULL").fetchall()
    con.close()
    for key12, design_json in optima:
        design = json.loads(design_json)
        found = marked.get(f"runs/{key12}.html", [])
        if not found:
            failures.append(f"co-design run {key12}: no mark on a heat map")
        for corner, row, col, rows, cols in found:
            col_key, col_value = col.split("=", 1)
            nearest = lambda labels, x: min(labels, key=lambda v: abs(float(v) - x))
            want_row = nearest(rows, design[corner])
            want_col = nearest([c.split("=", 1)[1] for c in cols], design[col_key])
            if (row, col_value) != (want_row, want_col):
                failures.append(f"co-design run {key12}: marked at {corner}={row}, {col}; its design "
                                f"{design} is nearest {corner}={want_row}, {col_key}={want_col}")
    return len(optima)


def check_all_runs(driver, db, failures):
    """index.html's "All runs": each ok run's value is its performance_m."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    want = {k[:12]: (s, p, t) for k, s, p, t in con.execute(
        "SELECT r.key, r.status, s.performance_m, json_extract(r.spec_json, '$.task') "
        "FROM runs AS r LEFT JOIN results AS s ON s.run_key = r.key")}
    con.close()
    rows = driver.execute_script(
        "return Array.from(document.querySelectorAll('#runs ~ table td.value')).map(td => "
        "[td.parentElement.querySelector('a').textContent, td.textContent]);")
    if len(rows) != len(want):
        failures.append(f"All runs: {len(rows)} rows, {len(want)} runs in the database")
    for key12, shown in rows:
        status, perf, task = want.get(key12, (None, None, None))
        expect = f"{perf:.4f}" if status == "ok" and perf is not None else ""
        if shown != expect:
            failures.append(f"All runs: {key12} ({task}) shows '{shown}', performance_m {expect}")
    return sum(1 for s, _, t in want.values() if s == "ok" and t == "broad")


def check_browser(html_dir, screenshot, db=None):
    chromium = "/usr/bin/chromium"
    driver_path = "/usr/bin/chromedriver"
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        print("SKIP: no selenium (python3-selenium)")
        return 77
    if not (os.access(chromium, os.X_OK) and os.access(driver_path, os.X_OK)):
        print("SKIP: no chromium/chromedriver (chromium, chromium-driver)")
        return 77
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1280,2000"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(driver_path), options=opts)
    failures = []
    try:
        pages = [os.path.join(html_dir, "index.html")] + sorted(
            os.path.join(html_dir, d, n) for d in ("runs", "compare")
            for n in os.listdir(os.path.join(html_dir, d)) if n.endswith(".html"))
        render_ms = None
        images, broad, compared, optima = 0, 0, 0, 0
        for i, page in enumerate(pages):
            driver.get("file://" + os.path.abspath(page))
            if i == 0:
                render_ms = driver.execute_script(
                    "const t = performance.getEntriesByType('navigation')[0];"
                    "return t.loadEventEnd - t.startTime;")
                driver.save_screenshot(screenshot)
            broken = driver.execute_script(
                "return Array.from(document.images).filter(i => !i.complete || i.naturalWidth === 0)"
                ".map(i => i.alt);")
            images += driver.execute_script("return document.images.length;")
            if i == 0 and db:
                broad = check_all_runs(driver, db, failures)
            if i == 0:
                optima = check_heat_maps(driver, db, failures)
            if os.path.basename(os.path.dirname(page)) == "runs":
                check_motion(driver, page, db, failures)
            if os.path.basename(os.path.dirname(page)) == "compare":
                check_compare(driver, page, db, failures)
                compared += 1
            check_layout(driver, page, failures)
            driver.set_window_size(1280, 2000)
            for alt in broken:
                failures.append(f"{page}: image not loaded: {alt}")
            for entry in driver.get_log("browser"):
                if entry["level"] in ("SEVERE", "ERROR"):
                    failures.append(f"{page}: console: {entry['message']}")
        check_chooser(driver, os.path.join(html_dir, "index.html"), db, failures)
        size = sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(html_dir) for f in fs)
        print(f"browser: {len(pages)} pages, {images} images loaded, "
              f"index.html rendered in {render_ms:.0f} ms; report {size} bytes; screenshot {screenshot}; "
              f"widths {WIDTHS} px checked; {compared} comparison pages" +
              (f"; card values, All runs, legends and co-design marks against {db} "
               f"({broad} ok broad runs, {optima} co-design optima)" if db else ""))
    finally:
        driver.quit()
    for f in failures:
        print("FAIL:", f)
    if not os.path.getsize(screenshot):
        failures.append("empty screenshot")
    return 1 if failures else 0


def check_paged(html_dir, per_page, db):
    """A report written with --runs-per-page PER_PAGE below its run count:
    index.html lists the pages all-runs/N.html instead of the table; each
    page holds at most PER_PAGE rows, together every run of DB once, each
    link an existing run page; in headless chromium the chooser of a page with two ok runs
    opens ../compare/chosen.html with the two runs ticked, drawn as any
    comparison page."""
    failures = []
    with open(os.path.join(html_dir, "index.html"), encoding="utf-8") as f:
        index = f.read()
    listed = re.findall(r'<li><a href="(all-runs/[0-9]+\.html)">', index)
    inline = 'id="all-runs"' in index
    if inline or not listed:
        failures.append(f"index.html: {len(listed)} pages of runs listed, the table inline: {inline}")
    seen, pages = [], {}
    for rel in listed:
        path = os.path.join(html_dir, rel)
        if not os.path.isfile(path):
            failures.append(f"{rel}: listed, not written")
            continue
        with open(path, encoding="utf-8") as f:
            page = f.read()
        rows = re.findall(r'<tr><td><input type="checkbox" value="([0-9a-f]{12})"></td><td><a href="\.\./runs/([0-9a-f]{12})\.html">', page)
        if not 0 < len(rows) <= per_page:
            failures.append(f"{rel}: {len(rows)} rows, at most {per_page}")
        for box, link in rows:
            if box != link or not os.path.isfile(os.path.join(html_dir, "runs", link + ".html")):
                failures.append(f"{rel}: the row of {link} (box {box}) has no run page")
            seen.append(link)
        pages[rel] = [link for _, link in rows]
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    status = {k[:12]: s for k, s in con.execute("SELECT key, status FROM runs")}
    con.close()
    want = sorted(status)
    if sorted(seen) != want:
        failures.append(f"the pages list {len(seen)} runs ({len(set(seen))} distinct), the database {len(want)}")
    # The chooser on a page with two ok runs (check_chooser ticks the first two).
    page = next((rel for rel, keys in pages.items() if sum(status.get(k) == "ok" for k in keys) >= 2), None)
    if not failures and page is None:
        failures.append("no page of runs holds two ok runs to compare")
    if not failures:
        got = check_browser_page(lambda driver, f: check_chooser(
            driver, os.path.join(html_dir, page), db, f, "../compare/chosen.html"))
        if got == 77:
            return 77
        failures += got
    for f in failures:
        print("FAIL:", f)
    print(f"paged: {len(listed)} pages of at most {per_page} runs, {len(seen)} runs; the chooser of {page}")
    return 1 if failures else 0


def check_browser_page(check):
    """Runs check(driver, failures) in headless chromium; the failures, or 77
    without chromium, chromedriver or selenium."""
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        return 77
    if not (os.access("/usr/bin/chromium", os.X_OK) and os.access("/usr/bin/chromedriver", os.X_OK)):
        return 77
    opts = webdriver.ChromeOptions()
    opts.binary_location = "/usr/bin/chromium"
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1280,2000"):
        opts.add_argument(a)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    failures = []
    try:
        check(driver, failures)
    finally:
        driver.quit()
    return failures


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "paged":
        sys.exit(check_paged(sys.argv[2], int(sys.argv[3]), sys.argv[4]))
    if len(sys.argv) == 4 and sys.argv[1] == "numbers":
        sys.exit(check_numbers(sys.argv[2], sys.argv[3]))
    if len(sys.argv) == 3 and sys.argv[1] == "static":
        sys.exit(check_static(sys.argv[2]))
    if len(sys.argv) in (4, 5) and sys.argv[1] == "browser":
        sys.exit(check_browser(*sys.argv[2:]))
    print(__doc__, file=sys.stderr)
    sys.exit(2)

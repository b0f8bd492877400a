#!/usr/bin/env bash
# html_report_test.sh JUMPSWEEP SCREENSHOT: a small sweep (tiny budgets), the
# rest of Table III's row and a co-design run over the small sweep's k x θ0
# (tiny budgets) and a broad jump (a stored motion, one LM iteration) into a
# temp database,
# then `report --format html`: its tables equal `report --format csv` cell
# by cell, every cell link is a run page; no page refers to the network or
# runs a script but the shared assets/report.js (and its inline JSON data),
# and every run page is within its size bound; in headless chromium, after
# the script has run, every page loads without console errors and fits the
# window at 1400 and 800 px; each run page has its six plots drawn, the
# motion's animation (moving) and film strip, a phase timeline and a summary
# card whose value is the database's performance_m; "All runs" shows each
# run's performance (the broad run's distance); Table III's row has its
# comparison page, and each comparison page overlays a line per run in each
# plot, its legend values are performance_m, its links resolve; each heat
# map's best cell is its largest value; the co-design optimum is marked on
# the k x θ0 map in the cell nearest its design. A screenshot of
# index.html is kept at SCREENSHOT. The checks are shown to fail on a broken
# page. Bad input exits 2. Exits 77 (CTest: skipped) without chromium,
# chromedriver or selenium.
set -uo pipefail

bin=${1:?usage: html_report_test.sh PATH_TO_JUMPSWEEP SCREENSHOT}
shot=${2:?usage: html_report_test.sh PATH_TO_JUMPSWEEP SCREENSHOT}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
py=/usr/bin/python3
check="$py $here/html_report_check.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok: $1"; }
bad() { echo "FAIL: $1"; fail=1; }

"$bin" run "$here/sweeps/html_small.json" --db "$tmp/s.db" --jobs 2 >/dev/null 2>&1
rc=$?
[ $rc -eq 0 ] || [ $rc -eq 3 ] || { echo "FAIL: the sweep exited $rc"; exit 1; }
"$bin" run "$here/sweeps/html_compare.json" --db "$tmp/s.db" --jobs 2 >/dev/null 2>&1
rc=$?
[ $rc -eq 0 ] || [ $rc -eq 3 ] || { echo "FAIL: the comparison sweep exited $rc"; exit 1; }
"$bin" run "$here/sweeps/html_broad.json" --db "$tmp/s.db" >/dev/null 2>&1 ||
  { echo "FAIL: the broad sweep exited $?"; exit 1; }
broad=$(sqlite3 "$tmp/s.db" "select count(*) from runs where status = 'ok' and json_extract(spec_json, '$.task') = 'broad'")
[ "$broad" -ge 1 ] && ok "an ok broad run in the database" || bad "no ok broad run"
"$bin" report --format html --out "$tmp/html" --db "$tmp/s.db" || bad "report --format html"
"$bin" report --format csv --out "$tmp/csv" --db "$tmp/s.db" >/dev/null || bad "report --format csv"

runs=$(sqlite3 "$tmp/s.db" "select count(*) from runs")
pages=$(ls "$tmp/html/runs/"*.html | wc -l)
[ "$pages" -eq "$runs" ] && ok "a page per run ($pages)" || bad "$pages run pages for $runs runs"
grep -q -E '(src|href)="(https?:)?//' "$tmp/html/index.html" "$tmp/html/runs/"*.html "$tmp/html/compare/"*.html &&
  bad "a page refers to the network" || ok "no network references"
# Table III's row (conventional, monoarticular, biarticular) is in the
# database: its comparison page lists the three runs.
t3=$(sed -n 's|.*<div id="compare" data-runs="\([^"]*\)">.*|\1|p' "$tmp/html/compare/table3-row1.html" 2>/dev/null | tr ',' '\n' | wc -l)
[ "$t3" -eq 3 ] && ok "compare/table3-row1.html compares Table III's three robots" ||
  bad "Table III's comparison page lists $t3 runs"
# The run page of the run with the most starts. Its "in full" notes: each
# `jumpsweep sql` command it names gives that run's rows of its table (the
# page shows them cut).
k12=$(sqlite3 "$tmp/s.db" "select substr(s.run_key, 1, 12) from starts s join results r on r.run_key = s.run_key group by s.run_key order by count(*) desc, s.run_key limit 1")
page="$tmp/html/runs/$k12.html"
notes=0
while IFS= read -r q; do
  q=${q//&#39;/\'}
  table=$(sed -n 's/.* FROM \([a-z]*\) .*/\1/p' <<<"$q")
  got=$("$bin" sql "$q" --db "$tmp/s.db" --format json 2>/dev/null |
        /usr/bin/python3 -c 'import json, sys; print(len(json.load(sys.stdin)))' 2>/dev/null || echo 0)
  want=$(sqlite3 "$tmp/s.db" "select count(*) from $table where substr(run_key, 1, 12) = '$k12'")
  [ "$got" -eq "$want" ] && [ "$want" -ge 1 ] && notes=$((notes + 1)) ||
    bad "the note's '$q' gives $got rows, the run has $want in $table"
done < <(sed -n 's|.*<code>jumpsweep sql &quot;\(.*\)&quot; --db DB</code>.*|\1|p' "$page")
[ "$notes" -ge 2 ] && ok "a run page's $notes 'jumpsweep sql' notes give its rows in full" ||
  bad "$notes working 'jumpsweep sql' notes on $page"
# Its search table in brief: the caption counts every start, and the winner's
# row (results.best_start) is shown.
n_starts=$(sed -n 's|.*<caption>\([0-9]*\) starts (.*|\1|p' "$page")
want_starts=$(sqlite3 "$tmp/s.db" "select count(*) from starts where substr(run_key, 1, 12) = '$k12'")
best=$(sqlite3 "$tmp/s.db" "select best_start from results where substr(run_key, 1, 12) = '$k12'")
[ "$n_starts" = "$want_starts" ] && grep -q "the winner (idx $best)" "$page" &&
  sed -n '/ starts (/,/<\/table>/p' "$page" | grep -q "^<tr><td>$best</td>" &&
  ok "the search table counts its $want_starts starts and shows the winner (idx $best)" ||
  bad "the search table: '$n_starts' starts of $want_starts, the winner idx $best"
# "All runs" in pages (--runs-per-page below the run count): the index
# lists them, together they hold every run once, the last page's chooser
# works; shown to fail with a page's row removed.
"$bin" report --format html --out "$tmp/paged" --db "$tmp/s.db" --runs-per-page 3 >/dev/null ||
  bad "report --runs-per-page 3"
$check paged "$tmp/paged" 3 "$tmp/s.db" && ok "All runs in pages of 3 rows" || bad "All runs in pages"
sed -i '0,/<tr><td><input type="checkbox"/s//<tr class="gone"><td><input type="radio"/' "$tmp/paged/all-runs/1.html"
$check paged "$tmp/paged" 3 "$tmp/s.db" >/dev/null && bad "a page's missing run passed" || ok "a page's missing run fails"
"$bin" report --format html --out "$tmp/p0" --db "$tmp/s.db" --runs-per-page 0 >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && [ ! -e "$tmp/p0" ] && ok "--runs-per-page 0 exits 2, nothing written" || bad "--runs-per-page 0 exited $rc"
"$bin" report --format md --out "$tmp/pmd" --db "$tmp/s.db" --runs-per-page 3 >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && [ ! -e "$tmp/pmd" ] && ok "--runs-per-page with --format md exits 2, nothing written" ||
  bad "--runs-per-page with --format md exited $rc"
heat=$(grep -c '<caption>Heat map: sweep html_small' "$tmp/html/index.html")
[ "$heat" -eq 1 ] && ok "a heat map of the 2-D sweep" || bad "no heat map of the 2-D sweep"
$check static "$tmp/html" && ok "no network reference, scripts only the shared assets/report.js and the data, run pages within bounds" ||
  bad "static checks"
# Each static check must fail: an inline script, a script from the network,
# an image from the network, a run page over its bound, no assets.
for bad_page in inline netscript netimg big noassets notdata; do
  cp -r "$tmp/html" "$tmp/$bad_page"
done
first=$(cd "$tmp/html/runs" && ls *.html | head -1)
sed -i 's|<h1>|<script>document.title = 1;</script><h1>|' "$tmp/inline/runs/$first"
sed -i 's|<h1>|<script src="https://example.org/x.js"></script><h1>|' "$tmp/netscript/runs/$first"
sed -i 's|<h1>|<img src="//example.org/x.png" alt="x"><h1>|' "$tmp/netimg/index.html"
head -c 30000 /dev/zero | tr '\0' 'x' | sed 's|^|<!--|; s|$|-->|' >> "$tmp/big/runs/$first"
rm -r "$tmp/noassets/assets"
sed -i 's|^jumpsweepRun(|window.x = (|' "$tmp/notdata/runs/${first%.html}.js"
for want in "inline:runs/$first: a script other than the shared one" "netscript:runs/$first: a network reference" \
            "netimg:index.html: a network reference" "big:runs/$first: " "noassets:no assets/report.js" \
            "notdata:runs/${first%.html}.js: not a data file"; do
  out=$($check static "$tmp/${want%%:*}"); rc=$?
  [ $rc -ne 0 ] && grep -qF -- "${want#*:}" <<<"$out" && ok "static fails: ${want}" || bad "static not failed: ${want}"
done

$check numbers "$tmp/html" "$tmp/csv" && ok "HTML numbers equal the CSV's" || bad "HTML numbers vs CSV"

# The checks must fail on a broken report: a changed number, a missing run page.
cp -r "$tmp/html" "$tmp/broken"
sed -i '0,/<span class="engine">[0-9]/s//<span class="engine">9/' "$tmp/broken/index.html"
$check numbers "$tmp/broken" "$tmp/csv" >/dev/null && bad "a changed number passed" || ok "a changed number fails"
cp -r "$tmp/html" "$tmp/nopage"
rm "$(ls "$tmp/nopage/runs/"*.html | head -1)"
$check numbers "$tmp/nopage" "$tmp/csv" >/dev/null && bad "a missing run page passed" || ok "a missing run page fails"
# ... a comparison page missing, or listing a run fewer than its row.
cp -r "$tmp/html" "$tmp/nocompare"
rm "$tmp/nocompare/compare/table3-row1.html"
out=$($check numbers "$tmp/nocompare" "$tmp/csv")
[ $? -ne 0 ] && grep -qF "no comparison page compare/table3-row1.html" <<<"$out" &&
  ok "a missing comparison page fails" || bad "a missing comparison page passed"
cp -r "$tmp/html" "$tmp/shortcompare"
sed -i 's|data-runs="\([0-9a-f]*\),\([0-9a-f]*\),[0-9a-f]*"|data-runs="\1,\2"|' "$tmp/shortcompare/compare/table3-row1.html"
out=$($check numbers "$tmp/shortcompare" "$tmp/csv")
[ $? -ne 0 ] && grep -qF "compare/table3-row1.html lists" <<<"$out" &&
  ok "a comparison page short of a run fails" || bad "a comparison page short of a run passed"

# Bad input: exit 2, nothing written.
"$bin" report --format html --db "$tmp/s.db" >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && ok "html without --out exits 2" || bad "html without --out exited $rc"
"$bin" report table4 --format html --out "$tmp/x" --db "$tmp/s.db" >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && [ ! -e "$tmp/x" ] && ok "html of one table exits 2" || bad "html of one table exited $rc"
"$bin" report --format html --out "$tmp/y" --db "$tmp/none.db" >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && [ ! -e "$tmp/y" ] && ok "html of a missing database exits 2" || bad "missing database exited $rc"

[ $fail -eq 0 ] || exit 1

mkdir -p "$(dirname "$shot")"
$check browser "$tmp/html" "$shot" "$tmp/s.db"; rc=$?
if [ $rc -eq 77 ]; then echo "html_report_test: SKIP: no headless browser"; exit 77; fi
[ $rc -eq 0 ] && ok "pages load in headless chromium" || bad "headless chromium"
# The documented screenshots command (scripts/screenshots.py) on this report:
# the best vertical and the best broad run page, whole.
repo="$(cd "$(dirname "$0")/../.." && pwd)"
PYTHONPATH="$(dirname "$bin")/python" /usr/bin/python3 "$repo/scripts/screenshots.py" "$tmp/html" "$tmp/s.db" \
  --out "$tmp/shots" > /dev/null; rc=$?
[ $rc -eq 0 ] && [ -s "$tmp/shots/vertical.png" ] && [ -s "$tmp/shots/broad.png" ] \
  && ok "screenshots.py writes the vertical and the broad run page" || bad "screenshots.py exited $rc"
# Each browser check must fail on a broken page: a page whose script is
# missing (no plots drawn, a console error), a page wider than the window, a
# run page without its figure's or its phases' data (no animation, no film
# strip, no timeline), a figure whose ankle is drawn 12 cm above the foot
# instead of 9.35 cm (the heel and toe not where the engine has them), a summary card or an "All runs" value other than
# performance_m; a comparison page whose first run's value is not its
# performance_m, whose second run lacks its hip torque, whose third run has
# no page, and which is wider than the window; heat maps without their best
# cell; the co-design optimum's mark gone.
c3=$tmp/broken/compare/table3-row1.html
cmp=($(sed -n 's|.*<div id="compare" data-runs="\([^"]*\)">.*|\1|p' "$c3" | tr ',' ' '))
# The pages broken are those of ok runs (a page with a motion, its plots and
# its card), in key order, but the third compared run's (removed below).
pages=($(sqlite3 "$tmp/s.db" "select substr(key, 1, 12) from runs where status = 'ok' order by key" |
         grep -vx "${cmp[2]}" | while read -r k; do echo "$tmp/broken/runs/$k.html"; done))
sed -i 's|assets/report.js|assets/missing.js|' "${pages[0]}"
sed -i 's|<h1>|<div style="width: 1200px">wide</div><h1>|' "${pages[1]}"
sed -i 's|"figure":{|"figurz":{|; s|"phases":{|"phasez":{|' "${pages[2]%.html}.js"
sed -i 's|"leg_m":{"a":\([0-9.]*\),"b":\([0-9.]*\),"c":\([0-9.]*\),"d":[0-9.]*|"leg_m":{"a":\1,"b":\2,"c":\3,"d":0.12|' "${pages[4]%.html}.js"
sed -i 's|"value_m":"[-0-9.]*"|"value_m":"9.9999"|' "$tmp/broken/runs/${cmp[0]}.js"
sed -i 's|"tau_hip_Nm":|"tau_hip_Nz":|' "$tmp/broken/runs/${cmp[1]}.js"
rm "$tmp/broken/runs/${cmp[2]}.html"
sed -i 's|<h1>|<div style="width: 1200px">wide</div><h1>|' "$c3"
sed -i 's| class="best" title="the best cell"||g; s| <a class="codesign" href="runs/[0-9a-f]*.html" title="[^"]*">◆</a>||' "$tmp/broken/index.html"
codesign=$(sqlite3 "$tmp/s.db" "select substr(key, 1, 12) from runs where status = 'ok' and json_extract(spec_json, '$.design') is not null limit 1")
sed -i 's|<strong class="card-value" data-value-m="\([^"]*\)" title="[^"]*">[^<]*<|<strong class="card-value" data-value-m="\1" title="">9.9999<|' "${pages[3]}"
key=$(sqlite3 "$tmp/s.db" "select substr(r.key, 1, 12) from runs r join results s on s.run_key = r.key where r.status = 'ok' and json_extract(r.spec_json, '$.task') = 'broad' limit 1")
height=$(sqlite3 "$tmp/s.db" "select printf('%.4f', s.jump_height_m) from results s where substr(s.run_key, 1, 12) = '$key'")
sed -i "s|\($key</a></td><td>ok</td><td>broad</td><td>[a-z]*</td><td class=\"value\">\)[0-9.-]*<|\1$height<|" "$tmp/broken/index.html"
sed -i '0,/<td><input type="checkbox"[^>]*><\/td>/s///; s|data-compare="compare/chosen.html"|data-compare="compare/elsewhere.html"|' "$tmp/broken/index.html"
boxes=$(grep -c '<td><input type="checkbox"' "$tmp/html/index.html")
out=$($check browser "$tmp/broken" "$tmp/broken.png" "$tmp/s.db"); rc=$?
[ $rc -ne 0 ] && ok "the broken report fails in the browser" || bad "the broken report passed"
for want in "${pages[0]##*/}: 0 of 6 plots drawn" "${pages[0]##*/}: console:" \
            "${pages[1]##*/}: at 800 px the page is" \
            "${pages[2]##*/}: no animation of the motion" "${pages[2]##*/}: no film strip" \
            "${pages[2]##*/}: no phase timeline" \
            "${pages[3]##*/}: summary card value 9.9999" \
            "${pages[4]##*/}: the film strip's heel at step" \
            "All runs: $key (broad) shows '$height'" \
            "compare/table3-row1.html: legend value 9.9999" "compare/table3-row1.html: Hip torque: 2 lines for 3 runs" \
            "${cmp[2]}.html does not resolve" "table3-row1.html: at 800 px the page is" \
            "heat map Heat map: sweep html_small: HTML report test: a 2 x 2 corner: best cells [], the largest value" \
            "co-design run $codesign: no mark on a heat map" \
            "All runs: $((boxes - 1)) boxes for $boxes rows" \
            "ticked opened file://$tmp/broken/compare/elsewhere.html#"; do
  grep -qF -- "$want" <<<"$out" && ok "fails: $want" || bad "not failed: $want"
done
[ $fail -eq 0 ] && echo "html_report_test: OK" || exit 1

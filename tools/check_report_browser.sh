#!/usr/bin/env bash
# Lays out the paper report in headless Chromium at 1280 px and checks, with page JavaScript
# (tools/report_layout_check.js), that every image loads, every table fits, the page has no
# horizontal overflow and every contents link has its anchor. Exit 0 when the layout is clean,
# 1 when a problem is found (each printed), 2 when the check itself cannot run.
#
#   tools/check_report_browser.sh [REPORT_DIR]   (default target/ci-paper, from `rotorsim paper`)
#
# Installs Debian's chromium when it is absent (needs root, as CI has). Keeps the page as
# laid out (target/report-check/checked.html) and a screenshot of its top
# (target/report-check/report.png).
set -euo pipefail
cd "$(dirname "$0")/.."
report_dir="${1:-target/ci-paper}"
report="$report_dir/report.html"
out="target/report-check"
[ -s "$report" ] || { echo "check_report_browser: $report not found or empty" >&2; exit 2; }

browser="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$browser" ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "check_report_browser: chromium is not installed and installing it needs root (apt-get install -y chromium)" >&2
        exit 2
    fi
    echo "installing chromium (apt-get)"
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -q chromium >/dev/null 2>&1 || { apt-get update -q >/dev/null && apt-get install -y -q chromium >/dev/null; }
    browser="$(command -v chromium)"
fi

mkdir -p "$out"
page="$out/checked.html"
# The report with the check script injected before </body>.
python3 - "$report" "$page" tools/report_layout_check.js <<'PY'
import sys
html = open(sys.argv[1], encoding="utf-8").read()
script = open(sys.argv[3], encoding="utf-8").read()
if "</body>" not in html:
    sys.exit("check_report_browser: the report has no </body>")
html = html.replace("</body>", "<script>\n" + script + "\n</script>\n</body>", 1)
open(sys.argv[2], "w", encoding="utf-8").write(html)
PY

profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --user-data-dir="$profile" --hide-scrollbars --window-size=1280,2400
       --virtual-time-budget=10000)
url="file://$(realpath "$page")"
timeout 120 "$browser" "${flags[@]}" --dump-dom "$url" 2>"$out/chromium.log" >"$out/dom.html" || {
    echo "check_report_browser: chromium failed (see $out/chromium.log)" >&2
    exit 2
}
timeout 120 "$browser" "${flags[@]}" --screenshot="$(realpath "$out")/report.png" "$url" \
    2>>"$out/chromium.log" >/dev/null || echo "check_report_browser: no screenshot (see $out/chromium.log)" >&2

python3 - "$out/dom.html" <<'PY'
import html, json, re, sys
dom = open(sys.argv[1], encoding="utf-8").read()
# The findings are the last such element (the injected script's own text names it too).
found = re.findall(r'<pre id="layout-check">(\{.*?)</pre>', dom, re.S)
try:
    r = json.loads(html.unescape(found[-1]))
except (IndexError, ValueError):
    print("check_report_browser: the page script wrote no findings (did it run?)", file=sys.stderr)
    sys.exit(2)
print(f"report at {r['viewport_px']} px: {r['images']} images, {r['tables']} tables, "
      f"{r['contents_links']} contents links, page {r['page_width_px']} px wide")
for p in r["problems"]:
    print("problem:", p)
sys.exit(1 if r["problems"] or r["images"] == 0 else 0)
PY

#!/usr/bin/env bash
# Renders a campaign's report.html in headless Chromium: the screenshot must not be
# blank and the page must log no console errors.
# Usage: tests/render_report.sh ISBS_EXECUTABLE CAMPAIGN_FILE WORK_DIR
set -euo pipefail
isbs=$1 campaign=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$isbs" run "$campaign" --out "$work/out" --threads 2 >/dev/null 2>&1 || [ $? -eq 1 ]
chromium=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chromium" ] || { echo "chromium is not installed (scripts/install-deps.sh installs it)"; exit 1; }
"$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
  --disable-component-update --disable-sync --user-data-dir="$work/profile" --hide-scrollbars \
  --enable-logging=stderr --v=0 --window-size=1280,4000 --screenshot="$work/report.png" \
  "file://$work/out/report.html" 2>"$work/chromium.log" >/dev/null || true
[ -s "$work/report.png" ] || { echo "no screenshot"; cat "$work/chromium.log"; exit 1; }
if grep -E "CONSOLE|Uncaught|Failed to load resource" "$work/chromium.log"; then echo "console errors"; exit 1; fi
# A blank page compresses to a few kilobytes; a rendered report with plots to far more.
size=$(stat -c %s "$work/report.png")
[ "$size" -gt 60000 ] || { echo "screenshot looks blank ($size bytes)"; exit 1; }
echo "rendered: $work/report.png ($size bytes), no console errors"

#!/usr/bin/env bash
# The manual's picture of the viewer page: the tool's page for the sample pair (finger0 -> finger1, refined beside
# linear) at t = 0.5 with the ghosts, taken by Debian's headless Chromium with software WebGL and no network.
# usage: viewer_screenshot.sh TOOL DATA_DIR OUTPUT.png
set -euo pipefail
tool=$1 data=$2 out=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$tool" "$data/finger0.ply" "$data/finger1.ply" -q -n 11 -f none --viewer "$work/page" --compare linear
chromium --headless=new --no-sandbox --user-data-dir="$work/profile" --use-angle=swiftshader \
  --enable-unsafe-swiftshader --disable-background-networking --disable-component-update --no-first-run \
  --host-resolver-rules='MAP * ~NOTFOUND' --window-size=1200,560 --virtual-time-budget=10000 \
  --screenshot="$out" "file://$work/page/index.html?frame=5&ghosts=1" 2>/dev/null
test -s "$out"

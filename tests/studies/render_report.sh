#!/bin/bash
# Renders the sensitivity report of the study sensitivity_report in headless Chromium (Debian's
# chromium, installed by scripts/setup-debian.sh): the page must load with no console message
# (an error, a resource that failed to load) and every figure (inline SVG) must have a
# non-zero size. A screenshot is kept beside the report as the CI artefact:
#   $2/report.png (and $2/report.html, .json, .csv).
# Usage: render_report.sh STUDY_EXECUTABLE OUTPUT_DIR
set -euo pipefail
study=$1
out=$2
command -v chromium > /dev/null ||
  { echo "chromium is not installed: run 'bash scripts/setup-debian.sh --tests' as root"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
"$study" --output "$out" > "$out/summary.txt"
chrome=(chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage
        --hide-scrollbars --enable-logging=stderr --v=0 --virtual-time-budget=10000)
# The report as written: its console must stay silent.
timeout 120 "${chrome[@]}" --window-size=1200,4000 --screenshot="$out/report.png" \
  "file://$out/report.html" > /dev/null 2> "$out/console.log"
if grep -q "CONSOLE" "$out/console.log"; then
  echo "console messages while loading the report:"; grep "CONSOLE" "$out/console.log"; exit 1
fi
test -s "$out/report.png" || { echo "no screenshot"; exit 1; }
# A copy with a script that measures every figure after layout.
measure='<script>window.addEventListener("load",()=>{const s=[...document.querySelectorAll("svg")].map(e=>{const r=e.getBoundingClientRect();return r.width*r.height;});const p=document.createElement("pre");p.id="measure";p.textContent="figures "+s.length+" empty "+s.filter(a=>!(a>0)).length;document.body.appendChild(p);});</script>'
sed "s|</body>|$measure</body>|" "$out/report.html" > "$out/measure.html"
timeout 120 "${chrome[@]}" --dump-dom "file://$out/measure.html" > "$out/measure.dom" \
  2> "$out/measure.log"
result=$(grep -o 'figures [0-9]* empty [0-9]*' "$out/measure.dom" || true)
echo "$result"
figures=$(echo "$result" | awk '{print $2}')
empty=$(echo "$result" | awk '{print $4}')
if [ -z "$figures" ] || [ "$figures" -lt 10 ] || [ "$empty" -ne 0 ]; then
  echo "expected at least 10 figures, none empty, got: '$result'"; exit 1
fi
echo "rendered: $out/report.png"

#!/usr/bin/env bash
# CTest `report_browser`: makes a jaw-cycle run, a run of the planar squat jump (no iteration:
# its shipped guess, the forward-simulated push-off, is the motion shown) and a small sweep with
# the built dynopt (all write their reports) and checks the reports in headless Chromium
# (report_browser_test.mjs).
# Skips (exit 77, CTest SKIP_RETURN_CODE) with a message when node, Chromium or
# web/node_modules is missing; scripts/setup.sh installs all three.
# With DYNOPT_UPDATE_DOCS=1 the README picture docs/report.png is replaced by the new one.
# usage: report_browser_test.sh DYNOPT SOURCE_DIR OUT_DIR
set -euo pipefail
dynopt=$1 src=$2 out=$3
chromium=${CHROMIUM:-/usr/bin/chromium}
skip() { echo "SKIPPED: $*"; exit 77; }
command -v node >/dev/null || skip "node is not installed (scripts/setup.sh installs it)"
[ -x "$chromium" ] || skip "no Chromium at $chromium (apt-get install chromium; scripts/setup.sh)"
[ -d "$src/web/node_modules/playwright-core" ] && [ -d "$src/web/node_modules/uplot" ] ||
  skip "$src/web/node_modules is missing (cd web && npm ci; scripts/setup.sh)"
rm -rf "$out"
mkdir -p "$out"
cd "$out"
"$dynopt" run "$src/configs/speech/jaw_cycle.yaml" -o jaw > jaw.log 2>&1 || { cat jaw.log; exit 1; }
"$dynopt" speech metrics jaw > /dev/null
"$dynopt" report jaw 2>> jaw.log   # again, now with speech_metrics.json
# exit 3 (not converged after 0 iterations) is expected; the results and report are written
set +e
"$dynopt" run "$src/configs/jump/squat_jump_planar.yaml" -o jump --set solver.max_iterations=0 \
  > jump.log 2>&1
rc=$?
set -e
[ "$rc" = 3 ] && [ -f jump/report.html ] || { echo "planar jump: exit $rc"; cat jump.log; exit 1; }
"$dynopt" sweep "$src/tests/browser/jaw_sweep_small.yaml" -o sweep > sweep.log 2>&1 ||
  { cat sweep.log; exit 1; }
[ -f sweep/report.html ] || { echo "the sweep wrote no report.html"; cat sweep.log; exit 1; }
node "$src/tests/browser/report_browser_test.mjs" "$src/web" "$out"
echo "screenshots: $out/jaw_t0.png $out/jaw_t1.png $out/jump_t0.png $out/jump_t1.png" \
  "$out/sweep.png $out/readme_report.png"
if [ "${DYNOPT_UPDATE_DOCS:-0}" = 1 ]; then
  cp "$out/readme_report.png" "$src/docs/report.png"
  echo "updated $src/docs/report.png"
fi

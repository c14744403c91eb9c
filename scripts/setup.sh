#!/usr/bin/env bash
# Installs dynopt's build dependencies from Debian 12 packages (idempotent, quiet when
# everything is present), the report's front-end packages from the npm registry (web/:
# uPlot, inlined into every report.html, and playwright-core for the browser test, pinned in
# web/package-lock.json), and builds the `dynopt` command-line tool in ./build, printing the
# build's progress.
# Usage: scripts/setup.sh            (as root, or via sudo otherwise)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake pkg-config libeigen3-dev libbullet-dev libbullet-extras-dev
          coinor-libipopt-dev libsundials-dev libyaml-cpp-dev libgtest-dev libgmock-dev
          nlohmann-json3-dev libtinyxml2-dev
          # optimised BLAS for MUMPS (Ipopt's linear solver; single-threaded, so the sweep's
          # parallel points do not oversubscribe the cores): 5-15 % less time per Ipopt iteration
          libopenblas0-serial
          # headless browser for the report's browser test (tests/browser)
          chromium)
# Node.js and npm for web/ (the machine's own, if any: playwright-core wants Node >= 20)
command -v npm >/dev/null || PACKAGES+=(nodejs npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]} (apt-get)" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# web/node_modules from the lock file, reinstalled only when the lock file changed
lock_sum=$(sha256sum web/package-lock.json | cut -d' ' -f1)
if [ "$(cat web/node_modules/.dynopt-lock-sha256 2>/dev/null)" != "$lock_sum" ]; then
  echo "setup: installing the report's npm packages (web/package-lock.json)" >&2
  (cd web && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  echo "$lock_sum" > web/node_modules/.dynopt-lock-sha256
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
# the first build takes about 4 minutes on 2 cores: print CMake's percentage every 10 %
log=build/setup-build.log
echo "setup: building build/dynopt (first build: about 4 minutes on 2 cores; log: $log)" >&2
set +e
cmake --build build --target dynopt -j"$(nproc)" 2>&1 | tee "$log" |
  awk -v start="$(date +%s)" '
    /^\[ *[0-9]+%\]/ {
      p = substr($0, 2, 3) + 0
      if (p >= last + 10 || (p == 100 && last < 100)) {
        printf "setup: build %3d %% (%d s)\n", p, systime() - start > "/dev/stderr"
        last = p
      }
    }'
status=${PIPESTATUS[0]}
set -e
if [ "$status" -ne 0 ]; then
  tail -n 40 "$log" >&2
  echo "setup: the build failed (full log: $log)" >&2
  exit "$status"
fi
echo "setup: built build/dynopt" >&2

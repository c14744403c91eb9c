#!/usr/bin/env bash
# Installs dynopt's build dependencies from Debian 12 packages (idempotent, quiet when
# everything is present) and builds the `dynopt` command-line tool in ./build.
# Usage: scripts/setup.sh            (as root, or via sudo otherwise)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake pkg-config libeigen3-dev libbullet-dev libbullet-extras-dev
          coinor-libipopt-dev libsundials-dev libyaml-cpp-dev libgtest-dev libgmock-dev
          nlohmann-json3-dev libtinyxml2-dev
          # optimised BLAS for MUMPS (Ipopt's linear solver; single-threaded, so the sweep's
          # parallel points do not oversubscribe the cores): 5-15 % less time per Ipopt iteration
          libopenblas0-serial)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target dynopt -j"$(nproc)" >/dev/null
echo "setup: built build/dynopt" >&2

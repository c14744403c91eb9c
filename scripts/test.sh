#!/usr/bin/env bash
# Builds everything in ./build and runs the whole test suite with CTest.
#
#   scripts/test.sh                     Release build in ./build, every test
#   scripts/test.sh --sanitize [ARGS]   GCC with -fsanitize=address,undefined (any report is
#                                       fatal, LeakSanitizer on) in ./build-asan, -O2 -g; every
#                                       test, or the CTest ARGS given (e.g. -L engine, -E Jump)
#   SANITIZE_TARGETS="a b" scripts/test.sh --sanitize -L engine
#                                       builds only those targets (tests are labelled by
#                                       module: engine, bodies, tasks, speech, app)
#
# Sanitizer options: scripts/sanitizers/asan.supp and ubsan.supp, lsan.supp (every suppression
# with its reason; empty today); ASAN_OPTIONS, UBSAN_OPTIONS and LSAN_OPTIONS set here.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${1:-}" = "--sanitize" ]; then
  shift
  supp=$(pwd)/scripts/sanitizers
  asan=detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1
  export ASAN_OPTIONS="$asan:detect_stack_use_after_return=1:suppressions=$supp/asan.supp"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp"
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDYNOPT_SANITIZE=ON \
    -DDYNOPT_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
  targets=()
  for t in ${SANITIZE_TARGETS:-}; do targets+=(--target "$t"); done
  cmake --build build-asan -j"$(nproc)" "${targets[@]}"
  cd build-asan && ctest --output-on-failure -j"$(nproc)" "$@"
  exit
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
cd build && ctest --output-on-failure -j"$(nproc)"

#!/usr/bin/env bash
# Fuzzes one input format of dynopt with libFuzzer, AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer.
#
#   scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]     TARGET: task model osim guess sweep
#
# Builds build-fuzz/fuzz_TARGET with clang (CXX, default clang++-14; Debian packages clang-14
# and libclang-rt-14-dev, which holds libFuzzer) and DYNOPT_FUZZ=ON, then runs it for SECONDS on
# one core (nice 15, or NICE): inputs slower than 1 s are hangs, more than 2 GB of memory is a
# failure. SECONDS 0 means no time limit (then pass e.g. -runs=1000000). Inputs are capped at
# MAX_LEN bytes (default 4096; osim 65536).
# The harnesses are app/fuzz_inputs.hpp (what one input of each target is) and
# tests/fuzz/fuzz_target.cpp. The corpus grows in build-fuzz/corpus/TARGET (kept between runs);
# it is seeded from the committed regression inputs tests/fuzz/corpus/TARGET/ and the shipped
# files (configs/, and ../shared/data/opensim for osim when present), copied at each start.
# Findings (crash-*, timeout-*, leak-*, oom-*) land in build-fuzz/findings/TARGET/: fix the
# fault, then commit the input to tests/fuzz/corpus/TARGET/, which the normal suite replays
# (tests/app/fuzz_corpus_test.cpp). Reproduce one: build-fuzz/fuzz_TARGET FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

usage() {
  sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
}
[ $# -ge 2 ] || usage
target=$1
seconds=$2
shift 2
case "$target" in task | model | osim | guess | sweep) ;; *) usage ;; esac
[[ "$seconds" =~ ^[0-9]+$ ]] || usage

cxx=${CXX:-clang++-14}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DDYNOPT_FUZZ=ON \
  -DDYNOPT_BUILD_TESTS=OFF -DDYNOPT_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
nice -n "${NICE:-15}" cmake --build build-fuzz -j"${JOBS:-1}" --target "fuzz_$target"

seeds=build-fuzz/seeds/$target
corpus=build-fuzz/corpus/$target
findings=build-fuzz/findings/$target
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$findings"
n=0
seed() {  # seed FILE...: copies files as seeds under numbered names
  for f in "$@"; do
    [ -f "$f" ] || continue
    n=$((n + 1))
    cp "$f" "$seeds/shipped-$n-$(basename "$f")"
  done
}
case "$target" in
  task)
    # every shipped task; those with include fragments also as one input with %%file sections,
    # the fragments placed beside the task (the harness reads no task file outside its folder)
    for f in configs/*/*.yaml; do
      grep -qE '^(bodies|axes|task):' "$f" && continue
      seed "$f"
      if grep -q '^include:' "$f"; then
        n=$((n + 1))
        out="$seeds/shipped-$n-with-fragments-$(basename "$f")"
        sed -E '/^include:/ s#[^][ ,]*/##g' "$f" >"$out"
        dir=$(dirname "$f")
        for inc in $(sed -n 's/^include: *\[\{0,1\}\([^]]*\)\]\{0,1\}/\1/p' "$f" | tr ',' ' '); do
          [ -f "$dir/$inc" ] || continue
          { printf '%%%%file %s\n' "$(basename "$inc")"; cat "$dir/$inc"; } >>"$out"
        done
        printf '%%%%set name=fuzzed\n' >>"$out"
      fi
    done
    ;;
  model) seed configs/models/*.yaml ;;
  osim)
    seed ../shared/data/opensim/*.osim ../shared/data/opensim/*/*.osim
    # small seeds: the gait models cut down to a few bodies (fast to mutate)
    for src in ../shared/data/opensim/gait10dof18musc.osim \
      ../shared/data/opensim/gait2354_simbody.osim; do
      [ -f "$src" ] && command -v python3 >/dev/null || continue
      for bodies in pelvis pelvis,femur_r pelvis,femur_r,tibia_r pelvis,femur_r,tibia_r,calcn_r; do
        n=$((n + 1))
        python3 tests/fuzz/osim_seed.py "$src" "$seeds/cut-$n-$(basename "$src" .osim).osim" \
          "$bodies"
      done
    done
    ;;
  guess) seed configs/*/*.sto $(find tests -name '*.csv' -o -name '*.sto' | grep -v corpus) ;;
  sweep)
    for f in configs/*/*.yaml; do
      grep -qE '^(axes|task):' "$f" || continue
      n=$((n + 1))
      sed 's/^task:.*/task: task.yaml/' "$f" >"$seeds/shipped-$n-$(basename "$f")"
    done
    ;;
esac
[ -d "tests/fuzz/corpus/$target" ] && find "tests/fuzz/corpus/$target" -type f ! -name README.md \
  -exec cp {} "$seeds/" \;
dict=()
[ -f "tests/fuzz/dict/$target.dict" ] && dict=(-dict="$root/tests/fuzz/dict/$target.dict")

echo "fuzz_$target: $(ls "$seeds" | wc -l) seeds, corpus $(ls "$corpus" | wc -l) inputs," \
  "$seconds s" >&2
cd build-fuzz
supp=$root/scripts/sanitizers
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:suppressions=$supp/asan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:\
suppressions=$supp/ubsan.supp}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$supp/lsan.supp}"
# the harness writes its inputs only below $TMPDIR/dynopt_fuzz_*/ (one folder per process): on
# the tmpfs /dev/shm when there is one, as every input is written and removed again (on this
# machine's ext4 disk that made 15 times fewer executions per second: 266 against 4000 for guess)
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
case "$target" in osim) max_len=65536 ;; *) max_len=4096 ;; esac
nice -n "${NICE:-15}" "./fuzz_$target" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 \
  -max_len="${MAX_LEN:-$max_len}" -print_final_stats=1 -artifact_prefix="findings/$target/" \
  "${dict[@]}" "$@" "corpus/$target" "seeds/$target"

#!/usr/bin/env bash
# Benchmark of the squat jump (a script, not a timed test): solves the planar and/or the 3-D
# jump task from its shipped guess REPEAT times and prints, per run, the solver status,
# iterations, wall time and its split between NLP evaluations and Ipopt (from summary.json),
# the apex height and the re-simulation's apex difference, then the medians.
#   planar       configs/jump/squat_jump_planar.yaml from its shipped guess and NLP point (a
#                warm start)
#   planar-cold  its cold start: dynopt jump guess (forward simulation), then the solve from it
#                without the NLP point (the time printed is the solve's; the guess takes ~1 s)
#   3d, 3d-cold  the same for configs/jump/squat_jump.yaml (the 3-D cold solve takes about an
#                hour; its guess ~3 s)
# Usage: scripts/bench_jump.sh [planar|planar-cold|3d|3d-cold|both] [REPEAT]  (default: planar 1)
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/lib/median.sh
which=${1:-planar}
repeat=${2:-1}
tasks=()
case "$which" in
  planar|planar-cold) tasks=(configs/jump/squat_jump_planar.yaml) ;;
  3d|3d-cold) tasks=(configs/jump/squat_jump.yaml) ;;
  both) tasks=(configs/jump/squat_jump_planar.yaml configs/jump/squat_jump.yaml) ;;
  *) echo "usage: scripts/bench_jump.sh [planar|planar-cold|3d|3d-cold|both] [REPEAT]" >&2
     exit 2 ;;
esac
[ -x build/dynopt ] || { echo "bench_jump: build/dynopt missing (scripts/setup.sh)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cold=()
if [ "${which%-cold}" != "$which" ]; then
  build/dynopt jump guess "${tasks[0]}" --step 0.0025 -o "$out/rollout.sto" 2>/dev/null
  cold=(--set "problem.guess.file=$out/rollout.sto" --set 'problem.guess.nlp_point=""')
fi
for t in "${tasks[@]}"; do
  walls=()
  for r in $(seq 1 "$repeat"); do
    d="$out/$(basename "$t" .yaml)_$r"
    build/dynopt run "$t" -o "$d" --set output.report=false --set solver.progress=false \
      "${cold[@]}" >/dev/null 2>"$d.log" || true
    [ -f "$d/summary.json" ] || { echo "$t: run $r wrote no summary (see log)"; tail -3 "$d.log"; continue; }
    line=$(node -e '
      const s = require(process.argv[1]);
      const t = s.time || {};
      console.log([s.status, s.iterations, s.wall_seconds.toFixed(1),
                   (t.nlp_evaluation_s || 0).toFixed(1), (t.ipopt_internal_s || 0).toFixed(1),
                   (-(s.cost_terms || {}).apex_height).toFixed(4)].join(" "));' "$d/summary.json")
    set -- $line
    resim=$(node -e 'const m = require(process.argv[1]);
      console.log(m.resimulation ? m.resimulation.apex_difference_m.toFixed(4) : "?");' \
      "$d/jump_metrics.json" 2>/dev/null || echo "?")
    printf '%s run %d: %s, %s iterations, %s s wall (NLP evaluations %s s, Ipopt %s s), apex %s m, re-simulation apex difference %s m\n' \
      "$t" "$r" "$1" "$2" "$3" "$4" "$5" "$6" "${resim:-?}"
    walls+=("$3")
  done
  if [ ${#walls[@]} -gt 0 ]; then
    med=$(median "${walls[@]}")
    echo "$t: median wall time $med s over ${#walls[@]} run(s)"
  fi
done

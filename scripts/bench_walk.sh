#!/usr/bin/env bash
# Benchmark of the walks (a script, not a timed test): solves the task chosen below
# REPEAT times and prints, per run, the solver status, iterations, wall time and its split
# between NLP evaluations and Ipopt (summary.json), the speed and the metabolic cost, then the
# median wall time.
#   warm      from the shipped guess and NLP point (the default; the suite's warm-start test)
#   stage1    the first stage from the kinematic template (walk_planar_stage1.yaml, a cold start)
#   3d        the 3-D walk (walk.yaml) from its shipped guess and NLP point
#   3d-stage1 the 3-D first stage from its kinematic template (walk_stage1.yaml, cold, up to
#             the task's 3000 iterations: the shipped pipeline stops it at 2000)
# Usage: scripts/bench_walk.sh [warm|stage1|3d|3d-stage1] [REPEAT]      (default: warm 1)
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/lib/median.sh
which=${1:-warm}
repeat=${2:-1}
case "$which" in
  warm) task=configs/walk/walk_planar.yaml ;;
  stage1) task=configs/walk/walk_planar_stage1.yaml ;;
  3d) task=configs/walk/walk.yaml ;;
  3d-stage1) task=configs/walk/walk_stage1.yaml ;;
  *) echo "usage: scripts/bench_walk.sh [warm|stage1|3d|3d-stage1] [REPEAT]" >&2; exit 2 ;;
esac
[ -x build/dynopt ] || { echo "bench_walk: build/dynopt missing (scripts/setup.sh)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
walls=()
for r in $(seq 1 "$repeat"); do
  d="$out/run_$r"
  build/dynopt run "$task" -o "$d" --set output.report=false --set solver.progress=false \
    >/dev/null 2>"$d.log" || true
  [ -f "$d/summary.json" ] || { echo "$task: run $r wrote no summary (see log)"; tail -3 "$d.log"; continue; }
  line=$(node -e '
    const s = require(process.argv[1]), m = require(process.argv[2]);
    const t = s.time || {};
    console.log([s.status, s.iterations, s.wall_seconds.toFixed(1),
                 (t.nlp_evaluation_s || 0).toFixed(1), (t.ipopt_internal_s || 0).toFixed(1),
                 m.speed_m_per_min.toFixed(1), s.objective.toFixed(2)].join(" "));' \
    "$d/summary.json" "$d/walk_metrics.json")
  set -- $line
  printf '%s run %d: %s, %s iterations, %s s wall (NLP evaluations %s s, Ipopt %s s), speed %s m/min, objective %s J/m\n' \
    "$task" "$r" "$1" "$2" "$3" "$4" "$5" "$6" "$7"
  walls+=("$3")
done
if [ ${#walls[@]} -gt 0 ]; then
  med=$(median "${walls[@]}")
  echo "$task: median wall time $med s over ${#walls[@]} run(s)"
fi

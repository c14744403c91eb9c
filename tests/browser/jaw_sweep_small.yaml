# A small speaking-rate sweep for the browser test of the sweep report (tests/browser): two
# frequencies x two openings of configs/speech/jaw_cycle.yaml, post-processed by
# `dynopt speech metrics` like configs/speech/rate_sweep.yaml (~15 s on 2 cores).
task: ../../configs/speech/jaw_cycle.yaml
output: results/jaw_sweep_small
jobs: 2
axes:
  - key: problem.time.final
    values: [4, 5]
    label: f (Hz)
    transform: reciprocal
  - key: problem.point_constraints[1].amplitude
    values: [0.005, 0.010]
    label: A (m)
post:
  command: ["{dynopt}", speech, metrics, "{dir}"]
  creates: speech_metrics.json
metrics:
  - speech_metrics.json:energy.per_cycle_J
  - speech_metrics.json:energy.per_second_W
  - speech_metrics.json:excitation.peak_muscle
plots:
  - {y: "speech_metrics.json:energy.per_cycle_J", label: "metabolic energy per cycle (J)"}

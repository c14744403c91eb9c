task: task.yaml
output: out
jobs: 1
axes:
  - key: problem.time.final
    values: [1, 2, 4]
    label: f (Hz)
    transform: reciprocal
    chain_from: 2
  - key: transcription.intervals
    values: [8, 16]
set: { name: swept }
metrics: [objective]
plots:
  - { y: objective, label: "J" }
report: false

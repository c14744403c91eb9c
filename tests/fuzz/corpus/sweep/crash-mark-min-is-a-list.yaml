task: task.yaml
axes:
  - {key: problem.time.final, values: [1, 2]}
plots:
  - {y: objective, mark_min: [1]}

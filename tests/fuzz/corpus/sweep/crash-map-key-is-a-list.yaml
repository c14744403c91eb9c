task: task.yaml
axes:
  - {key: problem.time.final, values: [1, 2]}
? [a, b]
: 1

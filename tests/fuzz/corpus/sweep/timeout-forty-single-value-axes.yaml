task: task.yaml
axes:
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]
  - key: problem.time.final
    values: [1]

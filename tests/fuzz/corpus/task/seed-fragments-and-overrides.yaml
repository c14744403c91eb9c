name: di
plant: { type: double_integrator }
include: [time.yaml, sub/costs.yaml]
problem:
  initial: { x: 0.0, v: 0.0 }
  final: { x: 1.0, v: 0.0 }
  bounds: { "*": [-10, 10] }
transcription: { type: trapezoidal, intervals: 8 }
%%file time.yaml
problem:
  time: { initial: 0.0, final: 1.0 }
%%file sub/costs.yaml
problem:
  costs:
    - { type: control_effort, weight: 1.0 }
%%set problem.time.final=2.0
%%set transcription={type: hermite_simpson, intervals: 4}

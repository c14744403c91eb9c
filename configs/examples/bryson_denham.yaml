# Bryson-Denham problem (Bryson & Ho 1975, Applied Optimal Control, sec. 3.11): a double
# integrator with a state inequality constraint.
#   x' = v, v' = u; x(0) = 0 m, v(0) = 1 m/s, x(1) = 0 m, v(1) = -1 m/s; x(t) <= l = 1/9 m;
#   minimise J = 1/2 int u^2 dt.
# Known answer (l <= 1/6): J* = 4 / (9 l) = 4 (m^2/s^3); the constraint is active on [3l, 1 - 3l].
name: bryson_denham
include: ../fragments/ipopt_exact.yaml
plant: { type: double_integrator }
problem:
  time: { initial: 0.0, final: 1.0 }      # s
  initial: { x: 0.0, v: 1.0 }             # m, m/s
  final: { x: 0.0, v: -1.0 }              # m, m/s
  costs:
    - { type: control_effort, weight: 0.5 }                     # 1/2 int u^2 dt
  path_constraints:
    - { type: bounds, variable: x, upper: 0.1111111111111111 }  # m, x <= 1/9
# Hermite-Simpson represents the piecewise-cubic optimum exactly; with N = 60 the arc junctions
# t = 1/3 and 2/3 s are mesh points (the path constraint is imposed at mesh points).
transcription: { type: hermite_simpson, intervals: 60 }
output: { dir: results/bryson_denham }

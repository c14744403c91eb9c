# Minimum-effort double integrator: move a unit mass 1 m in 1 s, from rest to rest.
#   x' = v, v' = u;  x(0) = 0 m, v(0) = 0 m/s, x(1) = 1 m, v(1) = 0 m/s;  minimise J = int u^2 dt.
# Known answer: u*(t) = 6 - 12 t (m/s^2), J* = 12 (m^2/s^3).
# Trapezoidal collocation is second order: with N = 50 intervals J is within 2e-3 (relative) of 12.
name: double_integrator
include: ../fragments/ipopt_exact.yaml
plant:
  type: double_integrator
  control_bound: 50.0        # m/s^2, |u| <= 50 (inactive: |u*| <= 6)
problem:
  time: { initial: 0.0, final: 1.0 }     # s, fixed final time
  initial: { x: 0.0, v: 0.0 }            # m, m/s
  final: { x: 1.0, v: 0.0 }              # m, m/s
  costs:
    - { type: control_effort, controls: "u", exponent: 2, weight: 1.0 }   # int u^2 dt
transcription: { type: trapezoidal, intervals: 50 }
output: { dir: results/double_integrator, write_sto: true }

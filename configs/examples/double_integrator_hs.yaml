# The minimum-effort double integrator of double_integrator.yaml, with Hermite-Simpson
# collocation. Known answer J* = 12 (m^2/s^3); the cubic state trajectory is represented
# exactly, so Hermite-Simpson reproduces J* to solver tolerance for any N.
name: double_integrator_hs
include: double_integrator.yaml          # same plant, problem and solver; override below
transcription: { type: hermite_simpson, intervals: 50 }
output: { dir: results/double_integrator_hs }

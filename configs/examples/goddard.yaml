# Goddard rocket, COPS 3.0 problem "goddard" (Dolan, More & Munson 2004, Benchmarking
# optimization software with COPS 3.0, Argonne report ANL/MCS-TM-246). Dimensionless units
# (height in Earth radii h0, speed in sqrt(g0 h0), mass in initial masses, time in sqrt(h0/g0)):
#   h' = v,  v' = (T - D(h, v)) / m - 1/h^2,  m' = -T / c,  D = Dc v^2 exp(-hc (h - 1)),
#   Dc = 310, hc = 500, c = 0.5, 0 <= T <= 3.5.
#   h(0) = 1, v(0) = 0, m(0) = 1, m(tf) = 0.6, tf free; maximise the final height h(tf).
# Known answer (COPS 3.0): h(tf) = 1.01283, i.e. objective -1.01283 (weight -1).
name: goddard
include: ../fragments/ipopt_exact.yaml
plant: { type: goddard }       # COPS parameters are the defaults (dynopt describe goddard)
problem:
  time:
    initial: 0.0
    final: [0.01, 1.0]         # free final time (dimensionless)
    final_guess: 0.2
  initial: { h: 1.0, v: 0.0, m: 1.0 }
  final: { m: 0.6 }
  guess:
    values: { h: 1.0, v: 0.05, m: 0.8, T: 1.75 }   # COPS-like start: low, slow, half thrust
  costs:
    - { type: endpoint_value, variable: h, at: final, weight: -1.0 }   # maximise h(tf)
transcription: { type: hermite_simpson, intervals: 100 }
output: { dir: results/goddard }

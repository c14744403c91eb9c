# Brachistochrone (Johann Bernoulli 1696): the curve of fastest descent from rest.
#   x' = v sin(theta), y' = v cos(theta), v' = g cos(theta)   (y measured downward, m; v in m/s;
#   theta in rad from the vertical). Start at the origin at rest; end at x = 1 m with y free.
# Known answer: with y(tf) free the optimal cycloid ends horizontally, x_f = pi R, so
#   T* = sqrt(pi / g) = 0.566 s (g = 9.80665 m/s^2).
name: brachistochrone
include: ../fragments/ipopt_exact.yaml
plant: { type: brachistochrone, gravity: 9.80665 }   # m/s^2
problem:
  time:
    initial: 0.0
    final: [0.1, 2.0]          # s, free final time
    final_guess: 0.5           # s
  bounds:
    theta: [-1.5707963267948966, 3.141592653589793]   # rad, [-pi/2, pi]: inactive at the optimum
  initial: { x: 0.0, y: 0.0, v: 0.0 }                 # m, m, m/s
  final: { x: 1.0 }                                   # m; y(tf) and v(tf) free
  costs:
    - { type: final_time, weight: 1.0 }               # minimise tf (s)
transcription: { type: hermite_simpson, intervals: 50 }
output: { dir: results/brachistochrone }

# The 5 Hz, 10 mm jaw cycle of jaw_cycle.yaml solved with the seed paper's own method: each
# excitation is the linear interpolant of 16 nodes per cycle (Pandy & Anderson's control
# parameterisation), the dynamics are integrated by CVODES (BDF, forward sensitivities) over
# multiple shooting intervals, and Ipopt (limited-memory BFGS) optimises the nodes and the
# interval start states. Everything else (model, constraints, cost) is jaw_cycle.yaml; the
# point constraints at tau = 0 and 0.5 are read from the shooting-node states (0.5 is a node
# with an even number of intervals).
#
#   dynopt run configs/speech/jaw_cycle_shooting.yaml -o results/jaw_5hz_shooting
#
# Compare its energy with the collocation optimum of the same cycle (speech/README.md).
#
# Start point: the collocation optimum with the same 16-node controls (40 trapezoidal
# intervals; objective 0.169003 J), the solution.sto dynopt wrote for
#   dynopt run configs/speech/jaw_cycle.yaml -o R --set transcription.intervals=40 \
#       --set transcription.controls=nodes --set transcription.control_nodes=16
#   cp R/solution.sto configs/speech/jaw_cycle_shooting_guess.sto
# (initialising shooting from collocation; from the free-control guess of jaw_cycle.yaml the
# solve takes ~230 instead of ~170 iterations: --set problem.guess.file=jaw_cycle_guess.sto).
include: jaw_cycle.yaml
name: jaw_cycle_shooting
problem:
  guess:
    file: jaw_cycle_shooting_guess.sto
transcription:
  type: multiple_shooting
  # 16 intervals: each spans one control-node segment, so each interval's sensitivities are
  # 42 start states + 2 x 17 node values (76; 8 intervals need 93-110)
  intervals: 16
  control_nodes: 16
  # Tolerances: rtol 1e-5 and atol 1e-6 (state units: m, rad, m/s, normalised force) change
  # the objective by < 1e-5 relative against rtol 1e-6 / atol 1e-9 and take half the steps;
  # the states alone choose the steps (sensitivity error control off: 4x fewer steps).
  rtol: 1.0e-5
  atol: 1.0e-6
  sensitivity_error_control: false
  # the 16 intervals are integrated by 2 threads (the results do not depend on the count)
  threads: 2

# The 3-D squat jump by the paper's own method (Pandy & Anderson 2000; Anderson & Pandy 1999):
# the excitations as 16 linearly interpolated control nodes per free excitation (27 free, the
# left side tied to the right: 432 unknowns, the paper's 864 without the symmetry),
# forward-integrated by CVODES (multiple shooting over the 16 node segments, with
# sensitivities). The goal, start state and constraints are squat_jump.yaml's, with forward
# dynamics: shooting integrates the model itself (the implicit formulation is a collocation
# device). A benchmark, not a test: start it from a collocation solution of squat_jump.yaml,
# whose excitations are on the same 16 nodes:
#   dynopt run configs/jump/squat_jump.yaml -o results/jump
#   dynopt run configs/jump/squat_jump_shooting.yaml \
#       --set 'problem.guess={file: "", result: results/jump}' -o results/jump_shooting
# Measured that way with --set solver.max_iterations=12 (2-core machine shared with a CI run,
# 34 s per iteration, 99 % in CVODES): continuity defects 1.48e-2 -> 9.3e-6 by iteration 12,
# jump 0.3991 m against the collocation's 0.3997 m (-0.15 %), re-simulated apex 0.0 mm. Not
# converged: a 34-iteration run left this optimum (objective -1.195 against -1.360), then
# CVODES failed (CV_CONV_FAILURE).
name: squat_jump_shooting
plant:
  type: musculoskeletal
  model: ../models/fullbody_23dof_54mus.yaml
  min_excitation: 0.01
problem:
  include: fragments/squat_start.yaml
  time: {initial: 0.0, final: [0.1, 1.0]}
  bounds:
    # rad, inside the path-fitting ranges (configs/models/README.md)
    "q/knee_angle_*": [-2.0, 0.15]          # no hyperextension beyond 8.6 deg
    "q/hip_flexion_*": [-0.5, 1.55]         # -29 .. 89 deg (fitted -30 .. 90)
    "q/hip_adduction_*": [-0.85, 0.5]       # fitted -50 .. 30 deg
    "q/hip_rotation_*": [-0.75, 0.75]       # fitted +-45 deg
    "q/lumbar_extension": [-1.3, 0.43]      # fitted -75 .. 25 deg
    "q/lumbar_bending": [-0.75, 0.75]       # fitted +-45 deg
    "q/lumbar_rotation": [-0.75, 0.75]      # fitted +-45 deg
    # normalised tendon forces: the De Groote 2016 tendon curve is slightly negative below the
    # slack length (down to about -0.02), and several tendons are slack in the squat
    "ft/*": [-0.05, 5.0]
  tied_controls:
    - {from: "e/*_r", to: "e/*_l"}
  guess:
    # the shipped collocation solution (better: a run folder of squat_jump.yaml, --set below)
    file: squat_jump_guess.sto
  costs:
    - {name: apex_height, type: endpoint_value, variable: com/apex_height, at: final,
       weight: -1.0}
    - {name: excitation_effort, type: control_effort, controls: "e/*", weight: 0.001}
  path_constraints:
    # a squat jump: the push starts from the static squat without a countermovement (the
    # definition of the task in jump experiments); without it the optimiser pumps energy into
    # the contact and joint springs with repeated dips over the whole time window
    - {name: no_countermovement, type: bounds, variable: com_velocity/y, lower: 0.0}
    # no flight before tf: the front contact sphere of each foot (on the toes) stays in the
    # ground (clearance <= 0) at every mesh point but the last; a geometric bound keeps its
    # gradient where a bound on the ground force would have none once a foot is up (the 3-D
    # squat has only 0.11 mm of toe penetration at t0)
    - {name: toe_contact_r, type: bounds, variable: contact_clearance/r_toe, upper: 0.0,
       at_final: false}
    - {name: toe_contact_l, type: bounds, variable: contact_clearance/l_toe, upper: 0.0,
       at_final: false}
    # no contact sphere deeper than 3 mm in the ground (~780 N per sphere): the collocation
    # mesh cannot follow the contact springs' ringing beyond that, and without the bound the
    # optimiser gains height from the discretisation (measured on the planar task: re-simulated
    # apex 6.0 cm below the solution's at 100 intervals without it, 3.9 cm with it)
    - {name: penetration, type: bounds, variable: "contact_clearance/*", lower: -0.003}
  endpoint_constraints:
    # lift-off at tf: every contact sphere of both feet at least 0.5 mm above the ground
    - {type: endpoint_value, variable: contact_clearance/r_heel_lat, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/r_heel_med, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/r_toe_lat, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/r_toe_med, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/r_toe, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/l_heel_lat, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/l_heel_med, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/l_toe_lat, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/l_toe_med, lower: 0.0005}
    - {type: endpoint_value, variable: contact_clearance/l_toe, lower: 0.0005}
transcription:
  type: multiple_shooting
  intervals: 16            # one per control-node segment
  control_nodes: 16
  path_points_per_interval: 4
  rtol: 1.0e-5
  atol: 1.0e-6
  sensitivity_error_control: false
  threads: 2
solver:
  type: ipopt
  hessian: limited_memory
  limited_memory_max_history: 30
  max_iterations: 3000
  tolerance: 1e-6
  constraint_tolerance: 1e-6
  acceptable_tolerance: 1e-4
  ipopt:
    bound_push: "1e-8"
    bound_frac: "1e-8"
    acceptable_iter: "10"

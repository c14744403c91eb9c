# The planar squat jump by the paper's own method (Pandy & Anderson 2000; Anderson & Pandy
# 1999): the excitations as 16 linearly interpolated control nodes per free excitation,
# forward-integrated by CVODES (multiple shooting over the 16 node segments, with
# sensitivities); the goal, start state and constraints of squat_jump_planar.yaml, with
# forward dynamics (shooting integrates the model itself; the implicit formulation is a
# collocation device). Its guess is the collocation task's shipped solution (the issue's
# "started from the collocation solution"):
#   dynopt run configs/jump/squat_jump_planar_shooting.yaml -o results/jump_planar_shooting
# Measured from that guess (2-core machine shared with other jobs, ~3 s per iteration, 97 %
# of it in CVODES with sensitivities): the first iterate has the collocation's objective and
# continuity defects of 1.5e-2; after 6-12 iterations the defects are below 1e-4 with the
# jump height within 0.1 % of the collocation's (the test JumpPlanarShooting runs 8). Then
# L-BFGS leaves this optimum (iteration 13 on: defects 4e-3 to 6e-2, apex 1.16 m after 40
# iterations against 1.26 m): the shooting NLP has no converged solution from this start yet.
# Started from the earlier, lower collocation optimum (0.2999 m), it climbed in 248
# iterations to 0.3061 m (not converged, dual infeasibility ~0.03), the optimum the
# collocation then converged to (squat_jump_planar.yaml's header, steps 3-4).
name: squat_jump_planar_shooting
plant:
  type: musculoskeletal
  model: ../models/planar_10dof_18mus.yaml
  reserve_coordinates: [lumbar_extension]
  reserve_optimal_force: 100.0
  reserve_bound: 2.0
  min_excitation: 0.01
problem:
  include: fragments/squat_start_planar.yaml
  time: {initial: 0.0, final: [0.1, 1.0]}
  bounds:
    "q/knee_angle_*": [-2.0, 0.15]   # rad: no hyperextension beyond 8.6 deg
    # normalised tendon forces: the De Groote 2016 tendon curve is slightly negative below the
    # slack length (down to about -0.02), and several tendons are slack in the squat
    "ft/*": [-0.05, 5.0]
  tied_controls:
    - {from: "e/*_r", to: "e/*_l"}
  guess:
    # the collocation task's converged solution (its states and excitations)
    file: squat_jump_planar_guess.sto
    values: {"tau/lumbar_extension": 0.53}
  costs:
    - {name: apex_height, type: endpoint_value, variable: com/apex_height, at: final,
       weight: -1.0}
    - {name: trunk_reserve, type: control_effort, controls: "tau/*", weight: 0.01}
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
    # optimiser gains height from the discretisation (measured: re-simulated apex 6.0 cm
    # below the solution's at 100 intervals without it, 3.9 cm with it)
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
solver:
  type: ipopt
  hessian: limited_memory
  limited_memory_max_history: 30   # 6 (Ipopt's default): unstable near the optimum
  max_iterations: 3000
  tolerance: 1e-6
  constraint_tolerance: 1e-6
  acceptable_tolerance: 1e-4
  ipopt:
    bound_push: "1e-8"
    bound_frac: "1e-8"
    acceptable_iter: "10"

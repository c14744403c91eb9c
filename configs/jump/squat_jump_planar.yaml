# Maximum-height squat jump, planar companion of squat_jump.yaml (Pandy & Anderson 2000;
# Anderson & Pandy 1999, Comput Methods Biomech Biomed Eng 2:201-231), on the 10-dof,
# 18-muscle sagittal model (configs/models/planar_10dof_18mus.yaml), for the tests and as a
# continuation start.
#
# The body starts at rest in a static squat (fragments/squat_start_planar.yaml) and finds the
# excitations that send its centre of mass (COM) as high as possible: the cost is
# -com/apex_height at tf, the COM height plus the ballistic rise max(v_y, 0)^2 / (2 g) it will
# reach after lift-off. The push ends at lift-off: every contact sphere at least 0.5 mm above
# the ground at tf (so the vertical ground force there is ~0), while the toes stay pressed
# into the ground at every earlier mesh point (no flight phase, no "hovering", inside the
# push). Left and right excitations are identical (tied_controls). The trunk of
# this model has no muscles: lumbar_extension is driven by a reserve (100 N m per unit,
# |tau| <= 2), with a small effort cost; the 3-D task has no reserve.
#
#   dynopt run configs/jump/squat_jump_planar.yaml -o results/jump_planar
#   dynopt jump metrics results/jump_planar      (also run automatically after a solve)
#
# Start state (fragments/squat_start_planar.yaml), from the squat of the DynamicJumper model's
# OptimalJump_IntialStates.sto (pelvis height 0.709 m, pelvis tilt -0.435 rad, hip flexion
# 76 deg, knee -80 deg, lumbar -10 deg) with the ankles free to find flat feet:
#   (cd fragments && dynopt model equilibrium ../../models/planar_10dof_18mus.yaml \
#     --q pelvis_ty=0.709 --q pelvis_tilt=-0.435 --q hip_flexion_r=1.3265 \
#     --q hip_flexion_l=1.3265 \
#     --q knee_angle_r=-1.3963 --q knee_angle_l=-1.3963 --q ankle_angle_r=0.5 \
#     --q ankle_angle_l=0.5 --q lumbar_extension=-0.1745 --start-activation 0.05 \
#     --reserve lumbar_extension --free 'pelvis_t?' --free 'ankle*' -o squat_start_planar.yaml)
# Guess: this task's own converged solution (squat_jump_planar_guess.sto) with Ipopt's final
# variables and multipliers (squat_jump_planar_nlp_point.csv), so that a run is a warm start
# (Solve_Succeeded in 1 iteration, 1 s). Made without data or another solver, on the 2-core
# machine shared with other jobs:
#   1. a forward simulation, not an optimisation, of the extensors ramped to full excitation
#      from the start state until lift-off:
#        dynopt jump guess squat_jump_planar.yaml --step 0.0025 -o push.sto
#   2. the task solved from it (the cold start that the test JumpPlanarSolve runs):
#      Solve_Succeeded in 367 iterations, 209 s; jump height 0.2999 m:
#        dynopt run squat_jump_planar.yaml --set problem.guess.file=push.sto \
#          --set 'problem.guess.nlp_point=""' -o R
#   3. the paper's method from it (squat_jump_planar_shooting.yaml): 80 iterations, then 168
#      from that point (stopped, dual infeasibility flat at ~0.03): jump height 0.3061 m, a
#      better local optimum than step 2's:
#        dynopt run squat_jump_planar_shooting.yaml --set 'problem.guess={file: "", result: R}' \
#          --set solver.max_iterations=80 -o S1
#        dynopt run squat_jump_planar_shooting.yaml -o S2 \
#          --set 'problem.guess={file: "", result: S1, nlp_point: S1/nlp_point.csv}'
#   4. this task from the shooting solution: Solve_Succeeded in 381 iterations, 207 s; jump
#      height 0.3062 m (the shooting's within 0.1 mm), re-simulated apex 0.4 mm higher:
#        dynopt run squat_jump_planar.yaml -o C \
#          --set 'problem.guess={file: "", result: S2, nlp_point: ""}'
#   5. cp C/solution.sto squat_jump_planar_guess.sto
#      cp C/nlp_point.csv squat_jump_planar_nlp_point.csv
name: squat_jump_planar
plant:
  type: musculoskeletal
  model: ../models/planar_10dof_18mus.yaml
  reserve_coordinates: [lumbar_extension]
  reserve_optimal_force: 100.0
  reserve_bound: 2.0
  min_excitation: 0.01
  # accelerations as controls, inverse-dynamics residual as a constraint (Falisse et al. 2019):
  # converged where forward dynamics oscillated on this task
  implicit_multibody: true
  acceleration_bound: 3000.0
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
    file: squat_jump_planar_guess.sto
    nlp_point: squat_jump_planar_nlp_point.csv
    # the lumbar reserve's start where the guess file lacks it (the forward-simulated push)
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
    # no contact sphere deeper than 3 mm in the ground (~780 N per sphere). It guides the
    # solve from the forward-simulated push: without it the same pipeline stops in a poorer
    # optimum (objective -1.094 against -1.258 with it); started from the cold pipeline's
    # 0.300 m solution (step 2 above), the task without it reaches -1.287 (jump 0.330 m, re-simulation -0.2 mm) but
    # stalls near the optimum (552 iterations, dual infeasibility 0.07-0.5)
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
  type: trapezoidal
  # The paper's control parameterisation: every free excitation (and the lumbar reserve) is
  # linear between 16 equally spaced nodes, while the implicit accelerations qdd/* keep a value
  # at every mesh point (they must follow the contact springs). With excitations at every mesh
  # point the optimiser chatters them and the ground force between mesh points and gains height
  # that the dynamics do not give: re-simulated apex 3.7 cm (100 intervals) and 0.54 m (200
  # intervals, a 1 s pumping motion) below the solution's. With nodes and 200 intervals
  # (2.4 ms, ~14 steps per contact-spring period) the CVODES re-simulation of the solution
  # reaches the same apex to 0.2 mm; with nodes and 100 intervals (explicit dynamics), 1.8 cm.
  intervals: 200
  controls: nodes
  control_nodes: 16
  mesh_controls: ["qdd/*"]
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

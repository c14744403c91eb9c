# Maximum-height squat jump (Pandy & Anderson 2000; Anderson & Pandy 1999, Comput Methods
# Biomech Biomed Eng 2:201-231) with the 3-D full-body model (configs/models/
# fullbody_23dof_54mus.yaml: 10 segments, 23 dof, 54 muscles with elastic tendons, 5 contact
# spheres under each foot), arms crossed (the model has no arms; their mass is in the torso).
#
# The body starts at rest in a static squat (fragments/squat_start.yaml) and finds the excitations
# that send its centre of mass (COM) as high as possible: the cost is -com/apex_height at tf, the
# COM height plus the ballistic rise max(v_y, 0)^2 / (2 g) it reaches after lift-off. The push ends
# at lift-off: every contact sphere at least 0.5 mm above the ground at tf (the vertical ground
# force there is ~0), while the toes stay pressed into the ground at every earlier mesh point (no
# flight phase, no "hovering", inside the push). Left and right excitations are identical
# (tied_controls: 27 free excitation histories), excitations in [0.01, 1], no kinematic constraints
# besides the joint ranges of the path fits and the squat jump's "no countermovement" (COM vertical
# velocity >= 0, below), no reserve actuators. A small excitation effort (weight
# 1e-3) regularises the solution and is reported separately in summary.json (cost_terms).
#
#   dynopt run configs/jump/squat_jump.yaml -o results/jump
#   dynopt jump metrics results/jump     (also run automatically after a solve)
#
# Start state (fragments/squat_start.yaml), from the squat of the DynamicJumper model's
# OptimalJump_IntialStates.sto (pelvis height 0.709 m, pelvis tilt -0.435 rad, hip flexion
# 76 deg, adduction -6 deg, rotation 3 deg, knee -80 deg, ankle 31.5 deg, subtalar 14 deg,
# lumbar -10 deg), with the pelvis, hip rotations, subtalar and toe joints free to find the
# static equilibrium of minimal activation on both feet (max activation 0.36):
#   (cd fragments && dynopt model equilibrium ../../models/fullbody_23dof_54mus.yaml \
#     --q pelvis_ty=0.709 --q pelvis_tilt=-0.435 --q hip_flexion_r=1.3265 \
#     --q hip_flexion_l=1.3265 \
#     --q hip_adduction_r=-0.1047 --q hip_adduction_l=-0.1047 --q hip_rotation_r=0.0524 \
#     --q hip_rotation_l=0.0524 --q knee_angle_r=-1.3963 --q knee_angle_l=-1.3963 \
#     --q ankle_angle_r=0.5498 --q ankle_angle_l=0.5498 --q subtalar_angle_r=0.2487 \
#     --q subtalar_angle_l=0.2487 --q lumbar_extension=-0.1745 --start-activation 0.05 \
#     --free 'pelvis_t?' --free pelvis_tilt --free 'mtp*' --free 'subtalar*' \
#     --free 'hip_rotation*' --free-weight 1 -o squat_start.yaml)
# Guess (squat_jump_guess.sto): dynopt's own solution of this task, made by this pipeline (no
# data, nothing from outside):
#   1. a forward simulation (not an optimisation) of the extensors ramped to full excitation
#      from the start state until lift-off:
#        dynopt jump guess squat_jump.yaml --step 0.0025 -o rollout.sto
#   2. the task solved from it without the NLP point below. The objective was flat to 8 digits
#      from iteration ~1240 while L-BFGS did not meet the tolerances; stopped there (by hand
#      at 1328 iterations, 3075 s on the 2-core machine, NLP evaluations 160 s):
#        dynopt run squat_jump.yaml --set problem.guess.file=rollout.sto \
#          --set 'problem.guess.nlp_point=""' --set solver.max_iterations=1328 -o R
#   3. two warm restarts from its point (Solve_Succeeded in 10 iterations, 30 s; then 4, 11 s):
#        dynopt run squat_jump.yaml --set 'problem.guess={file: "", result: R,
#          nlp_point: R/nlp_point.csv}' -o R1        (and R2 from R1 in the same way)
#   4. cp R2/solution.sto squat_jump_guess.sto; cp R2/nlp_point.csv squat_jump_nlp_point.csv
# The NLP point (Ipopt's final variables and multipliers) makes a run of this task a warm
# start: Solve_Succeeded in 1 iteration, 3.6 s solve. A changed task may start from it too,
# but then it is a start point, not a solution; another mesh or task layout cannot use it:
# the run says so and starts from the guess file alone.
# Transcription: the paper's control parameterisation inside the collocation, as in
# squat_jump_planar.yaml (whose task file gives the evidence): the 27 free excitations linear
# between 16 nodes, the implicit accelerations at every one of 200 mesh points. The earlier
# 50-interval task with excitations at every mesh point converged (932 iterations) to a jump
# whose CVODES re-simulation did not leave the ground (apex 0.36 m lower).
name: squat_jump
plant:
  type: musculoskeletal
  model: ../models/fullbody_23dof_54mus.yaml
  min_excitation: 0.01
  # accelerations as controls, inverse-dynamics residual as a constraint (Falisse et al. 2019):
  # converged where forward dynamics oscillated on this task
  implicit_multibody: true
  acceleration_bound: 3000.0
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
    file: squat_jump_guess.sto
    nlp_point: squat_jump_nlp_point.csv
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
    # no contact sphere deeper than 3 mm in the ground (~780 N per sphere): it guides the solve
    # from the forward-simulated push (squat_jump_planar.yaml gives the planar evidence)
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

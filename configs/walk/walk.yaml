# 3-D walk at minimum metabolic energy per metre, speed predicted (issue 12; Anderson & Pandy
# 2001, J Biomech Eng 123:381), on the full-body model (configs/models/fullbody_23dof_54mus.yaml:
# 23 dof, 54 muscles with elastic tendons, 5 contact spheres under each foot).
#
# Half a gait cycle (right heel strike to left heel strike) with the symmetric map of
# engine/components/goals.hpp: every right-side state and excitation at tf equals its left partner
# at t0 and vice versa; pelvis tilt and height, forward speed and lumbar extension are periodic;
# pelvis list, rotation, lateral position and speed, lumbar bending and rotation change sign
# (the mirror image about the sagittal plane); pelvis forward position is free at tf (the step
# length is predicted). The map covers the states and the excitations but not the accelerations
# qdd/*: with the inverse-dynamics residual imposed at tf, mirrored states, excitations and
# accelerations would make 19 of its 23 rows at tf repeat the rows at t0 (the model is
# left-right symmetric), linearly dependent equality constraints; with them mapped Ipopt's dual
# infeasibility stalled at 1e3, without them it fell to 1e0 (configs/walk/README.md).
# Final time and speed are free:
#
#   J = integral of metabolic_rate_with_basal dt / (x_pelvis(tf) - x_pelvis(t0))   (J/m)
#       + small regularisation terms, reported separately in summary.json
#
# The formulation is walk_planar.yaml's (its header says why each choice): implicit multibody
# with a small acceleration regularisation, contact onset 1 mm wide, Bhargava switches 0.05 m/s
# and 1 W/kg wide, no flight phase (total vertical ground force >= 300 N, 0.4 body weight).
# What the 3-D body adds: the feet may not pass through each other (contact_gap: the smallest
# mediolateral gap between the contact spheres of the two calcanei, and of the two toes, at least
# 3 cm; the spheres are 2 cm across), and the back has its own muscles (erector spinae,
# obliques): no reserve actuators, no pelvis residuals.
#
# CONVERGED TO IPOPT'S ACCEPTABLE LEVEL (configs/walk/README.md, "The 3-D walk"): the shipped
# guess and NLP point are run g1's final point (210.44 J/m at 102.0 m/min, found through the
# speed sweep: w4's optimum, 214.12 J/m at 106.1 m/min, is a local one; e3 on the way met the
# full tolerance 1e-4 at 214.1246 J/m); a run is a warm start from it that Ipopt ends at its
# acceptable level (a scaled error <= 1e-2 in 15 iterations in a row: 23 to 253 iterations,
# 16 to 170 s, in the runs of this session). Its CVODES re-simulation follows the pelvis to
# 2.1 mm. Made from the kinematic template (no measured data) by the commands below;
# s1 to e2 ran with the earlier transcription (50 intervals, the excitations at every mesh
# point; walk_stage1.yaml includes this task's): add --set 'transcription={type: trapezoidal,
# intervals: 50}' to each of them to rerun them; s1 to w100 ran before the residual scale and
# the objective scaling below: add --set plant.implicit_residual_scale=1
# --set 'solver.ipopt={obj_scaling_factor: "1", mu_init: "0.1"}' to rerun them as they ran.
#   dynopt walk template configs/walk/walk.yaml -o configs/walk/walk_template.sto
#   dynopt run configs/walk/walk_stage1.yaml -o s1 --set solver.max_iterations=2000 \
#       --set plant.metabolic_velocity_smoothing=0 --set plant.metabolic_power_smoothing=0
#   dynopt run configs/walk/walk_stage1.yaml -o s2 --set solver.max_iterations=1000 \
#       --set 'problem.guess={file: "", result: s1, nlp_point: s1/nlp_point.csv}'
#   dynopt run configs/walk/walk_stage1.yaml -o b2 --set solver.max_iterations=517 \
#       --set 'problem.time={initial: 0.0, final: [0.5499, 0.5501], final_guess: 0.55}' \
#       --set 'problem.guess={file: "", result: s2}' \
#       --set 'solver.ipopt={bound_push: "1e-8", bound_frac: "1e-8", mu_init: "1e-4"}'
#   dynopt run configs/walk/walk.yaml -o c3 --set solver.max_iterations=1131 \
#       --set 'problem.guess={file: "", result: b2, nlp_point: b2/nlp_point.csv}'
#   dynopt run configs/walk/walk.yaml -o c4 --set solver.max_iterations=947 \
#       --set solver.limited_memory_max_history=30 \
#       --set 'problem.guess={file: "", result: c3, nlp_point: c3/nlp_point.csv}'
#   dynopt run configs/walk/walk.yaml -o e2 --set solver.max_iterations=1500 \
#       --set solver.limited_memory_max_history=30 \
#       --set 'problem.guess={file: c4/solution.sto, nlp_point: ""}' \
#       --set 'solver.ipopt={bound_push: "1e-8", bound_frac: "1e-8", mu_init: "1e-6"}'
# then the excitations on 16 nodes, first on 50 intervals, then on this task's 100:
#   dynopt run configs/walk/walk.yaml -o n1 --set solver.max_iterations=1467 \
#       --set 'transcription={type: trapezoidal, intervals: 50, controls: nodes,
#              control_nodes: 16, mesh_controls: ["qdd/*"]}' \
#       --set 'problem.guess={file: e2/solution.sto, nlp_point: ""}'
#   dynopt run configs/walk/walk.yaml -o w100 --set solver.max_iterations=1000 \
#       --set 'problem.guess={file: "", result: n1}'
# then this file's objective scaling and small initial barrier, first with the residual in N m
# (e3: Solve_Succeeded, 380 iterations, 559 s), then in units of 10 N m (its multipliers times
# 10) for w3 and w4 (acceptable level, 96 and 97 iterations, 67 and 73 s):
#   dynopt run configs/walk/walk.yaml -o e3 --set plant.implicit_residual_scale=1 \
#       --set 'problem.guess={file: "", result: w100, nlp_point: w100/nlp_point.csv}'
#   awk -F, -v OFS=, '$1 == "g" && $5 ~ /^path\/inverse_dynamics_residual/ \
#       {$2 = sprintf("%.17g", 10 * $2)} 1' e3/nlp_point.csv > e3_nlp_point_10.csv
#   dynopt run configs/walk/walk.yaml -o w3 \
#       --set 'problem.guess={file: "", result: e3, nlp_point: e3_nlp_point_10.csv}'
#   dynopt run configs/walk/walk.yaml -o w4 \
#       --set 'problem.guess={file: "", result: w3, nlp_point: w3/nlp_point.csv}'
# then the speed sweep from w4's point (speed_sweep.yaml: at 1.6667 m/s it found 210.52 J/m,
# below w4's 214.12) and the free speed again from that point (g1: acceptable level, 68
# iterations, 49 s):
#   cp w4/solution.sto configs/walk/walk_guess.sto
#   cp w4/nlp_point.csv configs/walk/walk_nlp_point.csv
#   dynopt sweep configs/walk/speed_sweep.yaml -o sw --set solver.max_iterations=800
#   dynopt run configs/walk/walk.yaml -o g1 --set 'problem.guess={file: "",
#       result: sw/points/point_3-1.6667, nlp_point: sw/points/point_3-1.6667/nlp_point.csv}'
#   cp g1/solution.sto configs/walk/walk_guess.sto
#   cp g1/nlp_point.csv configs/walk/walk_nlp_point.csv
# (s1 and s2 ran with an earlier map that also mirrored the accelerations, see above; b2, c3,
# c4 and n1 were stopped by hand after the iterations given; 51 min up to e2 and 65 min for n1
# and w100 on the 2-core machine shared with other jobs.)
# Run and post-process (walk_metrics.json with the CVODES re-simulation, gait_curves.csv):
#   dynopt run configs/walk/walk.yaml -o results/walk
name: walk
plant:
  type: musculoskeletal
  model: ../models/fullbody_23dof_54mus.yaml
  min_excitation: 0.01
  implicit_multibody: true
  contact_smoothing: 1.0e-3
  metabolic_velocity_smoothing: 0.05
  metabolic_power_smoothing: 1.0
  # the inverse-dynamics residual rows in units of 10 N m (10 N on the pelvis translations):
  # Ipopt's absolute constraint tolerances (its acceptable level: 1e-2) then mean 0.1 N m of
  # residual joint moment; in N m the residual rows alone kept the run from ever being
  # acceptable (1.7e-2 N m at w100; configs/walk/README.md, run w1)
  implicit_residual_scale: 10.0
problem:
  # half cycle: 0.3 .. 0.8 s (cadence 75 .. 200 steps/min)
  time: {initial: 0.0, final: [0.3, 0.8], final_guess: 0.55}
  bounds:
    # rad or m, inside the path-fitting ranges (configs/models/README.md)
    "q/pelvis_tilt": [-0.35, 0.35]
    "q/pelvis_list": [-0.35, 0.35]
    "q/pelvis_rotation": [-0.5, 0.5]
    "q/pelvis_tx": [0.0, 2.5]
    "q/pelvis_ty": [0.75, 1.1]
    "q/pelvis_tz": [-0.2, 0.2]
    "q/hip_flexion_*": [-0.52, 1.4]         # fitted -30 .. 90 deg
    "q/hip_adduction_*": [-0.5, 0.5]        # fitted -50 .. 30 deg
    "q/hip_rotation_*": [-0.7, 0.7]         # fitted +-45 deg
    "q/knee_angle_*": [-1.7, 0.0]
    "q/ankle_angle_*": [-0.7, 0.5]
    "q/subtalar_angle_*": [-0.5, 0.5]
    "q/mtp_angle_*": [-0.5, 0.8]
    "q/lumbar_extension": [-0.5, 0.4]       # fitted -75 .. 25 deg
    "q/lumbar_bending": [-0.5, 0.5]         # fitted +-45 deg
    "q/lumbar_rotation": [-0.5, 0.5]        # fitted +-45 deg
    "v/*": [-15.0, 15.0]
    "v/pelvis_tx": [0.2, 3.0]
    "v/pelvis_ty": [-1.0, 1.0]
    "v/pelvis_tz": [-1.0, 1.0]
    "a/*": [0.01, 1.0]
    "e/*": [0.01, 1.0]
    # normalised tendon forces: the De Groote 2016 tendon curve is slightly negative below the
    # slack length (down to about -0.02)
    "ft/*": [-0.05, 5.0]
  initial: {"q/pelvis_tx": 0.0}
  guess:
    file: walk_guess.sto
    nlp_point: walk_nlp_point.csv
  costs:
    - name: metabolic_energy_per_metre
      type: plant_output
      output: metabolic_rate_with_basal
      normalise: displacement
      displacement: {state: q/pelvis_tx}
    # regularisation, each w * integral of sum u^2 dt / displacement
    - name: excitation_regularisation
      type: control_effort
      controls: "e/*"
      weight: 1.0
      normalise: displacement
      displacement: {state: q/pelvis_tx}
    - name: acceleration_regularisation
      type: control_effort
      controls: "qdd/*"
      weight: 2.0e-5
      normalise: displacement
      displacement: {state: q/pelvis_tx}
  path_constraints:
    - {name: no_flight, type: bounds, variable: grf/total/y, lower: 300}
    - {name: heels_apart, type: bounds, variable: contact_gap/calcn_r/calcn_l, lower: 0.03}
    - {name: toes_apart, type: bounds, variable: contact_gap/toes_r/toes_l, lower: 0.03}
  endpoint_constraints:
    - name: symmetric_half_cycle
      type: periodic
      states: ["?/pelvis_tilt", "?/pelvis_ty", "v/pelvis_tx", "?/lumbar_extension"]
      map:  # states and excitations; not the accelerations qdd/* (see walk.yaml's header)
        - {from: "q/*_r", to: "q/*_l"}
        - {from: "q/*_l", to: "q/*_r"}
        - {from: "v/*_r", to: "v/*_l"}
        - {from: "v/*_l", to: "v/*_r"}
        - {from: "a/*_r", to: "a/*_l"}
        - {from: "a/*_l", to: "a/*_r"}
        - {from: "ft/*_r", to: "ft/*_l"}
        - {from: "ft/*_l", to: "ft/*_r"}
        - {from: "e/*_r", to: "e/*_l"}
        - {from: "e/*_l", to: "e/*_r"}
        - {from: "q/pelvis_list", to: "q/pelvis_list", sign: -1}
        - {from: "v/pelvis_list", to: "v/pelvis_list", sign: -1}
        - {from: "q/pelvis_rotation", to: "q/pelvis_rotation", sign: -1}
        - {from: "v/pelvis_rotation", to: "v/pelvis_rotation", sign: -1}
        - {from: "q/pelvis_tz", to: "q/pelvis_tz", sign: -1}
        - {from: "v/pelvis_tz", to: "v/pelvis_tz", sign: -1}
        - {from: "q/lumbar_bending", to: "q/lumbar_bending", sign: -1}
        - {from: "v/lumbar_bending", to: "v/lumbar_bending", sign: -1}
        - {from: "q/lumbar_rotation", to: "q/lumbar_rotation", sign: -1}
        - {from: "v/lumbar_rotation", to: "v/lumbar_rotation", sign: -1}
transcription:
  type: trapezoidal
  # the excitations linear between 16 nodes over the half cycle (the paper's parameterisation),
  # the implicit accelerations at every point of 100 intervals: the CVODES re-simulation follows
  # the pelvis to 1.05 cm, against 0.187 m with the excitations at every point of 50 intervals
  # (the earlier task, run e2 in configs/walk/README.md)
  intervals: 100
  controls: nodes
  control_nodes: 16
  mesh_controls: ["qdd/*"]
solver:
  type: ipopt
  hessian: limited_memory
  limited_memory_max_history: 3
  max_iterations: 3000
  tolerance: 1.0e-4
  acceptable_tolerance: 1.0e-2
  ipopt:
    # the objective is ~214 J/m: scaled by 0.01 its gradient is O(1) next to the constraints',
    # and Ipopt's dual-infeasibility tolerances become relative to the cost (an absolute 1e-4
    # on 214 J/m was never reached: dual 0.2-2 for 3000 iterations, runs c3-w100 in
    # configs/walk/README.md)
    obj_scaling_factor: "0.01"
    # the task starts from its shipped NLP point (a warm start at the barrier's end, mu 1e-11):
    # Ipopt's default 0.1 would first pull the point away from its active bounds
    mu_init: "1e-6"

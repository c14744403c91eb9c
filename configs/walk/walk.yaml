# 3-D walk at minimum metabolic energy per metre, speed predicted (issue 12; Anderson & Pandy
# 2001, J Biomech Eng 123:381), on the full-body model (configs/models/fullbody_23dof_54mus.yaml:
# 23 dof, 54 muscles with elastic tendons, 5 contact spheres under each foot).
#
# Half a gait cycle (right heel strike to left heel strike) with the symmetric map of
# engine/components/goals.hpp: every right-side state and control at tf equals its left partner
# at t0 and vice versa; pelvis tilt and height, forward speed and lumbar extension are periodic;
# pelvis list, rotation, lateral position and speed, lumbar bending and rotation change sign
# (the mirror image about the sagittal plane); pelvis forward position is free at tf (the step
# length is predicted). Final time and speed are free:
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
# NOT YET SOLVED: no run of this task has converged (configs/walk/README.md, "The 3-D walk":
# 3000 + 2000 iterations ended at max violations of 4e2 and 0.6). The shipped guess is the
# generated pipeline's stage-2 result (a fixed 1.3 m/s and 0.55 s, max violation 1.1e-2), not a
# solution of this task, and there is no NLP point: a run is a cold start.
# Guess (walk_guess.sto, dynopt's own output from the kinematic template, no measured data):
#   dynopt walk template configs/walk/walk.yaml -o configs/walk/walk_template.sto
#   dynopt run configs/walk/walk_stage1.yaml -o s1 --set solver.max_iterations=2000 \
#       --set plant.metabolic_velocity_smoothing=0 --set plant.metabolic_power_smoothing=0
#   dynopt run configs/walk/walk_stage1.yaml -o s2 --set solver.max_iterations=1000 \
#       --set 'problem.guess={file: "", result: s1, nlp_point: s1/nlp_point.csv}'
#   cp s2/solution.sto configs/walk/walk_guess.sto
# (8.7 min and 4.7 min on the 2-core machine.) The next step, tried:
#   dynopt run configs/walk/walk.yaml -o s3 --set 'problem.guess={file: "", result: s2}' \
#       --set 'solver.ipopt={bound_push: "1e-8", bound_frac: "1e-8", mu_init: "1e-4"}'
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
      map:
        - {from: "*_r", to: "*_l"}
        - {from: "*_l", to: "*_r"}
        - {from: "*/pelvis_list", to: "*/pelvis_list", sign: -1}
        - {from: "*/pelvis_rotation", to: "*/pelvis_rotation", sign: -1}
        - {from: "*/pelvis_tz", to: "*/pelvis_tz", sign: -1}
        - {from: "*/lumbar_bending", to: "*/lumbar_bending", sign: -1}
        - {from: "*/lumbar_rotation", to: "*/lumbar_rotation", sign: -1}
transcription: {type: trapezoidal, intervals: 50}
solver:
  type: ipopt
  hessian: limited_memory
  limited_memory_max_history: 3
  max_iterations: 3000
  tolerance: 1.0e-4
  acceptable_tolerance: 1.0e-2

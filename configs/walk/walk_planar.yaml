# Planar walk at minimum metabolic energy per metre, speed predicted (issue 12; Anderson & Pandy
# 2001, J Biomech Eng 123:381, on the 10-dof / 18-muscle planar model).
#
# Half a gait cycle (t0 to tf = half a stride) of configs/models/planar_10dof_18mus.yaml with
# the symmetric map of engine/components/goals.hpp: every right-side state and excitation at tf
# equals its left partner at t0 and vice versa ({from: '*_r', to: '*_l'} and back), the
# midline states (pelvis tilt and height, forward speed, lumbar) are periodic, the pelvis
# forward position is free at tf (the step length is predicted). Final time and speed are free:
#
#   J = integral of metabolic_rate_with_basal dt / (x_pelvis(tf) - x_pelvis(t0))   (J/m)
#       + small excitation and reserve regularisation (separate terms of summary.json)
#
# The planar model has no trunk muscles: lumbar extension is driven by one reserve torque,
# tau/lumbar_extension (100 N m per unit control), penalised; no other reserves, no pelvis
# residuals.
#
# Guess: the kinematic template of tasks/walk/gait_template.hpp (sinusoidal joint patterns at
# 1.3 m/s and 0.55 s per half cycle; no measured data), regenerated with
#   dynopt walk template configs/walk/walk_planar.yaml -o configs/walk/walk_planar_guess.sto
# Run and post-process (walk_metrics.json, gait_curves.csv, walk_*.svg are written after the
# run; again with dynopt walk metrics DIR):
#   dynopt run configs/walk/walk_planar.yaml -o results/walk_planar
name: walk_planar
plant:
  type: musculoskeletal
  model: ../models/planar_10dof_18mus.yaml
  reserve_coordinates: ["lumbar_extension"]
  reserve_optimal_force: 100
  reserve_bound: 1
  min_excitation: 0.01
problem:
  # half cycle: 0.3 .. 0.8 s (cadence 75 .. 200 steps/min)
  time: {initial: 0.0, final: [0.3, 0.8]}
  bounds:
    # inside the path-fitting ranges (configs/models/README.md: hip flexion -30..90 deg)
    "q/pelvis_tilt": [-0.35, 0.35]
    "q/pelvis_tx": [0.0, 2.5]
    "q/pelvis_ty": [0.75, 1.1]
    "q/hip_flexion_*": [-0.52, 1.4]
    "q/knee_angle_*": [-1.7, 0.0]
    "q/ankle_angle_*": [-0.7, 0.5]
    "q/lumbar_extension": [-0.5, 0.5]
    "v/*": [-15.0, 15.0]
    "v/pelvis_tx": [0.2, 3.0]
    "v/pelvis_ty": [-1.0, 1.0]
    "a/*": [0.01, 1.0]
    "e/*": [0.01, 1.0]
  initial: {"q/pelvis_tx": 0.0}
  guess:
    file: walk_planar_guess.sto
  costs:
    - name: metabolic_energy_per_metre
      type: plant_output
      output: metabolic_rate_with_basal
      normalise: displacement
      displacement: {state: q/pelvis_tx}
    # excitation regularisation: w * integral of sum e^2 dt / displacement (J/m-like scale)
    - name: excitation_regularisation
      type: control_effort
      controls: "e/*"
      weight: 1.0
      normalise: displacement
      displacement: {state: q/pelvis_tx}
    - name: lumbar_reserve
      type: control_effort
      controls: "tau/*"
      weight: 10.0
      normalise: displacement
      displacement: {state: q/pelvis_tx}
  endpoint_constraints:
    - name: symmetric_half_cycle
      type: periodic
      states: ["?/pelvis_tilt", "?/pelvis_ty", "v/pelvis_tx", "?/lumbar_extension"]
      controls: ["tau/lumbar_extension"]
      map:
        - {from: "*_r", to: "*_l"}
        - {from: "*_l", to: "*_r"}
transcription: {type: trapezoidal, intervals: 50}
solver:
  type: ipopt
  hessian: limited_memory
  max_iterations: 3000
  tolerance: 1.0e-4
  acceptable_tolerance: 1.0e-2

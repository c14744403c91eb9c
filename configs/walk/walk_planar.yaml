# Planar walk at minimum metabolic energy per metre, speed predicted (issue 12; Anderson & Pandy
# 2001, J Biomech Eng 123:381, on the 10-dof / 18-muscle planar model).
#
# Half a gait cycle (t0 to tf = half a stride) of configs/models/planar_10dof_18mus.yaml with
# the symmetric map of engine/components/goals.hpp: every right-side state and control at tf
# equals its left partner at t0 and vice versa ({from: '*_r', to: '*_l'} and back), the
# midline states (pelvis tilt and height, forward speed, lumbar) are periodic, the pelvis
# forward position is free at tf (the step length is predicted). Final time and speed are free:
#
#   J = integral of metabolic_rate_with_basal dt / (x_pelvis(tf) - x_pelvis(t0))   (J/m)
#       + small regularisation terms, reported separately in summary.json
#
# Formulation (each choice measured, configs/walk/README.md):
#  - implicit multibody (accelerations qdd/* as controls, inverse-dynamics residual as a path
#    constraint; Falisse et al. 2019) with a small acceleration regularisation;
#  - contact_smoothing 1 mm: the ground contacts' onset is 1 mm wide instead of the model's
#    10 um (the feet feel the ground ~2 mm before touching it: 26 N per sphere at 1 mm above);
#    with the model's onset the optimiser does not return a foot that has left the ground;
#  - Bhargava switches 0.05 m/s and 1 W/kg wide instead of 1e-3 m/s and 0.01 W/kg: at the
#    defaults the objective is near-kinked (its central differences at a 1e-6 step are 30 %
#    off) and L-BFGS stalls with a dual infeasibility of 20-60;
#  - no flight phase: total vertical ground force >= 300 N (0.41 body weight) at every mesh
#    point; walking keeps a foot on the ground, and without the bound the first stage hops;
#  - the planar model has no trunk muscles: lumbar extension is driven by one reserve torque,
#    tau/lumbar_extension (100 N m per unit control), penalised; no other reserves, no pelvis
#    residuals.
#
# Guess: this task's own converged solution with Ipopt's final point (walk_planar_guess.sto,
# walk_planar_nlp_point.csv; a warm start), made from the kinematic template (no measured data)
# by (each step's figures in configs/walk/README.md):
#   dynopt walk template configs/walk/walk_planar.yaml -o configs/walk/walk_planar_template.sto
#   dynopt run configs/walk/walk_planar_stage1.yaml -o s1 --set solver.max_iterations=2000 \
#       --set plant.metabolic_velocity_smoothing=0 --set plant.metabolic_power_smoothing=0
#   dynopt run configs/walk/walk_planar_stage1.yaml -o s2 --set solver.max_iterations=1000 \
#       --set 'problem.guess={file: "", result: s1, nlp_point: s1/nlp_point.csv}'
#   dynopt run configs/walk/walk_planar.yaml -o s3 \
#       --set 'problem.guess={file: "", result: s2}' \
#       --set 'solver.ipopt={bound_push: "1e-8", bound_frac: "1e-8", mu_init: "1e-4"}'
#   dynopt run configs/walk/walk_planar.yaml -o walk \
#       --set 'problem.guess={file: "", result: s3, nlp_point: s3/nlp_point.csv}'
# (These steps mapped the accelerations qdd/* too, 6 linearly dependent rows, and ran on the
# earlier transcription: 50 intervals with the excitations at every mesh point; add
# --set 'transcription={type: trapezoidal, intervals: 50}' to each to rerun them.) Then the
# transcription below, from that solution, and two warm restarts (449, 9 and 4 iterations):
#   dynopt run configs/walk/walk_planar.yaml -o n1 --set 'problem.guess={file: "", result: walk}'
#   dynopt run configs/walk/walk_planar.yaml -o n2 \
#       --set 'problem.guess={file: "", result: n1, nlp_point: n1/nlp_point.csv}'
#   (n3 from n2 in the same way, n4 from n3)
#   cp n4/solution.sto configs/walk/walk_planar_guess.sto
#   cp n4/nlp_point.csv configs/walk/walk_planar_nlp_point.csv
# (1.3 m/s and 0.55 s with the model's Bhargava switches, then with the wide ones, then speed
# and time free; 20 min in all on the loaded 2-core machine).
# Run and post-process (walk_metrics.json, gait_curves.csv, walk_*.svg):
#   dynopt run configs/walk/walk_planar.yaml -o results/walk_planar
name: walk_planar
plant:
  type: musculoskeletal
  model: ../models/planar_10dof_18mus.yaml
  reserve_coordinates: ["lumbar_extension"]
  reserve_optimal_force: 100
  reserve_bound: 1
  min_excitation: 0.01
  implicit_multibody: true
  contact_smoothing: 1.0e-3
  metabolic_velocity_smoothing: 0.05
  metabolic_power_smoothing: 1.0
problem:
  # half cycle: 0.3 .. 0.8 s (cadence 75 .. 200 steps/min)
  time: {initial: 0.0, final: [0.3, 0.8], final_guess: 0.55}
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
    nlp_point: walk_planar_nlp_point.csv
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
    - name: lumbar_reserve
      type: control_effort
      controls: "tau/*"
      weight: 10.0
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
  endpoint_constraints:
    - name: symmetric_half_cycle
      type: periodic
      states: ["?/pelvis_tilt", "?/pelvis_ty", "v/pelvis_tx", "?/lumbar_extension"]
      controls: ["tau/lumbar_extension"]
      map:  # states and excitations, not the accelerations qdd/* (walk.yaml's header says why)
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
transcription:
  type: trapezoidal
  # the excitations (and the lumbar reserve) linear between 16 nodes over the half cycle, the
  # implicit accelerations at every mesh point (as the jump, configs/jump): the CVODES
  # re-simulation of the solution follows the pelvis to 1.1 mm, against 0.20 m with the
  # excitations at every point of 50 intervals (the optimiser chattered them)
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

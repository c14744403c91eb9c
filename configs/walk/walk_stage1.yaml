# First stage of the 3-D walk (walk.yaml; configs/walk/README.md gives the pipeline): the task at
# a prescribed mean speed of 1.3 m/s (walk_speed.yaml) and a fixed half cycle of 0.55 s, from the
# kinematic template walk_template.sto (dynopt walk template configs/walk/walk.yaml
# -o configs/walk/walk_template.sto), with a 5x larger acceleration regularisation.
# It inherits walk.yaml's residual scale and objective scaling (added after the shipped pipeline
# ran: add --set plant.implicit_residual_scale=1 --set 'solver.ipopt={obj_scaling_factor: "1"}'
# to rerun it as it ran) but starts the barrier at Ipopt's default (a cold start).
include: walk_speed.yaml
name: walk_stage1
problem:
  time: {initial: 0.0, final: 0.55}
  guess: {file: walk_template.sto, nlp_point: ""}
  costs:
    - name: metabolic_energy_per_metre
      type: plant_output
      output: metabolic_rate_with_basal
      normalise: displacement
      displacement: {state: q/pelvis_tx}
    - name: excitation_regularisation
      type: control_effort
      controls: "e/*"
      weight: 1.0
      normalise: displacement
      displacement: {state: q/pelvis_tx}
    - name: acceleration_regularisation
      type: control_effort
      controls: "qdd/*"
      weight: 1.0e-4
      normalise: displacement
      displacement: {state: q/pelvis_tx}
solver:
  ipopt:
    mu_init: "0.1"  # a cold start: Ipopt's default (walk.yaml's 1e-6 is for its warm start)

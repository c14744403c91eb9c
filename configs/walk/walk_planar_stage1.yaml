# First stage of the planar walk (configs/walk/walk_planar.yaml, whose header gives the whole
# pipeline): the task at a prescribed mean speed of 1.3 m/s (walk_planar_speed.yaml: average_rate
# of the pelvis forward position) and a fixed half cycle of 0.55 s (with a free one, this stage
# finds a bounding gait at the 0.8 s bound: stride 2.08 m, stance 28 %), from the kinematic template
# walk_planar_template.sto (dynopt walk template configs/walk/walk_planar.yaml
# -o configs/walk/walk_planar_template.sto). Its solution starts walk_planar.yaml (a cold
# start from the result: the final time is a variable there); walk_planar.yaml's header gives
# the steps that made the shipped solution.
include: walk_planar_speed.yaml
name: walk_planar_stage1
problem:
  time: {initial: 0.0, final: 0.55}
  guess: {file: walk_planar_template.sto, nlp_point: ""}
  costs:  # as walk_planar.yaml, with a 5x larger acceleration regularisation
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
    - name: lumbar_reserve
      type: control_effort
      controls: "tau/*"
      weight: 10.0
      normalise: displacement
      displacement: {state: q/pelvis_tx}
    - name: acceleration_regularisation
      type: control_effort
      controls: "qdd/*"
      weight: 1.0e-4
      normalise: displacement
      displacement: {state: q/pelvis_tx}

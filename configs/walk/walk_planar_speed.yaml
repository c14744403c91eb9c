# The planar walk (walk_planar.yaml) at a prescribed mean speed: average_rate of the pelvis
# forward position, (x(tf) - x(t0)) / (tf - t0) = value (m/s), the half-cycle time still free.
# The speed sweep (speed_sweep_planar.yaml) sets problem.endpoint_constraints[1].value; the
# first stage of the walk (walk_planar_stage1.yaml) is this task from the kinematic template.
include: walk_planar.yaml
name: walk_planar_speed
problem:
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
    - {name: mean_speed, type: average_rate, variable: q/pelvis_tx, value: 1.3}

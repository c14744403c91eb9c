# The 3-D walk (walk.yaml) at a prescribed mean speed: average_rate of the pelvis forward
# position, (x(tf) - x(t0)) / (tf - t0) = value (m/s), the half-cycle time still free.
include: walk.yaml
name: walk_speed
problem:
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
    - {name: mean_speed, type: average_rate, variable: q/pelvis_tx, value: 1.3}

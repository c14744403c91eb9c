# The 3-D walk (walk.yaml) at a prescribed mean speed: average_rate of the pelvis forward
# position, (x(tf) - x(t0)) / (tf - t0) = value (m/s), the half-cycle time still free.
include: walk.yaml
name: walk_speed
problem:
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
    - {name: mean_speed, type: average_rate, variable: q/pelvis_tx, value: 1.3}

name: test
gravity: [0, -9.80665, 0]
bodies:
  - name: pelvis
    mass: 10
    joint:
      name: free
      parent: ground
      coordinates:
        - {name: ty, range: [-1, 2], default: 0.9}
      axes:
        - {motion: translation, axis: [0, 1, 0], coordinate: ty}
  - name: thigh
    mass: 5
    joint:
      name: hip
      parent: pelvis
      coordinates:
        - {name: hip_flexion, range: [-1, 2], default: 0}
      axes:
        - {motion: rotation, axis: [0, 0, 1], coordinate: hip_flexion}

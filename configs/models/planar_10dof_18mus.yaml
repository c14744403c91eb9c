# dynopt model file: gait10dof18musc.osim
# Credit: A planar reduced gait model with 10 degrees of freedom and 18 muscles by Ajay Seth.
#   Closely based on Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M., Thelen
#   D.G., Anderson F.C., Seth A. Notes: 3D, 23 DOF gait model created by D.G. Thelen, Univ. of
#   Wisconsin-Madison, and Ajay Seth, Frank C. Anderson, and Scott L. Delp, Stanford University.
#   Lower extremity joint defintions based on Delp et al. (1990). Low back joint and anthropometry
#   based on Anderson and Pandy (1999, 2001). Planar knee model of Yamaguchi and Zajac (1989). Seth
#   replaced tibia translation constraints with a CustomJoint for the knee and removed the patella
#   to eliminate all kinematic constraints; insertions of the quadrucepts are handled with moving
#   points in the tibia frame as defined by Delp 1990. Number of muscles was reduced by Anderson to
#   improve simulation speed for demonstrations and is not intended to be used in research.
#   License: Creative Commons (CCBY 3.0). You are free to distribute, remix, tweak, and build upon
#   this work, even commercially, as long as you credit us for the original creation.
#   http://creativecommons.org/licenses/by/3.0/ More Information:
#   http://simtk-confluence.stanford.edu:8080/display/OpenSim/Gait+2392+and+2354+Models
# Note: Converted from the OpenSim model gait10dof18musc.osim (opensim-org/opensim-models, CC BY
#   3.0) with: dynopt import-osim gait10dof18musc.osim -o planar_10dof_18mus.yaml --contacts-from
#   DynamicJumperModel.osim --fit-range-deg hip_flexion_?=-30,90 --passive-moments anderson1999
# Note: Changes from the original: dynopt YAML format; CustomJoint axes as
#   translations-then-rotations primitives; SimmSpline functions as natural cubic splines through
#   the same knots; slow-twitch fractions and specific tension added; polynomial path surrogates
#   fitted; Thelen/Millard curve shapes not kept (dynopt uses De Groote 2016 curves).
# Note: Contact spheres and Hunt-Crossley parameters from DynamicJumperModel.osim (converted to
#   exponent 1.5, see osim_import.hpp).
# Note: Passive joint moments (coordinate_limits, two entries per coordinate: upper and lower
#   exponential limit springs): Anderson F.C. (1999) A dynamic optimization solution for a complete
#   cycle of normal gait, PhD thesis, University of Texas at Austin, table G.2 and eq. 4.4, M = k1
#   exp(k2 (q - th2)) + k3 exp(k4 (q - th1)), as tabulated in OpenSim conventions by Falisse A. et
#   al. (2019) J R Soc Interface 16:20190402, with their damping 0.1 N m s/rad; metatarsophalangeal
#   joints also a linear spring of 25 N m/rad about 0 with 2 N m s/rad damping (Falisse A.,
#   Afschrift M., De Groote F. (2022) PLoS ONE 17:e0256311). Coordinates: hip_flexion_r,
#   knee_angle_r, ankle_angle_r, hip_flexion_l, knee_angle_l, ankle_angle_l, lumbar_extension.
# Note: Slow-twitch fibre fractions (dimensionless): hamstrings 0.4867 (estimate: mean of semimem
#   0.4925, semiten 0.425, bifemlh 0.5425 (Uchida et al. 2016)); bifemsh 0.529 (Johnson et al. 1973
#   via Uchida et al. 2016); glut_max 0.55 (Johnson et al. 1973 via Uchida et al. 2016); iliopsoas
#   0.5 (estimate: no fibre-type data, 0.5); rect_fem 0.3865 (Johnson et al. 1973 via Uchida et al.
#   2016); vasti 0.5003 (estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 (Uchida et
#   al. 2016)); gastroc 0.5365 (estimate: mean of med_gas 0.566, lat_gas 0.507 (Uchida et al.
#   2016)); soleus 0.803 (Johnson et al. 1973 via Uchida et al. 2016); tib_ant 0.7375 (estimate:
#   mean of tib_ant 0.70, ext_dig, ext_hal, per_tert 0.75 (Uchida et al. 2016) for the lumped
#   dorsiflexors). Johnson M.A., Polgar J., Weightman D., Appleton D. (1973) J Neurol Sci
#   18:111-129; Uchida T.K., Hicks J.L., Dembia C.L., Delp S.L. (2016) PLoS ONE 11:e0150378.
#   Specific tension 0.25 MPa for all muscles (Umberger et al. 2003).
# Units: SI (m, kg, s, rad, N, Pa). Format and field units: configs/models/README.md
# path_surrogates is a cache of fitted length polynomials, refitted on load when the
# geometry or path_fitting no longer matches its geometry_hash.
name: "gait10dof18musc.osim"
credit: "A planar reduced gait model with 10 degrees of freedom and 18 muscles by Ajay Seth. Closely based on Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M., Thelen D.G., Anderson F.C., Seth A. Notes: 3D, 23 DOF gait model created by D.G. Thelen, Univ. of Wisconsin-Madison, and Ajay Seth, Frank C. Anderson, and Scott L. Delp, Stanford University. Lower extremity joint defintions based on Delp et al. (1990). Low back joint and anthropometry based on Anderson and Pandy (1999, 2001). Planar knee model of Yamaguchi and Zajac (1989). Seth replaced tibia translation constraints with a CustomJoint for the knee and removed the patella to eliminate all kinematic constraints; insertions of the quadrucepts are handled with moving points in the tibia frame as defined by Delp 1990. Number of muscles was reduced by Anderson to improve simulation speed for demonstrations and is not intended to be used in research. License: Creative Commons (CCBY 3.0). You are free to distribute, remix, tweak, and build upon this work, even commercially, as long as you credit us for the original creation. http://creativecommons.org/licenses/by/3.0/ More Information: http://simtk-confluence.stanford.edu:8080/display/OpenSim/Gait+2392+and+2354+Models"
notes: ["Converted from the OpenSim model gait10dof18musc.osim (opensim-org/opensim-models, CC BY 3.0) with: dynopt import-osim gait10dof18musc.osim -o planar_10dof_18mus.yaml --contacts-from DynamicJumperModel.osim --fit-range-deg hip_flexion_?=-30,90 --passive-moments anderson1999", "Changes from the original: dynopt YAML format; CustomJoint axes as translations-then-rotations primitives; SimmSpline functions as natural cubic splines through the same knots; slow-twitch fractions and specific tension added; polynomial path surrogates fitted; Thelen/Millard curve shapes not kept (dynopt uses De Groote 2016 curves).", "Contact spheres and Hunt-Crossley parameters from DynamicJumperModel.osim (converted to exponent 1.5, see osim_import.hpp).", "Passive joint moments (coordinate_limits, two entries per coordinate: upper and lower exponential limit springs): Anderson F.C. (1999) A dynamic optimization solution for a complete cycle of normal gait, PhD thesis, University of Texas at Austin, table G.2 and eq. 4.4, M = k1 exp(k2 (q - th2)) + k3 exp(k4 (q - th1)), as tabulated in OpenSim conventions by Falisse A. et al. (2019) J R Soc Interface 16:20190402, with their damping 0.1 N m s/rad; metatarsophalangeal joints also a linear spring of 25 N m/rad about 0 with 2 N m s/rad damping (Falisse A., Afschrift M., De Groote F. (2022) PLoS ONE 17:e0256311). Coordinates: hip_flexion_r, knee_angle_r, ankle_angle_r, hip_flexion_l, knee_angle_l, ankle_angle_l, lumbar_extension.", "Slow-twitch fibre fractions (dimensionless): hamstrings 0.4867 (estimate: mean of semimem 0.4925, semiten 0.425, bifemlh 0.5425 (Uchida et al. 2016)); bifemsh 0.529 (Johnson et al. 1973 via Uchida et al. 2016); glut_max 0.55 (Johnson et al. 1973 via Uchida et al. 2016); iliopsoas 0.5 (estimate: no fibre-type data, 0.5); rect_fem 0.3865 (Johnson et al. 1973 via Uchida et al. 2016); vasti 0.5003 (estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 (Uchida et al. 2016)); gastroc 0.5365 (estimate: mean of med_gas 0.566, lat_gas 0.507 (Uchida et al. 2016)); soleus 0.803 (Johnson et al. 1973 via Uchida et al. 2016); tib_ant 0.7375 (estimate: mean of tib_ant 0.70, ext_dig, ext_hal, per_tert 0.75 (Uchida et al. 2016) for the lumped dorsiflexors). Johnson M.A., Polgar J., Weightman D., Appleton D. (1973) J Neurol Sci 18:111-129; Uchida T.K., Hicks J.L., Dembia C.L., Delp S.L. (2016) PLoS ONE 11:e0150378. Specific tension 0.25 MPa for all muscles (Umberger et al. 2003)."]
gravity: [0, -9.80665, 0]
bodies:
  - name: "pelvis"
    mass: 11.777
    com: [-0.0707, 0, 0]
    inertia: [0.1028, 0.0871, 0.0579]
    joint:
      name: "ground_pelvis"
      type: custom
      parent: "ground"
      parent_frame:
        translation: [0, 0, 0]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "pelvis_tilt"
          range: [-1.57079633, 1.57079633]
          default: 0
        - name: "pelvis_tx"
          range: [-5, 5]
          default: 0
        - name: "pelvis_ty"
          range: [-1, 2]
          default: 0.95
      axes:
        - motion: translation
          axis: [1, 0, 0]
          coordinate: "pelvis_tx"
        - motion: translation
          axis: [0, 1, 0]
          coordinate: "pelvis_ty"
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "pelvis_tilt"
  - name: "femur_r"
    mass: 9.3014
    com: [0, -0.17, 0]
    inertia: [0.1339, 0.0351, 0.1412]
    joint:
      name: "hip_r"
      type: hinge
      parent: "pelvis"
      parent_frame:
        translation: [-0.0707, -0.0661, 0.0835]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "hip_flexion_r"
          range: [-2.0943951, 2.0943951]
          default: 0
      axes:
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "hip_flexion_r"
  - name: "tibia_r"
    mass: 3.7075
    com: [0, -0.1867, 0]
    inertia: [0.0504, 0.0051, 0.0511]
    joint:
      name: "knee_r"
      type: custom
      parent: "femur_r"
      parent_frame:
        translation: [0, 0, 0]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "knee_angle_r"
          range: [-2.0943951, 0.17453293]
          default: 0
      axes:
        - motion: translation
          axis: [1, 0, 0]
          coordinate: "knee_angle_r"
          function:
            type: spline
            x: [-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944]
            y: [-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525]
        - motion: translation
          axis: [0, 1, 0]
          coordinate: "knee_angle_r"
          function:
            type: spline
            x: [-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944]
            y: [-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396]
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "knee_angle_r"
  - name: "talus_r"
    mass: 0.1
    com: [0, 0, 0]
    inertia: [0.001, 0.001, 0.001]
    joint:
      name: "ankle_r"
      type: hinge
      parent: "tibia_r"
      parent_frame:
        translation: [0, -0.43, 0]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "ankle_angle_r"
          range: [-1.57079633, 1.57079633]
          default: 0
      axes:
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "ankle_angle_r"
  - name: "calcn_r"
    mass: 1.25
    com: [0.1, 0.03, 0]
    inertia: [0.0014, 0.0039, 0.0041]
    joint:
      name: "subtalar_r"
      type: weld
      parent: "talus_r"
      parent_frame:
        translation: [-0.04877, -0.04195, 0.00792]
      child_frame:
        translation: [0, 0, 0]
      coordinates: []
      axes: []
  - name: "toes_r"
    mass: 0.2166
    com: [0.0346, 0.006, -0.0175]
    inertia: [1e-04, 2e-04, 1e-04]
    joint:
      name: "mtp_r"
      type: weld
      parent: "calcn_r"
      parent_frame:
        translation: [0.1788, -0.002, 0.00108]
      child_frame:
        translation: [0, 0, 0]
      coordinates: []
      axes: []
  - name: "femur_l"
    mass: 9.3014
    com: [0, -0.17, 0]
    inertia: [0.1339, 0.0351, 0.1412]
    joint:
      name: "hip_l"
      type: hinge
      parent: "pelvis"
      parent_frame:
        translation: [-0.0707, -0.0661, -0.0835]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "hip_flexion_l"
          range: [-2.0943951, 2.0943951]
          default: 0
      axes:
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "hip_flexion_l"
  - name: "tibia_l"
    mass: 3.7075
    com: [0, -0.1867, 0]
    inertia: [0.0504, 0.0051, 0.0511]
    joint:
      name: "knee_l"
      type: custom
      parent: "femur_l"
      parent_frame:
        translation: [0, 0, 0]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "knee_angle_l"
          range: [-2.0943951, 0.17453293]
          default: 0
      axes:
        - motion: translation
          axis: [1, 0, 0]
          coordinate: "knee_angle_l"
          function:
            type: spline
            x: [-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944]
            y: [-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525]
        - motion: translation
          axis: [0, 1, 0]
          coordinate: "knee_angle_l"
          function:
            type: spline
            x: [-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944]
            y: [-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396]
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "knee_angle_l"
  - name: "talus_l"
    mass: 0.1
    com: [0, 0, 0]
    inertia: [0.001, 0.001, 0.001]
    joint:
      name: "ankle_l"
      type: hinge
      parent: "tibia_l"
      parent_frame:
        translation: [0, -0.43, 0]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "ankle_angle_l"
          range: [-1.57079633, 1.57079633]
          default: 0
      axes:
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "ankle_angle_l"
  - name: "calcn_l"
    mass: 1.25
    com: [0.1, 0.03, 0]
    inertia: [0.0014, 0.0039, 0.0041]
    joint:
      name: "subtalar_l"
      type: weld
      parent: "talus_l"
      parent_frame:
        translation: [-0.04877, -0.04195, -0.00792]
      child_frame:
        translation: [0, 0, 0]
      coordinates: []
      axes: []
  - name: "toes_l"
    mass: 0.2166
    com: [0.0346, 0.006, 0.0175]
    inertia: [1e-04, 2e-04, 1e-04]
    joint:
      name: "mtp_l"
      type: weld
      parent: "calcn_l"
      parent_frame:
        translation: [0.1788, -0.002, -0.00108]
      child_frame:
        translation: [0, 0, 0]
      coordinates: []
      axes: []
  - name: "torso"
    mass: 34.2366
    com: [-0.03, 0.32, 0]
    inertia: [1.4745, 0.7555, 1.4314]
    joint:
      name: "back"
      type: hinge
      parent: "pelvis"
      parent_frame:
        translation: [-0.1007, 0.0815, 0]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "lumbar_extension"
          range: [-1.57079633, 1.57079633]
          default: 0
      axes:
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "lumbar_extension"
muscle_defaults:
  max_contraction_velocity: 10
  tendon_strain_at_max_force: 0.049
  shift_tendon_curve: true
  fiber_damping: 0.01
  activation_time_constant: 0.01
  deactivation_time_constant: 0.04
  activation_smoothing: 10
  specific_tension: 250000
muscles:
  - name: "hamstrings_r"
    max_isometric_force: 2700
    optimal_fiber_length: 0.109
    tendon_slack_length: 0.326
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.4867
    path:
      - body: "pelvis"
        location: [-0.12596, -0.10257, 0.06944]
      - body: "tibia_r"
        location: [-0.0301, -0.036, 0.02943]
      - body: "tibia_r"
        location: [-0.0234, -0.0563, 0.0343]
  - name: "bifemsh_r"
    max_isometric_force: 804
    optimal_fiber_length: 0.173
    tendon_slack_length: 0.089
    pennation_at_optimal: 0.40142573
    slow_twitch_fraction: 0.529
    path:
      - body: "femur_r"
        location: [0.005, -0.2111, 0.0234]
      - body: "tibia_r"
        location: [-0.0301, -0.036, 0.02943]
      - body: "tibia_r"
        location: [-0.0234, -0.0563, 0.0343]
  - name: "glut_max_r"
    max_isometric_force: 1944
    optimal_fiber_length: 0.147
    tendon_slack_length: 0.127
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.1349, 0.0176, 0.0563]
      - body: "pelvis"
        location: [-0.1376, -0.052, 0.0914]
      - body: "femur_r"
        location: [-0.0426, -0.053, 0.0293]
      - body: "femur_r"
        location: [-0.0156, -0.1016, 0.0419]
  - name: "iliopsoas_r"
    max_isometric_force: 2342
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.16
    pennation_at_optimal: 0.13962634
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0647, 0.0887, 0.0289]
      - body: "pelvis"
        location: [-0.0238, -0.057, 0.0759]
      - body: "pelvis"
        location: [-0.0288, -0.0805, 0.0816]
        conditional:
          coordinate: "hip_flexion_r"
          range: [-1.5708, 0.785398]
      - body: "femur_r"
        location: [0.0016, -0.0507, 0.0038]
      - body: "femur_r"
        location: [-0.0188, -0.0597, 0.0104]
  - name: "rect_fem_r"
    max_isometric_force: 1169
    optimal_fiber_length: 0.114
    tendon_slack_length: 0.31
    pennation_at_optimal: 0.08726646
    slow_twitch_fraction: 0.3865
    path:
      - body: "pelvis"
        location: [-0.0295, -0.0311, 0.0968]
      - body: "femur_r"
        location: [0.0334, -0.403, 0.0019]
        conditional:
          coordinate: "knee_angle_r"
          range: [-2.61799, -1.45997]
      - body: "tibia_r"
        location: [0, 0, 0.0014]
        moving:
          coordinate: "knee_angle_r"
          x:
            x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944]
            y: [0.0155805, 0.0179938, 0.0275081, 0.0296564, 0.0307615, 0.0365695, 0.0422074, 0.0450902, 0.048391, 0.0534299, 0.0617576, 0.0617669, 0.0617762, 0.0633083, 0.066994, 0.0733035, 0.0573481]
          y:
            x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944]
            y: [0.0234116, 0.0237613, 0.0251141, 0.0252795, 0.0253146, 0.0249184, 0.0242373, 0.0238447, 0.0234197, 0.0227644, 0.020984, 0.0209814, 0.0209788, 0.0205225, 0.0191754, 0.0159554, -0.0673774]
  - name: "vasti_r"
    max_isometric_force: 5000
    optimal_fiber_length: 0.087
    tendon_slack_length: 0.136
    pennation_at_optimal: 0.05235988
    slow_twitch_fraction: 0.5003
    path:
      - body: "femur_r"
        location: [0.029, -0.1924, 0.031]
      - body: "femur_r"
        location: [0.0335, -0.2084, 0.0285]
      - body: "femur_r"
        location: [0.0343, -0.403, 0.0055]
        conditional:
          coordinate: "knee_angle_r"
          range: [-2.61799, -1.42]
      - body: "tibia_r"
        location: [0, 0, 0.0018]
        moving:
          coordinate: "knee_angle_r"
          x:
            x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944]
            y: [0.0082733, 0.0106866, 0.0202042, 0.022353, 0.0234583, 0.0292715, 0.0349465, 0.037871, 0.0412569, 0.0465287, 0.0554632, 0.0554735, 0.0554837, 0.0571717, 0.061272, 0.0684368, 0.0648818]
          y:
            x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944]
            y: [0.025599, 0.0259487, 0.0273124, 0.0274796, 0.0275151, 0.0271363, 0.0265737, 0.0263073, 0.0261187, 0.0260129, 0.0252923, 0.0252911, 0.0252898, 0.0250526, 0.0242191, 0.0218288, -0.0685706]
  - name: "gastroc_r"
    max_isometric_force: 2500
    optimal_fiber_length: 0.06
    tendon_slack_length: 0.39
    pennation_at_optimal: 0.29670597
    slow_twitch_fraction: 0.5365
    path:
      - body: "femur_r"
        location: [-0.019, -0.3929, -0.0235]
      - body: "femur_r"
        location: [-0.03, -0.4022, -0.0258]
        conditional:
          coordinate: "knee_angle_r"
          range: [-0.785398, 0.174533]
      - body: "calcn_r"
        location: [0, 0.031, -0.0053]
  - name: "soleus_r"
    max_isometric_force: 5137
    optimal_fiber_length: 0.05
    tendon_slack_length: 0.25
    pennation_at_optimal: 0.43633231
    slow_twitch_fraction: 0.803
    path:
      - body: "tibia_r"
        location: [-0.0024, -0.1533, 0.0071]
      - body: "calcn_r"
        location: [0, 0.031, -0.0053]
  - name: "tib_ant_r"
    max_isometric_force: 3000
    optimal_fiber_length: 0.098
    tendon_slack_length: 0.223
    pennation_at_optimal: 0.08726646
    slow_twitch_fraction: 0.7375
    path:
      - body: "tibia_r"
        location: [0.0179, -0.1624, 0.0115]
      - body: "tibia_r"
        location: [0.0329, -0.3951, -0.0177]
      - body: "calcn_r"
        location: [0.1166, 0.0178, -0.0305]
  - name: "hamstrings_l"
    max_isometric_force: 2700
    optimal_fiber_length: 0.109
    tendon_slack_length: 0.326
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.4867
    path:
      - body: "pelvis"
        location: [-0.12596, -0.10257, -0.06944]
      - body: "tibia_l"
        location: [-0.0301, -0.036, -0.02943]
      - body: "tibia_l"
        location: [-0.0234, -0.0563, -0.0343]
  - name: "bifemsh_l"
    max_isometric_force: 804
    optimal_fiber_length: 0.173
    tendon_slack_length: 0.089
    pennation_at_optimal: 0.40142573
    slow_twitch_fraction: 0.529
    path:
      - body: "femur_l"
        location: [0.005, -0.2111, -0.0234]
      - body: "tibia_l"
        location: [-0.0301, -0.036, -0.02943]
      - body: "tibia_l"
        location: [-0.0234, -0.0563, -0.0343]
  - name: "glut_max_l"
    max_isometric_force: 1944
    optimal_fiber_length: 0.147
    tendon_slack_length: 0.127
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.1349, 0.0176, -0.0563]
      - body: "pelvis"
        location: [-0.1376, -0.052, -0.0914]
      - body: "femur_l"
        location: [-0.0426, -0.053, -0.0293]
      - body: "femur_l"
        location: [-0.0156, -0.1016, -0.0419]
  - name: "iliopsoas_l"
    max_isometric_force: 2342
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.16
    pennation_at_optimal: 0.13962634
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0647, 0.0887, -0.0289]
      - body: "pelvis"
        location: [-0.0238, -0.057, -0.0759]
      - body: "pelvis"
        location: [-0.0288, -0.0805, -0.0816]
        conditional:
          coordinate: "hip_flexion_l"
          range: [-1.5708, 0.785398]
      - body: "femur_l"
        location: [0.0016, -0.0507, -0.0038]
      - body: "femur_l"
        location: [-0.0188, -0.0597, -0.0104]
  - name: "rect_fem_l"
    max_isometric_force: 1169
    optimal_fiber_length: 0.114
    tendon_slack_length: 0.31
    pennation_at_optimal: 0.08726646
    slow_twitch_fraction: 0.3865
    path:
      - body: "pelvis"
        location: [-0.0295, -0.0311, -0.0968]
      - body: "femur_l"
        location: [0.0334, -0.403, -0.0019]
        conditional:
          coordinate: "knee_angle_l"
          range: [-2.61799, -1.45997]
      - body: "tibia_l"
        location: [0, 0, -0.0014]
        moving:
          coordinate: "knee_angle_l"
          x:
            x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944]
            y: [0.0155805, 0.0179938, 0.0275081, 0.0296564, 0.0307615, 0.0365695, 0.0422074, 0.0450902, 0.048391, 0.0534299, 0.0617576, 0.0617669, 0.0617762, 0.0633083, 0.066994, 0.0733035, 0.0573481]
          y:
            x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944]
            y: [0.0234116, 0.0237613, 0.0251141, 0.0252795, 0.0253146, 0.0249184, 0.0242373, 0.0238447, 0.0234197, 0.0227644, 0.020984, 0.0209814, 0.0209788, 0.0205225, 0.0191754, 0.0159554, -0.0673774]
  - name: "vasti_l"
    max_isometric_force: 5000
    optimal_fiber_length: 0.087
    tendon_slack_length: 0.136
    pennation_at_optimal: 0.05235988
    slow_twitch_fraction: 0.5003
    path:
      - body: "femur_l"
        location: [0.029, -0.1924, -0.031]
      - body: "femur_l"
        location: [0.0335, -0.2084, -0.0285]
      - body: "femur_l"
        location: [0.0343, -0.403, -0.0055]
        conditional:
          coordinate: "knee_angle_l"
          range: [-2.61799, -1.42]
      - body: "tibia_l"
        location: [0, 0, -0.0018]
        moving:
          coordinate: "knee_angle_l"
          x:
            x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944]
            y: [0.0082733, 0.0106866, 0.0202042, 0.022353, 0.0234583, 0.0292715, 0.0349465, 0.037871, 0.0412569, 0.0465287, 0.0554632, 0.0554735, 0.0554837, 0.0571717, 0.061272, 0.0684368, 0.0648818]
          y:
            x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944]
            y: [0.025599, 0.0259487, 0.0273124, 0.0274796, 0.0275151, 0.0271363, 0.0265737, 0.0263073, 0.0261187, 0.0260129, 0.0252923, 0.0252911, 0.0252898, 0.0250526, 0.0242191, 0.0218288, -0.0685706]
  - name: "gastroc_l"
    max_isometric_force: 2500
    optimal_fiber_length: 0.06
    tendon_slack_length: 0.39
    pennation_at_optimal: 0.29670597
    slow_twitch_fraction: 0.5365
    path:
      - body: "femur_l"
        location: [-0.019, -0.3929, 0.0235]
      - body: "femur_l"
        location: [-0.03, -0.4022, 0.0258]
        conditional:
          coordinate: "knee_angle_l"
          range: [-0.785398, 0.174533]
      - body: "calcn_l"
        location: [0, 0.031, 0.0053]
  - name: "soleus_l"
    max_isometric_force: 5137
    optimal_fiber_length: 0.05
    tendon_slack_length: 0.25
    pennation_at_optimal: 0.43633231
    slow_twitch_fraction: 0.803
    path:
      - body: "tibia_l"
        location: [-0.0024, -0.1533, -0.0071]
      - body: "calcn_l"
        location: [0, 0.031, 0.0053]
  - name: "tib_ant_l"
    max_isometric_force: 3000
    optimal_fiber_length: 0.098
    tendon_slack_length: 0.223
    pennation_at_optimal: 0.08726646
    slow_twitch_fraction: 0.7375
    path:
      - body: "tibia_l"
        location: [0.0179, -0.1624, -0.0115]
      - body: "tibia_l"
        location: [0.0329, -0.3951, 0.0177]
      - body: "calcn_l"
        location: [0.1166, 0.0178, 0.0305]
contact_defaults:
  stiffness: 4714045.207910317
  exponent: 1.5
  dissipation: 0.75
  penetration_smoothing: 1e-05
  damping_smoothing: 0.01
  static_friction: 0.9
  dynamic_friction: 0.9
  viscous_friction: 0.6
  transition_velocity: 0.1
  slip_regularisation: 1e-06
  radius: 0.01
  ground_height: 0
contacts:
  - name: "r_heel_lat"
    body: "calcn_r"
    location: [0, 0, 0.025]
  - name: "r_heel_med"
    body: "calcn_r"
    location: [0, 0, -0.035]
  - name: "r_toe_lat"
    body: "calcn_r"
    location: [0.1425, 0, 0.041]
  - name: "r_toe_med"
    body: "calcn_r"
    location: [0.185, 0, -0.0275]
  - name: "r_toe"
    body: "toes_r"
    location: [0.071, 0.002, 0.014]
  - name: "l_heel_lat"
    body: "calcn_l"
    location: [0, 0, -0.025]
  - name: "l_heel_med"
    body: "calcn_l"
    location: [0, 0, 0.035]
  - name: "l_toe_lat"
    body: "calcn_l"
    location: [0.1425, 0, -0.041]
  - name: "l_toe_med"
    body: "calcn_l"
    location: [0.185, 0, 0.0275]
  - name: "l_toe"
    body: "toes_l"
    location: [0.071, 0.002, -0.014]
coordinate_limits:
  - coordinate: "hip_flexion_r"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 1.81
    limit_stiffness: 2.44
    limit_scale: 0.19801980198019803
  - coordinate: "hip_flexion_r"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.6981
    limit_upper: 1000
    limit_stiffness: 1.51
    limit_scale: 0.04570383912248629
  - coordinate: "knee_angle_r"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.13
    limit_stiffness: 6.09
    limit_scale: 0.029463759575721865
  - coordinate: "knee_angle_r"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -2.4
    limit_upper: 1000
    limit_stiffness: 11.03
    limit_scale: 0.088261253309797
  - coordinate: "ankle_angle_r"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.52
    limit_stiffness: 2.03
    limit_scale: 0.026239832065074783
  - coordinate: "ankle_angle_r"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.74
    limit_upper: 1000
    limit_stiffness: 0.18
    limit_scale: 0.08250825082508251
  - coordinate: "hip_flexion_l"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 1.81
    limit_stiffness: 2.44
    limit_scale: 0.19801980198019803
  - coordinate: "hip_flexion_l"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.6981
    limit_upper: 1000
    limit_stiffness: 1.51
    limit_scale: 0.04570383912248629
  - coordinate: "knee_angle_l"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.13
    limit_stiffness: 6.09
    limit_scale: 0.029463759575721865
  - coordinate: "knee_angle_l"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -2.4
    limit_upper: 1000
    limit_stiffness: 11.03
    limit_scale: 0.088261253309797
  - coordinate: "ankle_angle_l"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.52
    limit_stiffness: 2.03
    limit_scale: 0.026239832065074783
  - coordinate: "ankle_angle_l"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.74
    limit_upper: 1000
    limit_stiffness: 0.18
    limit_scale: 0.08250825082508251
  - coordinate: "lumbar_extension"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.17
    limit_stiffness: 0.35
    limit_scale: 0.032552083333333336
  - coordinate: "lumbar_extension"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.5235987755982988
    limit_upper: 1000
    limit_stiffness: 0.25
    limit_scale: 0.049115913555992145
metabolics:
  model: "bhargava2004"
  basal_rate: 1.2
  muscle_density: 1059.7
path_fitting:
  tolerance: 0.001
  target_fraction: 0.5
  max_degree: 0
  samples_per_term: 3
  min_fit_samples: 300
  validation_samples: 1500
  test_samples: 3000
  switch_blend_width: 0.35
  ranges:
    hip_flexion_r: [-0.5235987755982988, 1.5707963267948966]
    hip_flexion_l: [-0.5235987755982988, 1.5707963267948966]
path_surrogates:
  - muscle: "hamstrings_r"
    coordinates: ["hip_flexion_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.9599310849999999]
    half_width: [1.0471975511965976, 1.1344640149999998]
    degree: 3
    coefficients: [0.4257815466765675, 0.05982141863962909, 0.03032255958921572, 0.0003490164554923342, 2.6028436572834526e-05, 0.003873359828949517, -0.002974922712111466, 0.00031165697946574364, 5.926976244286316e-05, -0.0021379282158625504]
    geometry_hash: "78c11a04d2014d36"
    max_error: 0.000514140050401124
    rms_error: 0.00021861976899119183
    switch_max_error: 0
    test_samples: 3004
  - muscle: "bifemsh_r"
    coordinates: ["knee_angle_r"]
    center: [-0.9599310849999999]
    half_width: [1.1344640149999998]
    degree: 3
    coefficients: [0.21866729378878022, 0.0314149093537862, 0.0015813469766374614, -0.0023422065953585254]
    geometry_hash: "5a407b810855316c"
    max_error: 0.00013387595879479908
    rms_error: 7.225239753122509e-05
    switch_max_error: 0
    test_samples: 3002
  - muscle: "glut_max_r"
    coordinates: ["hip_flexion_r"]
    center: [0.5235987755982989]
    half_width: [1.0471975511965976]
    degree: 3
    coefficients: [0.23021342613348147, 0.04578538027690768, -0.005979245045256586, -0.0007685059876697272]
    geometry_hash: "8197fe6dcc88454d"
    max_error: 0.00014657372641979638
    rms_error: 7.776779271266742e-05
    switch_max_error: 0
    test_samples: 3002
  - muscle: "iliopsoas_r"
    coordinates: ["hip_flexion_r"]
    center: [0.5235987755982989]
    half_width: [1.0471975511965976]
    degree: 3
    coefficients: [0.2383013530652713, -0.04264053864173184, -0.0010269998294761364, 0.000857967732658284]
    geometry_hash: "0d2a3d69bfff011b"
    max_error: 0.00038900083089224435
    rms_error: 0.00011649058531859577
    switch_max_error: 0.00019094549637194147
    test_samples: 2053
  - muscle: "rect_fem_r"
    coordinates: ["hip_flexion_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.9599310849999999]
    half_width: [1.0471975511965976, 1.1344640149999998]
    degree: 4
    coefficients: [0.4228800056283651, -0.04859118568263393, -0.044159475912545786, -0.0022072655815902837, -0.00029301852899867855, -0.005191235046324786, 0.0022555699088785304, 0.0005157259357863735, -3.61396984704611e-05, 0.0009282107619438784, 0.00015413391576180797, 4.4866536340858824e-05, 9.115513605644358e-05, 2.9919986490234074e-05, 0.0006458841567123559]
    geometry_hash: "d69f0ebf80060a71"
    max_error: 0.00024387739494191596
    rms_error: 9.312869626140361e-05
    switch_max_error: 0.00018565157577121738
    test_samples: 2134
  - muscle: "vasti_r"
    coordinates: ["knee_angle_r"]
    center: [-0.9599310849999999]
    half_width: [1.1344640149999998]
    degree: 3
    coefficients: [0.2196311838296449, -0.04188745586689648, -0.0042643286696329875, 0.0005667813514952937]
    geometry_hash: "6b560ae043c6c19b"
    max_error: 0.0004863277543875888
    rms_error: 0.0002564903872160594
    switch_max_error: 0.00041283545712628156
    test_samples: 2099
  - muscle: "gastroc_r"
    coordinates: ["knee_angle_r", "ankle_angle_r"]
    center: [-0.9599310849999999, 0]
    half_width: [1.1344640149999998, 1.57079633]
    degree: 5
    coefficients: [0.4257251341544017, 0.019327336803212705, 0.055396725781703966, 0.0009532374864380349, 4.901831021867552e-05, -0.0055440289677809885, -0.0011519588956689331, -5.590412508185869e-05, 0.0001290746430919027, -0.0063890522308069075, -0.0007524515401576922, -2.9079654400731697e-05, -0.00012406122395502254, -1.112362194654172e-05, 0.0006203011578199252, -0.0004682608728587026, -2.9889415589579397e-05, -6.027424462221284e-05, 2.405647406739254e-06, -7.1792563041140775e-06, 0.00013282176455824946]
    geometry_hash: "b7df686f56dd6192"
    max_error: 0.00039764304645734105
    rms_error: 0.00020483900129344846
    switch_max_error: 0.0053282440197751635
    test_samples: 1699
  - muscle: "soleus_r"
    coordinates: ["ankle_angle_r"]
    center: [0]
    half_width: [1.57079633]
    degree: 4
    coefficients: [0.2833650707008379, 0.054718918415936485, -0.007187454687215265, -0.005973080218184677, 0.0008119033354764928]
    geometry_hash: "8555326375b60b62"
    max_error: 0.00010938346393635223
    rms_error: 4.891763113298802e-05
    switch_max_error: 0
    test_samples: 3002
  - muscle: "tib_ant_r"
    coordinates: ["ankle_angle_r"]
    center: [0]
    half_width: [1.57079633]
    degree: 7
    coefficients: [0.30488648586321637, -0.05030889211096121, 0.003878365142972514, 0.008623015680665105, 0.0026880775298596927, 0.0004435441863115394, -0.00028621321466913106, -0.0003450369103488134]
    geometry_hash: "26a3888fc5735cc7"
    max_error: 0.00029195607295923187
    rms_error: 0.00015082914702493994
    switch_max_error: 0
    test_samples: 3002
  - muscle: "hamstrings_l"
    coordinates: ["hip_flexion_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.9599310849999999]
    half_width: [1.0471975511965976, 1.1344640149999998]
    degree: 3
    coefficients: [0.4257815466765675, 0.05982141863962909, 0.03032255958921572, 0.0003490164554923342, 2.6028436572834526e-05, 0.003873359828949517, -0.002974922712111466, 0.00031165697946574364, 5.926976244286316e-05, -0.0021379282158625504]
    geometry_hash: "6926176e31b3fefa"
    max_error: 0.000514140050401124
    rms_error: 0.00021861976899119183
    switch_max_error: 0
    test_samples: 3004
  - muscle: "bifemsh_l"
    coordinates: ["knee_angle_l"]
    center: [-0.9599310849999999]
    half_width: [1.1344640149999998]
    degree: 3
    coefficients: [0.21866729378878022, 0.0314149093537862, 0.0015813469766374614, -0.0023422065953585254]
    geometry_hash: "9ae48cf4438475d7"
    max_error: 0.00013387595879479908
    rms_error: 7.225239753122509e-05
    switch_max_error: 0
    test_samples: 3002
  - muscle: "glut_max_l"
    coordinates: ["hip_flexion_l"]
    center: [0.5235987755982989]
    half_width: [1.0471975511965976]
    degree: 3
    coefficients: [0.23021342613348147, 0.04578538027690768, -0.005979245045256586, -0.0007685059876697272]
    geometry_hash: "43daf04fa8906df2"
    max_error: 0.00014657372641979638
    rms_error: 7.776779271266742e-05
    switch_max_error: 0
    test_samples: 3002
  - muscle: "iliopsoas_l"
    coordinates: ["hip_flexion_l"]
    center: [0.5235987755982989]
    half_width: [1.0471975511965976]
    degree: 3
    coefficients: [0.2383013530652713, -0.04264053864173184, -0.0010269998294761364, 0.000857967732658284]
    geometry_hash: "478aa1b4356b78df"
    max_error: 0.00038900083089224435
    rms_error: 0.00011649058531859577
    switch_max_error: 0.00019094549637194147
    test_samples: 2053
  - muscle: "rect_fem_l"
    coordinates: ["hip_flexion_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.9599310849999999]
    half_width: [1.0471975511965976, 1.1344640149999998]
    degree: 4
    coefficients: [0.4228800056283651, -0.04859118568263393, -0.044159475912545786, -0.0022072655815902837, -0.00029301852899867855, -0.005191235046324786, 0.0022555699088785304, 0.0005157259357863735, -3.61396984704611e-05, 0.0009282107619438784, 0.00015413391576180797, 4.4866536340858824e-05, 9.115513605644358e-05, 2.9919986490234074e-05, 0.0006458841567123559]
    geometry_hash: "27d70881b99b5d11"
    max_error: 0.00024387739494191596
    rms_error: 9.312869626140361e-05
    switch_max_error: 0.00018565157577121738
    test_samples: 2134
  - muscle: "vasti_l"
    coordinates: ["knee_angle_l"]
    center: [-0.9599310849999999]
    half_width: [1.1344640149999998]
    degree: 3
    coefficients: [0.2196311838296449, -0.04188745586689648, -0.0042643286696329875, 0.0005667813514952937]
    geometry_hash: "61c27aa2680c5bfd"
    max_error: 0.0004863277543875888
    rms_error: 0.0002564903872160594
    switch_max_error: 0.00041283545712628156
    test_samples: 2099
  - muscle: "gastroc_l"
    coordinates: ["knee_angle_l", "ankle_angle_l"]
    center: [-0.9599310849999999, 0]
    half_width: [1.1344640149999998, 1.57079633]
    degree: 5
    coefficients: [0.4257251341544017, 0.019327336803212705, 0.055396725781703966, 0.0009532374864380349, 4.901831021867552e-05, -0.0055440289677809885, -0.0011519588956689331, -5.590412508185869e-05, 0.0001290746430919027, -0.0063890522308069075, -0.0007524515401576922, -2.9079654400731697e-05, -0.00012406122395502254, -1.112362194654172e-05, 0.0006203011578199252, -0.0004682608728587026, -2.9889415589579397e-05, -6.027424462221284e-05, 2.405647406739254e-06, -7.1792563041140775e-06, 0.00013282176455824946]
    geometry_hash: "9fe0bf6bb98c4b5e"
    max_error: 0.00039764304645734105
    rms_error: 0.00020483900129344846
    switch_max_error: 0.0053282440197751635
    test_samples: 1699
  - muscle: "soleus_l"
    coordinates: ["ankle_angle_l"]
    center: [0]
    half_width: [1.57079633]
    degree: 4
    coefficients: [0.2833650707008379, 0.054718918415936485, -0.007187454687215265, -0.005973080218184677, 0.0008119033354764928]
    geometry_hash: "55725805ea5fb05d"
    max_error: 0.00010938346393635223
    rms_error: 4.891763113298802e-05
    switch_max_error: 0
    test_samples: 3002
  - muscle: "tib_ant_l"
    coordinates: ["ankle_angle_l"]
    center: [0]
    half_width: [1.57079633]
    degree: 7
    coefficients: [0.30488648586321637, -0.05030889211096121, 0.003878365142972514, 0.008623015680665105, 0.0026880775298596927, 0.0004435441863115394, -0.00028621321466913106, -0.0003450369103488134]
    geometry_hash: "011c5e95bd413989"
    max_error: 0.00029195607295923187
    rms_error: 0.00015082914702493994
    switch_max_error: 0
    test_samples: 3002

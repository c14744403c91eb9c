# dynopt model file: 3DGaitModel2354
# Credit: Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M., Thelen D.G., Anderson
#   F.C., Seth A. Notes: 3D, 23 DOF gait model created by D.G. Thelen, Univ. of Wisconsin-Madison,
#   and Ajay Seth, Frank C. Anderson, and Scott L. Delp, Stanford University. Lower extremity joint
#   defintions based on Delp et al. (1990). Low back joint and anthropometry based on Anderson and
#   Pandy (1999, 2001). Planar knee model of Yamaguchi and Zajac (1989). Seth replaced tibia
#   translation constraints with a CustomJoint for the knee and removed the patella to eliminate
#   all kinematic constraints; insertions of the quadrucepts are handled with moving points in the
#   tibia frame as defined by Delp 1990. Number of muscles was reduced by Anderson to improve
#   simulation speed for demonstrations and is not intended to be used in research. License:
#   Creative Commons (CCBY 3.0). You are free to distribute, remix, tweak, and build upon this
#   work, even commercially, as long as you credit us for the original creation.
#   http://creativecommons.org/licenses/by/3.0/ More Information:
#   http://simtk-confluence.stanford.edu:8080/display/OpenSim/Gait+2392+and+2354+Models
# Note: Converted from the OpenSim model gait2354_simbody.osim (opensim-org/opensim-models, CC BY
#   3.0) with: dynopt import-osim gait2354_simbody.osim -o fullbody_23dof_54mus.yaml
#   --contacts-from DynamicJumperModel.osim --fit-range-deg hip_flexion_?=-30,90 --fit-range-deg
#   hip_adduction_?=-50,30 --fit-range-deg hip_rotation_?=-45,45 --fit-range-deg
#   lumbar_extension=-75,25 --fit-range-deg lumbar_bending=-45,45 --fit-range-deg
#   lumbar_rotation=-45,45
# Note: Changes from the original: dynopt YAML format; CustomJoint axes as
#   translations-then-rotations primitives; SimmSpline functions as natural cubic splines through
#   the same knots; slow-twitch fractions and specific tension added; polynomial path surrogates
#   fitted; Thelen/Millard curve shapes not kept (dynopt uses De Groote 2016 curves).
# Note: Contact spheres and Hunt-Crossley parameters from DynamicJumperModel.osim (converted to
#   exponent 1.5, see osim_import.hpp).
# Note: Slow-twitch fibre fractions (dimensionless): glut_med1 0.55 (Johnson et al. 1973 via Uchida
#   et al. 2016); glut_med2 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_med3 0.55
#   (Johnson et al. 1973 via Uchida et al. 2016); bifemlh 0.4867 (estimate: mean of semimem 0.4925,
#   semiten 0.425, bifemlh 0.5425 (Uchida et al. 2016) for the lumped hamstrings); bifemsh 0.529
#   (Johnson et al. 1973 via Uchida et al. 2016); sar 0.5 (estimate: no fibre-type data, 0.5);
#   add_mag2 0.5173 (estimate: mean of add_mag 0.552, add_long 0.5, add_brev 0.5 (Uchida et al.
#   2016) for the lumped adductors); tfl 0.5 (estimate: no fibre-type data, 0.5); pect 0.5
#   (estimate: no fibre-type data, 0.5); grac 0.5 (estimate: no fibre-type data, 0.5); glut_max1
#   0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_max2 0.55 (Johnson et al. 1973 via
#   Uchida et al. 2016); glut_max3 0.55 (Johnson et al. 1973 via Uchida et al. 2016); iliacus 0.5
#   (estimate: no fibre-type data, 0.5); psoas 0.5 (estimate: no fibre-type data, 0.5); quad_fem
#   0.5 (estimate: no fibre-type data, 0.5); gem 0.5 (estimate: no fibre-type data, 0.5); peri 0.5
#   (estimate: no fibre-type data, 0.5); rect_fem 0.3865 (Johnson et al. 1973 via Uchida et al.
#   2016); vas_int 0.5003 (estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 (Uchida et
#   al. 2016) for the lumped vasti); med_gas 0.5365 (estimate: mean of med_gas 0.566, lat_gas 0.507
#   (Uchida et al. 2016) for both gastrocnemii); soleus 0.803 (Johnson et al. 1973 via Uchida et
#   al. 2016); tib_post 0.6 (Uchida et al. 2016 (deep plantar flexors)); tib_ant 0.7375 (estimate:
#   mean of tib_ant 0.70, ext_dig, ext_hal, per_tert 0.75 (Uchida et al. 2016) for the lumped
#   dorsiflexors); ercspn 0.6 (Johnson et al. 1973 via Uchida et al. 2016); intobl 0.56 (Johnson et
#   al. 1973 via Uchida et al. 2016); extobl 0.58 (Johnson et al. 1973 via Uchida et al. 2016).
#   Johnson M.A., Polgar J., Weightman D., Appleton D. (1973) J Neurol Sci 18:111-129; Uchida T.K.,
#   Hicks J.L., Dembia C.L., Delp S.L. (2016) PLoS ONE 11:e0150378. Specific tension 0.25 MPa for
#   all muscles (Umberger et al. 2003).
# Units: SI (m, kg, s, rad, N, Pa). Format and field units: configs/models/README.md
# path_surrogates is a cache of fitted length polynomials, refitted on load when the
# geometry or path_fitting no longer matches its geometry_hash.
name: "3DGaitModel2354"
credit: "Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M., Thelen D.G., Anderson F.C., Seth A. Notes: 3D, 23 DOF gait model created by D.G. Thelen, Univ. of Wisconsin-Madison, and Ajay Seth, Frank C. Anderson, and Scott L. Delp, Stanford University. Lower extremity joint defintions based on Delp et al. (1990). Low back joint and anthropometry based on Anderson and Pandy (1999, 2001). Planar knee model of Yamaguchi and Zajac (1989). Seth replaced tibia translation constraints with a CustomJoint for the knee and removed the patella to eliminate all kinematic constraints; insertions of the quadrucepts are handled with moving points in the tibia frame as defined by Delp 1990. Number of muscles was reduced by Anderson to improve simulation speed for demonstrations and is not intended to be used in research. License: Creative Commons (CCBY 3.0). You are free to distribute, remix, tweak, and build upon this work, even commercially, as long as you credit us for the original creation. http://creativecommons.org/licenses/by/3.0/ More Information: http://simtk-confluence.stanford.edu:8080/display/OpenSim/Gait+2392+and+2354+Models"
notes: ["Converted from the OpenSim model gait2354_simbody.osim (opensim-org/opensim-models, CC BY 3.0) with: dynopt import-osim gait2354_simbody.osim -o fullbody_23dof_54mus.yaml --contacts-from DynamicJumperModel.osim --fit-range-deg hip_flexion_?=-30,90 --fit-range-deg hip_adduction_?=-50,30 --fit-range-deg hip_rotation_?=-45,45 --fit-range-deg lumbar_extension=-75,25 --fit-range-deg lumbar_bending=-45,45 --fit-range-deg lumbar_rotation=-45,45", "Changes from the original: dynopt YAML format; CustomJoint axes as translations-then-rotations primitives; SimmSpline functions as natural cubic splines through the same knots; slow-twitch fractions and specific tension added; polynomial path surrogates fitted; Thelen/Millard curve shapes not kept (dynopt uses De Groote 2016 curves).", "Contact spheres and Hunt-Crossley parameters from DynamicJumperModel.osim (converted to exponent 1.5, see osim_import.hpp).", "Slow-twitch fibre fractions (dimensionless): glut_med1 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_med2 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_med3 0.55 (Johnson et al. 1973 via Uchida et al. 2016); bifemlh 0.4867 (estimate: mean of semimem 0.4925, semiten 0.425, bifemlh 0.5425 (Uchida et al. 2016) for the lumped hamstrings); bifemsh 0.529 (Johnson et al. 1973 via Uchida et al. 2016); sar 0.5 (estimate: no fibre-type data, 0.5); add_mag2 0.5173 (estimate: mean of add_mag 0.552, add_long 0.5, add_brev 0.5 (Uchida et al. 2016) for the lumped adductors); tfl 0.5 (estimate: no fibre-type data, 0.5); pect 0.5 (estimate: no fibre-type data, 0.5); grac 0.5 (estimate: no fibre-type data, 0.5); glut_max1 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_max2 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_max3 0.55 (Johnson et al. 1973 via Uchida et al. 2016); iliacus 0.5 (estimate: no fibre-type data, 0.5); psoas 0.5 (estimate: no fibre-type data, 0.5); quad_fem 0.5 (estimate: no fibre-type data, 0.5); gem 0.5 (estimate: no fibre-type data, 0.5); peri 0.5 (estimate: no fibre-type data, 0.5); rect_fem 0.3865 (Johnson et al. 1973 via Uchida et al. 2016); vas_int 0.5003 (estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 (Uchida et al. 2016) for the lumped vasti); med_gas 0.5365 (estimate: mean of med_gas 0.566, lat_gas 0.507 (Uchida et al. 2016) for both gastrocnemii); soleus 0.803 (Johnson et al. 1973 via Uchida et al. 2016); tib_post 0.6 (Uchida et al. 2016 (deep plantar flexors)); tib_ant 0.7375 (estimate: mean of tib_ant 0.70, ext_dig, ext_hal, per_tert 0.75 (Uchida et al. 2016) for the lumped dorsiflexors); ercspn 0.6 (Johnson et al. 1973 via Uchida et al. 2016); intobl 0.56 (Johnson et al. 1973 via Uchida et al. 2016); extobl 0.58 (Johnson et al. 1973 via Uchida et al. 2016). Johnson M.A., Polgar J., Weightman D., Appleton D. (1973) J Neurol Sci 18:111-129; Uchida T.K., Hicks J.L., Dembia C.L., Delp S.L. (2016) PLoS ONE 11:e0150378. Specific tension 0.25 MPa for all muscles (Umberger et al. 2003)."]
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
        - name: "pelvis_list"
          range: [-1.57079633, 1.57079633]
          default: 0
        - name: "pelvis_rotation"
          range: [-1.57079633, 1.57079633]
          default: 0
        - name: "pelvis_tx"
          range: [-5, 5]
          default: 0
        - name: "pelvis_ty"
          range: [-1, 2]
          default: 0.95
        - name: "pelvis_tz"
          range: [-3, 3]
          default: 0
      axes:
        - motion: translation
          axis: [1, 0, 0]
          coordinate: "pelvis_tx"
        - motion: translation
          axis: [0, 1, 0]
          coordinate: "pelvis_ty"
        - motion: translation
          axis: [0, 0, 1]
          coordinate: "pelvis_tz"
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "pelvis_tilt"
        - motion: rotation
          axis: [1, 0, 0]
          coordinate: "pelvis_list"
        - motion: rotation
          axis: [0, 1, 0]
          coordinate: "pelvis_rotation"
  - name: "femur_r"
    mass: 9.3014
    com: [0, -0.17, 0]
    inertia: [0.1339, 0.0351, 0.1412]
    joint:
      name: "hip_r"
      type: custom
      parent: "pelvis"
      parent_frame:
        translation: [-0.0707, -0.0661, 0.0835]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "hip_flexion_r"
          range: [-2.0943951, 2.0943951]
          default: 0
        - name: "hip_adduction_r"
          range: [-2.0943951, 2.0943951]
          default: 0
        - name: "hip_rotation_r"
          range: [-2.0943951, 2.0943951]
          default: 0
      axes:
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "hip_flexion_r"
        - motion: rotation
          axis: [1, 0, 0]
          coordinate: "hip_adduction_r"
        - motion: rotation
          axis: [0, 1, 0]
          coordinate: "hip_rotation_r"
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
      type: custom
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
          axis: [-0.10501355, -0.17402245, 0.97912632]
          coordinate: "ankle_angle_r"
  - name: "calcn_r"
    mass: 1.25
    com: [0.1, 0.03, 0]
    inertia: [0.0014, 0.0039, 0.0041]
    joint:
      name: "subtalar_r"
      type: custom
      parent: "talus_r"
      parent_frame:
        translation: [-0.04877, -0.04195, 0.00792]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "subtalar_angle_r"
          range: [-1.57079633, 1.57079633]
          default: 0
      axes:
        - motion: rotation
          axis: [0.78717961, 0.60474746, -0.12094949]
          coordinate: "subtalar_angle_r"
  - name: "toes_r"
    mass: 0.2166
    com: [0.0346, 0.006, -0.0175]
    inertia: [1e-04, 2e-04, 1e-04]
    joint:
      name: "mtp_r"
      type: custom
      parent: "calcn_r"
      parent_frame:
        translation: [0.1788, -0.002, 0.00108]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "mtp_angle_r"
          range: [-1.57079633, 1.57079633]
          default: 0
      axes:
        - motion: rotation
          axis: [-0.5809544, 0, 0.81393611]
          coordinate: "mtp_angle_r"
  - name: "femur_l"
    mass: 9.3014
    com: [0, -0.17, 0]
    inertia: [0.1339, 0.0351, 0.1412]
    joint:
      name: "hip_l"
      type: custom
      parent: "pelvis"
      parent_frame:
        translation: [-0.0707, -0.0661, -0.0835]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "hip_flexion_l"
          range: [-2.0943951, 2.0943951]
          default: 0
        - name: "hip_adduction_l"
          range: [-2.0943951, 2.0943951]
          default: 0
        - name: "hip_rotation_l"
          range: [-2.0943951, 2.0943951]
          default: 0
      axes:
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "hip_flexion_l"
        - motion: rotation
          axis: [-1, 0, 0]
          coordinate: "hip_adduction_l"
        - motion: rotation
          axis: [0, -1, 0]
          coordinate: "hip_rotation_l"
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
      type: custom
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
          axis: [0.10501355, 0.17402245, 0.97912632]
          coordinate: "ankle_angle_l"
  - name: "calcn_l"
    mass: 1.25
    com: [0.1, 0.03, 0]
    inertia: [0.0014, 0.0039, 0.0041]
    joint:
      name: "subtalar_l"
      type: custom
      parent: "talus_l"
      parent_frame:
        translation: [-0.04877, -0.04195, -0.00792]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "subtalar_angle_l"
          range: [-1.57079633, 1.57079633]
          default: 0
      axes:
        - motion: rotation
          axis: [-0.78717961, -0.60474746, -0.12094949]
          coordinate: "subtalar_angle_l"
  - name: "toes_l"
    mass: 0.2166
    com: [0.0346, 0.006, 0.0175]
    inertia: [1e-04, 2e-04, 1e-04]
    joint:
      name: "mtp_l"
      type: custom
      parent: "calcn_l"
      parent_frame:
        translation: [0.1788, -0.002, -0.00108]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "mtp_angle_l"
          range: [-1.57079633, 1.57079633]
          default: 0
      axes:
        - motion: rotation
          axis: [0.5809544, 0, 0.81393611]
          coordinate: "mtp_angle_l"
  - name: "torso"
    mass: 34.2366
    com: [-0.03, 0.32, 0]
    inertia: [1.4745, 0.7555, 1.4314]
    joint:
      name: "back"
      type: custom
      parent: "pelvis"
      parent_frame:
        translation: [-0.1007, 0.0815, 0]
      child_frame:
        translation: [0, 0, 0]
      coordinates:
        - name: "lumbar_extension"
          range: [-1.57079633, 1.57079633]
          default: 0
        - name: "lumbar_bending"
          range: [-1.57079633, 1.57079633]
          default: 0
        - name: "lumbar_rotation"
          range: [-1.57079633, 1.57079633]
          default: 0
      axes:
        - motion: rotation
          axis: [0, 0, 1]
          coordinate: "lumbar_extension"
        - motion: rotation
          axis: [1, 0, 0]
          coordinate: "lumbar_bending"
        - motion: rotation
          axis: [0, 1, 0]
          coordinate: "lumbar_rotation"
muscle_defaults:
  max_contraction_velocity: 10
  tendon_strain_at_max_force: 0.033
  shift_tendon_curve: true
  fiber_damping: 0.01
  activation_time_constant: 0.01
  deactivation_time_constant: 0.04
  activation_smoothing: 10
  specific_tension: 250000
muscles:
  - name: "glut_med1_r"
    max_isometric_force: 1119
    optimal_fiber_length: 0.0535
    tendon_slack_length: 0.078
    pennation_at_optimal: 0.13962634
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.0408, 0.0304, 0.1209]
      - body: "femur_r"
        location: [-0.0218, -0.0117, 0.0555]
  - name: "glut_med2_r"
    max_isometric_force: 873
    optimal_fiber_length: 0.0845
    tendon_slack_length: 0.053
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.0855, 0.0445, 0.0766]
      - body: "femur_r"
        location: [-0.0258, -0.0058, 0.0527]
  - name: "glut_med3_r"
    max_isometric_force: 1000
    optimal_fiber_length: 0.0646
    tendon_slack_length: 0.053
    pennation_at_optimal: 0.33161256
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.1223, 0.0105, 0.0648]
      - body: "femur_r"
        location: [-0.0309, -0.0047, 0.0518]
  - name: "bifemlh_r"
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
  - name: "sar_r"
    max_isometric_force: 156
    optimal_fiber_length: 0.52
    tendon_slack_length: 0.1
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0153, -0.0013, 0.1242]
      - body: "femur_r"
        location: [-0.003, -0.3568, -0.0421]
      - body: "tibia_r"
        location: [-0.0056, -0.0419, -0.0399]
      - body: "tibia_r"
        location: [0.006, -0.0589, -0.0383]
      - body: "tibia_r"
        location: [0.0243, -0.084, -0.0252]
  - name: "add_mag2_r"
    max_isometric_force: 2343
    optimal_fiber_length: 0.121
    tendon_slack_length: 0.12
    pennation_at_optimal: 0.05235988
    slow_twitch_fraction: 0.5173
    path:
      - body: "pelvis"
        location: [-0.0831, -0.1192, 0.0308]
      - body: "femur_r"
        location: [0.0054, -0.2285, 0.0227]
  - name: "tfl_r"
    max_isometric_force: 233
    optimal_fiber_length: 0.095
    tendon_slack_length: 0.425
    pennation_at_optimal: 0.05235988
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0311, 0.0214, 0.1241]
      - body: "femur_r"
        location: [0.0294, -0.0995, 0.0597]
      - body: "femur_r"
        location: [0.0054, -0.4049, 0.0357]
      - body: "tibia_r"
        location: [0.006, -0.0487, 0.0297]
  - name: "pect_r"
    max_isometric_force: 266
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.033
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0431, -0.0768, 0.0451]
      - body: "femur_r"
        location: [-0.0122, -0.0822, 0.0253]
  - name: "grac_r"
    max_isometric_force: 162
    optimal_fiber_length: 0.352
    tendon_slack_length: 0.126
    pennation_at_optimal: 0.05235988
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.07401, -0.1187, 0.02794]
      - body: "tibia_r"
        location: [-0.02657, -0.0319, -0.03774]
        conditional:
          coordinate: "knee_angle_r"
          range: [-0.436332, 0.174533]
      - body: "tibia_r"
        location: [-0.01943, -0.05153, -0.0358]
      - body: "tibia_r"
        location: [0.006, -0.0836, -0.0228]
  - name: "glut_max1_r"
    max_isometric_force: 573
    optimal_fiber_length: 0.142
    tendon_slack_length: 0.125
    pennation_at_optimal: 0.08726646
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.1195, 0.0612, 0.07]
      - body: "pelvis"
        location: [-0.1291, 0.0012, 0.0886]
      - body: "femur_r"
        location: [-0.0457, -0.0248, 0.0392]
      - body: "femur_r"
        location: [-0.0277, -0.0566, 0.047]
  - name: "glut_max2_r"
    max_isometric_force: 819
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
  - name: "glut_max3_r"
    max_isometric_force: 552
    optimal_fiber_length: 0.144
    tendon_slack_length: 0.145
    pennation_at_optimal: 0.08726646
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.1556, -0.0314, 0.0058]
      - body: "pelvis"
        location: [-0.1529, -0.1052, 0.0403]
      - body: "femur_r"
        location: [-0.0299, -0.1041, 0.0135]
      - body: "femur_r"
        location: [-0.006, -0.1419, 0.0411]
  - name: "iliacus_r"
    max_isometric_force: 1073
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.1
    pennation_at_optimal: 0.12217305
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0674, 0.0365, 0.0854]
      - body: "pelvis"
        location: [-0.0258, -0.055, 0.0811]
      - body: "pelvis"
        location: [-0.0288, -0.0805, 0.0816]
        conditional:
          coordinate: "hip_flexion_r"
          range: [-1.5708, 0.785398]
      - body: "femur_r"
        location: [0.0017, -0.0543, 0.0057]
      - body: "femur_r"
        location: [-0.0193, -0.0621, 0.0129]
  - name: "psoas_r"
    max_isometric_force: 1113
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
  - name: "quad_fem_r"
    max_isometric_force: 381
    optimal_fiber_length: 0.054
    tendon_slack_length: 0.024
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.1143, -0.1151, 0.052]
      - body: "femur_r"
        location: [-0.0381, -0.0359, 0.0366]
  - name: "gem_r"
    max_isometric_force: 164
    optimal_fiber_length: 0.024
    tendon_slack_length: 0.039
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.1133, -0.082, 0.0714]
      - body: "femur_r"
        location: [-0.0142, -0.0033, 0.0443]
  - name: "peri_r"
    max_isometric_force: 444
    optimal_fiber_length: 0.026
    tendon_slack_length: 0.115
    pennation_at_optimal: 0.17453293
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.1396, 3e-04, 0.0235]
      - body: "pelvis"
        location: [-0.1193, -0.0276, 0.0657]
      - body: "femur_r"
        location: [-0.0148, -0.0036, 0.0437]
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
  - name: "vas_int_r"
    max_isometric_force: 5000
    optimal_fiber_length: 0.107
    tendon_slack_length: 0.116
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
  - name: "med_gas_r"
    max_isometric_force: 2500
    optimal_fiber_length: 0.09
    tendon_slack_length: 0.36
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
    max_isometric_force: 4000
    optimal_fiber_length: 0.05
    tendon_slack_length: 0.25
    pennation_at_optimal: 0.43633231
    slow_twitch_fraction: 0.803
    path:
      - body: "tibia_r"
        location: [-0.0024, -0.1533, 0.0071]
      - body: "calcn_r"
        location: [0, 0.031, -0.0053]
  - name: "tib_post_r"
    max_isometric_force: 3600
    optimal_fiber_length: 0.031
    tendon_slack_length: 0.31
    pennation_at_optimal: 0.20943951
    slow_twitch_fraction: 0.6
    path:
      - body: "tibia_r"
        location: [-0.0094, -0.1348, 0.0019]
      - body: "tibia_r"
        location: [-0.0144, -0.4051, -0.0229]
      - body: "calcn_r"
        location: [0.0417, 0.0334, -0.0286]
      - body: "calcn_r"
        location: [0.0772, 0.0159, -0.0281]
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
  - name: "glut_med1_l"
    max_isometric_force: 1119
    optimal_fiber_length: 0.0535
    tendon_slack_length: 0.078
    pennation_at_optimal: 0.13962634
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.0408, 0.0304, -0.1209]
      - body: "femur_l"
        location: [-0.0218, -0.0117, -0.0555]
  - name: "glut_med2_l"
    max_isometric_force: 873
    optimal_fiber_length: 0.0845
    tendon_slack_length: 0.053
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.0855, 0.0445, -0.0766]
      - body: "femur_l"
        location: [-0.0258, -0.0058, -0.0527]
  - name: "glut_med3_l"
    max_isometric_force: 1000
    optimal_fiber_length: 0.0646
    tendon_slack_length: 0.053
    pennation_at_optimal: 0.33161256
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.1223, 0.0105, -0.0648]
      - body: "femur_l"
        location: [-0.0309, -0.0047, -0.0518]
  - name: "bifemlh_l"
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
  - name: "sar_l"
    max_isometric_force: 156
    optimal_fiber_length: 0.52
    tendon_slack_length: 0.1
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0153, -0.0013, -0.1242]
      - body: "femur_l"
        location: [-0.003, -0.3568, 0.0421]
      - body: "tibia_l"
        location: [-0.0056, -0.0419, 0.0399]
      - body: "tibia_l"
        location: [0.006, -0.0589, 0.0383]
      - body: "tibia_l"
        location: [0.0243, -0.084, 0.0252]
  - name: "add_mag2_l"
    max_isometric_force: 2343
    optimal_fiber_length: 0.121
    tendon_slack_length: 0.12
    pennation_at_optimal: 0.05235988
    slow_twitch_fraction: 0.5173
    path:
      - body: "pelvis"
        location: [-0.0831, -0.1192, -0.0308]
      - body: "femur_l"
        location: [0.0054, -0.2285, -0.0227]
  - name: "tfl_l"
    max_isometric_force: 233
    optimal_fiber_length: 0.095
    tendon_slack_length: 0.425
    pennation_at_optimal: 0.05235988
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0311, 0.0214, -0.1241]
      - body: "femur_l"
        location: [0.0294, -0.0995, -0.0597]
      - body: "femur_l"
        location: [0.0054, -0.4049, -0.0357]
      - body: "tibia_l"
        location: [0.006, -0.0487, -0.0297]
  - name: "pect_l"
    max_isometric_force: 266
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.033
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0431, -0.0768, -0.0451]
      - body: "femur_l"
        location: [-0.0122, -0.0822, -0.0253]
  - name: "grac_l"
    max_isometric_force: 162
    optimal_fiber_length: 0.352
    tendon_slack_length: 0.126
    pennation_at_optimal: 0.05235988
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.07401, -0.1187, -0.02794]
      - body: "tibia_l"
        location: [-0.02657, -0.0319, 0.03774]
        conditional:
          coordinate: "knee_angle_l"
          range: [-0.436332, 0.174533]
      - body: "tibia_l"
        location: [-0.01943, -0.05153, 0.0358]
      - body: "tibia_l"
        location: [0.006, -0.0836, 0.0228]
  - name: "glut_max1_l"
    max_isometric_force: 573
    optimal_fiber_length: 0.142
    tendon_slack_length: 0.125
    pennation_at_optimal: 0.08726646
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.1195, 0.0612, -0.07]
      - body: "pelvis"
        location: [-0.1291, 0.0012, -0.0886]
      - body: "femur_l"
        location: [-0.0457, -0.0248, -0.0392]
      - body: "femur_l"
        location: [-0.0277, -0.0566, -0.047]
  - name: "glut_max2_l"
    max_isometric_force: 819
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
  - name: "glut_max3_l"
    max_isometric_force: 552
    optimal_fiber_length: 0.144
    tendon_slack_length: 0.145
    pennation_at_optimal: 0.08726646
    slow_twitch_fraction: 0.55
    path:
      - body: "pelvis"
        location: [-0.1556, -0.0314, -0.0058]
      - body: "pelvis"
        location: [-0.1529, -0.1052, -0.0403]
      - body: "femur_l"
        location: [-0.0299, -0.1041, -0.0135]
      - body: "femur_l"
        location: [-0.006, -0.1419, -0.0411]
  - name: "iliacus_l"
    max_isometric_force: 1073
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.1
    pennation_at_optimal: 0.12217305
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.0674, 0.0365, -0.0854]
      - body: "pelvis"
        location: [-0.0258, -0.055, -0.0811]
      - body: "pelvis"
        location: [-0.0288, -0.0805, -0.0816]
        conditional:
          coordinate: "hip_flexion_l"
          range: [-1.5708, 0.785398]
      - body: "femur_l"
        location: [0.0017, -0.0543, -0.0057]
      - body: "femur_l"
        location: [-0.0193, -0.0621, -0.0129]
  - name: "psoas_l"
    max_isometric_force: 1113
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
  - name: "quad_fem_l"
    max_isometric_force: 381
    optimal_fiber_length: 0.054
    tendon_slack_length: 0.024
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.1143, -0.1151, -0.052]
      - body: "femur_l"
        location: [-0.0381, -0.0359, -0.0366]
  - name: "gem_l"
    max_isometric_force: 164
    optimal_fiber_length: 0.024
    tendon_slack_length: 0.039
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.1133, -0.082, -0.0714]
      - body: "femur_l"
        location: [-0.0142, -0.0033, -0.0443]
  - name: "peri_l"
    max_isometric_force: 444
    optimal_fiber_length: 0.026
    tendon_slack_length: 0.115
    pennation_at_optimal: 0.17453293
    slow_twitch_fraction: 0.5
    path:
      - body: "pelvis"
        location: [-0.1396, 3e-04, -0.0235]
      - body: "pelvis"
        location: [-0.1193, -0.0276, -0.0657]
      - body: "femur_l"
        location: [-0.0148, -0.0036, -0.0437]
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
  - name: "vas_int_l"
    max_isometric_force: 5000
    optimal_fiber_length: 0.107
    tendon_slack_length: 0.116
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
  - name: "med_gas_l"
    max_isometric_force: 2500
    optimal_fiber_length: 0.09
    tendon_slack_length: 0.36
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
    max_isometric_force: 4000
    optimal_fiber_length: 0.05
    tendon_slack_length: 0.25
    pennation_at_optimal: 0.43633231
    slow_twitch_fraction: 0.803
    path:
      - body: "tibia_l"
        location: [-0.0024, -0.1533, -0.0071]
      - body: "calcn_l"
        location: [0, 0.031, 0.0053]
  - name: "tib_post_l"
    max_isometric_force: 3600
    optimal_fiber_length: 0.031
    tendon_slack_length: 0.31
    pennation_at_optimal: 0.20943951
    slow_twitch_fraction: 0.6
    path:
      - body: "tibia_l"
        location: [-0.0094, -0.1348, -0.0019]
      - body: "tibia_l"
        location: [-0.0144, -0.4051, 0.0229]
      - body: "calcn_l"
        location: [0.0417, 0.0334, 0.0286]
      - body: "calcn_l"
        location: [0.0772, 0.0159, 0.0281]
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
  - name: "ercspn_r"
    max_isometric_force: 2500
    optimal_fiber_length: 0.12
    tendon_slack_length: 0.03
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.6
    path:
      - body: "pelvis"
        location: [-0.14, 0.0439, 0.0436]
      - body: "torso"
        location: [-0.055, 0.11, 0.0241]
  - name: "ercspn_l"
    max_isometric_force: 2500
    optimal_fiber_length: 0.12
    tendon_slack_length: 0.03
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.6
    path:
      - body: "pelvis"
        location: [-0.14, 0.0439, -0.0436]
      - body: "torso"
        location: [-0.055, 0.11, -0.0241]
  - name: "intobl_r"
    max_isometric_force: 900
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.1
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.56
    path:
      - body: "pelvis"
        location: [-0.04, 0.07, 0.1157]
      - body: "torso"
        location: [0.07, 0.16, 0.015]
  - name: "intobl_l"
    max_isometric_force: 900
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.1
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.56
    path:
      - body: "pelvis"
        location: [-0.04, 0.07, -0.1157]
      - body: "torso"
        location: [0.07, 0.16, -0.015]
  - name: "extobl_r"
    max_isometric_force: 900
    optimal_fiber_length: 0.12
    tendon_slack_length: 0.14
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.58
    path:
      - body: "pelvis"
        location: [-0.03, -0.0636, 0.01]
      - body: "torso"
        location: [0.065, 0.11, 0.11]
  - name: "extobl_l"
    max_isometric_force: 900
    optimal_fiber_length: 0.12
    tendon_slack_length: 0.14
    pennation_at_optimal: 0
    slow_twitch_fraction: 0.58
    path:
      - body: "pelvis"
        location: [-0.03, -0.0636, -0.01]
      - body: "torso"
        location: [0.065, 0.11, -0.11]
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
    hip_adduction_r: [-0.8726646259971648, 0.5235987755982988]
    hip_adduction_l: [-0.8726646259971648, 0.5235987755982988]
    hip_rotation_r: [-0.7853981633974483, 0.7853981633974483]
    hip_rotation_l: [-0.7853981633974483, 0.7853981633974483]
    lumbar_extension: [-1.3089969389957472, 0.4363323129985824]
    lumbar_bending: [-0.7853981633974483, 0.7853981633974483]
    lumbar_rotation: [-0.7853981633974483, 0.7853981633974483]
path_surrogates:
  - muscle: "glut_med1_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.11725676856096763, 0.007864187107304672, 0.015625843714920873, -0.02459134979036596, -0.003231628581109763, -0.020026827239517375, -0.018571657489931625, 0.0006309376657089454, 0.005789022483240553, 3.4023727298925426e-05, -0.00027519270071355907, -0.004409574334523822, 0.006703617568326128, 0.0015001010130382478, -0.007588331080567974, -0.004524591596739866, -0.0002973164756459337, 0.0002593152953763921, -0.002167039878320833, 0.0005627473663572211, 2.1536573923687958e-05, 0.0008405754591921981, 0.0002835440974683728, -1.4593957053269608e-05, -0.004365403579380232, 0.0009483920186714521, 0.0003783412330985802, 0.0008529070915081307, 0.0034992177176782387, 2.1046436493274425e-05, 2.2990197114488626e-05, -8.791638800848778e-05, -6.34030653042687e-05, -0.0003520029574204822, 1.0783546668278795e-05, 1.1060371764987187e-05, 9.4924511477664e-05, -0.0001265503371643316, -0.00030502535722996555, 0.0006397647945349861, 0.00031112791157157855, 0.00016700759093290127, 0.0001466421440161249, -0.0007486062133160744, -0.0002290542217315158, -5.447176582754257e-05, 0.00012859874556765718, -0.00014533759376869092, 0.0004873664603812545, 0.00010460831871497127, -2.6263898575223486e-06, 1.51362870235128e-05, 4.6673185443057874e-05, 7.084356358814348e-05, 3.727214950163484e-05, -6.983634063453706e-06, 3.5547338803379624e-06, -1.6121146431001395e-05, 2.3367148152706057e-05, -7.740376139497537e-06, 0.0002223843968885738, -9.099581988828654e-05, 2.8409024553340435e-05, -0.00038140864957932584, -0.000142662155206409, 0.0001549374132149006, -2.1630998265065758e-06, 0.0001439662178235426, 0.00024575978613971275, 0.0001117576113043588, -8.698704339629368e-05, -1.3144910160923324e-07, -2.82723057688899e-05, -5.266219611674849e-05, -0.00013155483441077171, -8.633249441276999e-05, 2.3068723511201275e-05, -1.1360550054278469e-06, 1.0368907298673416e-07, -8.470591250102361e-06, -3.025944596987865e-06, -3.4436423600862786e-06, 1.4824696180821585e-05, 2.5067045090671738e-06]
    geometry_hash: "1a19cab6a5e1e628"
    max_error: 0.0006614808003732181
    rms_error: 9.927729974952971e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_med2_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.1305579246891521, 0.01647334467932944, 0.018479395001622326, -0.00922603993147936, -0.0019863322667277626, -0.010454035815223844, -0.025928213556227913, -0.0010399436449885697, 0.007812685230824972, -0.0009238975267666702, -0.0005594198331342694, -0.00540831517410851, 0.0053315542005887215, 0.0006806498335801113, -0.0018795925282698318, -0.0038950992396242813, -0.000278253085565436, -0.0004827424197324488, -0.0030033066428066203, 7.649149214995486e-05, 3.2941822398409086e-05, 0.0006088297398661936, 0.0006953217793902732, 0.0002725465060534224, -0.004160881052827073, -0.00011680298536755591, 0.00012460224350856552, 8.451036753972641e-05, 0.0028187255156423103, 0.0004949026814357871, 2.4102166366131287e-05, -9.16401521797068e-05, 0.00016416037335844654, -0.00015182047243141207, 2.559041038868689e-06, -5.356098169880296e-07, 9.137371592022297e-05, -0.00018116083365427016, -0.00015539665613277938, 3.346251729472937e-05, 0.00045954255512091106, 7.302436550786408e-05, 0.00041839882372245353, 0.00024784760175512575, -0.000334585722901067, -1.6410757969965893e-05, 1.1164465319152711e-05, -0.00029102713737863057, -8.869983876846969e-05, 5.501711197086192e-05, -1.4246701146348318e-06, 1.3558547274981868e-05, 3.62470497557397e-05, 4.896468533098796e-05, 4.3201722135374165e-05, 2.526401644113678e-06, 3.3368954056942646e-06, -6.125562070146573e-06, 1.3522469296189185e-05, -2.8947244985358842e-05, 0.0002388085626441487, -5.6906866400034534e-05, 1.649078220097216e-05, -0.00010720369129767008, -0.0004293570758176734, 6.741791447464539e-05, -8.556260542254188e-06, 1.4816877126715821e-05, 0.00010072433696329484, 0.0003134080238111729, -1.2836744482865472e-05, 1.9931621053717236e-08, -9.752721492471613e-07, -8.227613989630408e-06, -2.5070567327026753e-05, -8.582899541721786e-05, -1.3392920545609165e-06, -2.61450186469551e-07, -7.363740428427552e-07, -5.843159095937198e-06, -2.9860636178216085e-06, -1.552194012931592e-05, -4.650881230049169e-06, 8.747791614867802e-07]
    geometry_hash: "9d7b7b2fa554bf34"
    max_error: 0.00037757783015825164
    rms_error: 6.824688542733011e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_med3_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.11288993827758367, 0.02020702824235281, 0.01823209679280132, 0.00456942429052451, -0.00033302001144497827, -0.0004871256120214734, -0.02957825299817679, -0.001537723560971588, 0.00849401032073507, -0.000759308758256202, -0.0007927988184371559, -0.005828849869113434, 0.0029863262370414174, 0.00019821581116505864, 0.003374701127062551, -0.0025041730636821678, -0.0002280868349029588, -0.000707118769235074, -0.003147268369083234, -0.00022414182431968702, 7.008723382987196e-05, 0.00032912295572641115, 0.0011523602096685326, 0.00042166494767240315, -0.0034140097546520435, -0.0011567237156903576, -1.1665441711801468e-05, -0.0004485979692006442, 0.0014217518802334087, 0.0007432194223415231, 2.0488943501978085e-05, -7.591712746930539e-05, 0.00023660801676867938, 6.303284666198012e-07, 3.638057623166918e-05, -1.4292997593169999e-05, 7.891662194887313e-05, -0.0002348052248124198, -3.4917224634203895e-05, -0.0005931683027764293, 0.0004885703050356298, 3.787271070168119e-05, 0.0004110265625876199, 0.001183122251487793, -0.00023213146903317366, 6.569325583836845e-07, -1.1085846848148315e-06, -0.00028412027445960826, -0.0004330380290839684, -2.9527692504489208e-05, -1.6696866414947128e-06, 1.1166917320400984e-05, 3.13430089840272e-05, 2.762390643095276e-05, 1.1391596377330986e-05, 1.2852052729724328e-06, 2.0288432165178264e-06, 1.4368556946304328e-06, 1.9192259244082526e-05, -3.8717799409426305e-05, 0.00024129380935446199, 2.879187893056531e-05, -1.1007565854275995e-06, 0.00010304967550065934, -0.0005203947097186371, -8.931137117585806e-05, -8.547021018807074e-06, -1.749443780891128e-05, -9.860473730978497e-05, 0.00027716035646348474, 5.9199779785908486e-05, 1.2712478715112893e-06, 6.038195941317549e-06, 2.713408214272773e-05, 6.029619170659485e-05, -6.253858133451887e-06, 4.097734120760802e-06, 1.274473797198079e-06, -3.71202491221076e-06, -2.4366689413374683e-06, -4.1839037935445655e-06, -1.3068669166530602e-05, -7.694514394991085e-06, -1.6046432221635902e-06]
    geometry_hash: "b69ab22d21a30be4"
    max_error: 0.0004391105729282252
    rms_error: 8.512992473974899e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "bifemlh_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 5
    coefficients: [0.42915588093385504, 0.05108336497841262, -0.009971954448056172, 0.0033690842660462116, 0.03037413230271132, 0.0004995062382617681, 0.010376440958232532, -0.0007016896756520195, 7.95920617118127e-05, 0.0002830161488794026, -5.970036839648322e-05, 4.440664332923702e-05, 0.00044357377800764085, -0.00010516139191306836, 0.003689306756912925, -0.002543841133758757, -0.00038403796892305344, -0.0008589939352153827, 0.00024329770851133048, -0.006720097859476568, 0.0022266783726929158, -0.0002627046040823682, 9.477537839670038e-05, -4.07939798835636e-05, 7.298472539975345e-05, 0.00026160523215795013, -0.0001324538257686392, -1.3486221499191887e-05, 4.052176493355244e-05, -2.0472574158847426e-05, 7.671301133379486e-06, -9.213787818162463e-05, 7.90921645578993e-05, -0.00024769601827361715, -0.0021536530207870155, 0.00011554811747200318, -0.0004983354107199778, 9.314745395741851e-05, -1.8329459912096854e-05, 0.00023527580334718905, -9.147506657378075e-05, 5.624302075786677e-05, -0.00019880126289290728, 6.392885296802504e-05, -0.00033646191237785445, -0.00031640035220268227, 0.00016738073435621713, -2.3376602391324862e-05, -0.00043266133243853876, 0.0002743472143899028, -1.78732724088957e-05, 1.911613567059573e-05, -8.623376884942004e-06, 0.0001842316664432804, 6.0270397307391845e-06, -1.2390999239947862e-05, 7.327307130132165e-06, -6.08446425000528e-06, 2.2526618312031178e-05, -7.355945208142778e-06, -5.630056124633644e-07, 2.6642104799806366e-06, -1.857165930703652e-06, 3.867472775045165e-05, -4.92035526132171e-06, -6.331417267155348e-06, 1.9603739738745376e-06, -0.0001719954923928099, -2.0435512933929484e-06, -7.162144353861047e-05, 2.9187595135877672e-05, 5.7634115437404364e-05, 1.4259709754149955e-05, -1.3705637650587078e-05, 0.0003241279162704448, -9.541501403399832e-05, 6.103322834505136e-06, 6.512950288389195e-06, -4.927212852577366e-06, 1.9189035035930675e-05, 5.4277346289915175e-05, -2.5533681765058105e-05, -2.1238935808290687e-05, 1.1368660665648042e-05, -1.9295695448665217e-06, -5.955058917247558e-06, 2.422848525546004e-05, -2.5453993937853068e-05, 4.230990979451438e-06, -3.7626623896482195e-05, 6.830602006561023e-05, -4.594914221538006e-05, 1.4442004075509949e-05, -1.528418758498934e-05, 4.9246009219183596e-06, -3.618740278532687e-07, -6.258651796799801e-05, 3.268652935696886e-05, -0.0006745235018143401, 2.375813100814974e-05, -1.179908934519201e-06, 8.840111665573101e-07, 4.649880165641894e-06, 1.160708703137129e-05, -7.295213591367431e-06, -2.9905863879387315e-06, 3.6766310633835876e-06, 2.221120896260179e-06, -4.0494739586730334e-06, 1.1673889596151226e-06, -1.9028298109902513e-07, 5.95943185752587e-06, -4.743182222905483e-06, 3.988700180045728e-05, 7.989040572044887e-07, -7.896034874427103e-07, 2.4498092238542685e-07, -4.055038995828396e-06, 8.642960226121001e-07, 2.2805486845253565e-06, 1.5685195334224498e-06, -6.935800321170828e-07, 4.499315075813354e-06, -1.5369162116668354e-05, 4.087791167155546e-06, -3.966737293385459e-05]
    geometry_hash: "ea1961dcf01140c8"
    max_error: 0.00036129523385064477
    rms_error: 4.471092240000707e-05
    switch_max_error: 0
    test_samples: 3016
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
  - muscle: "sar_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 4
    coefficients: [0.5084289582174587, -0.06053055317351814, 0.025944523206195363, 0.004768165323734343, 0.014986235820221913, -0.008183583062045178, 0.0005224179133885828, 0.0028236314787796085, 1.8091344508922067e-06, -0.0017595115548726015, -0.00030970886025084024, -1.8594321867005748e-06, -0.0007043918773477372, 3.5762212777170974e-06, -0.00355386914870437, 0.0023113843311073344, 0.00022835048159228422, -0.00129574463048995, 1.0329877085166454e-06, 0.007864706266477731, -0.0005073158157906386, -9.769332147630927e-08, 5.480255253461968e-05, -2.1275630918804232e-06, 1.7065835446636496e-06, -0.0005079927374306423, 2.6728275113217423e-05, 4.3117864702679983e-08, 0.0001362111115497821, -5.257773291256808e-06, 6.673506965338758e-07, -0.0001225871694187103, -2.3504313512167439e-07, -1.3367074135978305e-06, -0.0007820007090309207, 0.00028051104995891135, 3.4411408867211375e-05, -0.0002066252081925344, -3.0409508447873114e-06, 0.0013134997441272196, 2.2762562847479568e-05, -4.439599283276945e-06, 3.853825869691304e-05, 1.8527037673149716e-06, -3.268068975559636e-06, -0.00028097489352810445, -7.040347006965938e-05, -3.735405598599144e-06, -0.0007610505082118719, -2.674301082435029e-06, -8.513859300918005e-07, -7.37129932499255e-05, -5.239416997453514e-06, -3.7977545296119e-06, -3.759209695760907e-09, 9.620037742830782e-06, 9.450774800371296e-06, 1.8818196053108314e-07, 7.698677848992141e-05, 1.2143335114634895e-06, -9.377414483024762e-07, 9.506847747665734e-06, 5.776281480268602e-06, -3.8882011052181995e-06, 3.802495001709768e-07, 1.0994119833776965e-05, -3.18698312835813e-06, -1.1505577035363119e-06, -8.092319941808976e-07, 7.793332133368668e-05]
    geometry_hash: "996194c87b05c70b"
    max_error: 0.0005756395627010691
    rms_error: 0.00014006483518070313
    switch_max_error: 0
    test_samples: 3016
  - muscle: "add_mag2_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 4
    coefficients: [0.22656969983745404, 0.030424110627952743, -0.039575996913122635, 0.0010235358951241353, 0.007666339506020323, 0.010527742889081423, 0.002601510055653805, 0.00029842366855672054, 0.00037194764467559114, -0.0008345509731497494, -0.0020918808581245627, 0.002394906604852975, -0.0008780383874556951, -0.0029932714544661384, 6.575326412547992e-07, 3.09777423204747e-05, 0.0009176700133786098, 0.00016598460240182877, 7.362017927696944e-05, -2.5004080698803474e-05, -0.00012149703840414462, -0.0009514414466941967, -0.00010506706709178432, -0.0008224954467662355, -0.00034335712859948395, 7.568019249896362e-05, -0.0004883369487893326, -2.9951325469034036e-05, -0.00028099462338138217, -6.404233754262662e-05, 6.426743924723868e-05, 6.8958689160336406e-06, 0.00011177190690790104, -6.049298340243363e-06, 1.0188605416184973e-05]
    geometry_hash: "1e88f900c01affc8"
    max_error: 0.0004970438788119425
    rms_error: 0.00012929187677582975
    switch_max_error: 0
    test_samples: 3008
  - muscle: "tfl_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 6
    coefficients: [0.5044788091841578, -0.04704053371942855, 0.026572124640825076, -0.013881999411476342, -0.008164608873199556, -0.007746789979877933, -0.01387304420774335, -0.021544291225682244, -2.265129163749384e-06, -0.0011010431960301863, -0.0002358361524455732, 3.713270849927021e-07, 0.0037277883642115824, 2.3642507842287317e-06, -0.002080623426962616, 0.0010246864964197683, -0.00466128974278678, 0.0014947131613052085, 3.1064612419090393e-06, 0.0062801173721310334, 0.009200841396199094, -1.9953623152039606e-06, 0.0007650264312048057, 8.590888252949525e-07, 2.095839724498735e-06, -0.0003855348926172656, -0.00021747284102035483, -3.38212325259135e-06, -0.0011229917859220573, -1.9057859762938253e-06, -3.0944061766261017e-06, 0.0006170378707211937, -3.0074791502533916e-06, -1.540880413250388e-07, 1.451128670444691e-06, 0.00016512397015801204, -0.00017350623712251206, 0.0006684149736322317, 1.3163662209744886e-06, 0.00219717455908802, 0.0009851954246690713, -2.7948094204737817e-06, -0.0007607926485520574, 2.1964586394905782e-06, -1.6028341927204365e-06, -0.00022950091894884353, 8.141921618174171e-05, -8.449716782304675e-06, 0.003297743005955522, -2.1944305449167558e-05, 8.945669861961655e-07, 0.0009641363776181144, -7.841825120028787e-06, 1.1744474815046708e-05, 9.901433995912881e-07, -1.367609209257684e-05, -0.00011344673296215157, 5.15139637031883e-06, -0.00023812331628890422, 2.247102063388333e-06, -4.087330438574162e-06, 4.7468742891716236e-05, 3.850865472447957e-06, -6.6863864002100056e-06, 8.074923447154877e-07, -1.0076129349991562e-05, 5.614304502536713e-07, -7.018541415498741e-06, 1.4532289267171142e-06, 2.7402266618206953e-05, 2.3715799570208494e-05, -4.1980506671993615e-05, 0.00011380322178992594, 3.1530243777782907e-06, 0.00022354678061247684, -0.00032928077512025714, -3.232849718184453e-06, -3.923061426601902e-05, -1.000381576478715e-07, -9.559403880190729e-07, -4.69189438964505e-05, 0.0008590885724828806, -7.675873450080918e-06, 0.00162277117896687, -7.824706482685069e-06, 5.173376865557144e-06, -3.777079144481918e-05, -4.5115455102114025e-06, 6.345968800030414e-06, 3.138281429653846e-07, -6.442672899944734e-05, -0.0003024885377584975, 1.2075481364007257e-05, -0.00044710209453380245, -2.5267023345778866e-06, -6.401278410634976e-06, -0.00022562397771473973, -6.445739130368009e-07, -3.0968149086365927e-06, 4.855966229762804e-06, 8.271813252496755e-05, -3.749618449255829e-06, -1.975675006044231e-06, 6.6118111451876805e-06, 4.833984444354761e-06, 7.514786993710448e-06, 7.027993313567945e-06, 4.437769156907415e-06, -2.8972364628034885e-05, 3.112755120175058e-06, 1.6116115953052192e-06, -7.029289649268217e-05, 5.0938866223228445e-06, -6.894408098481269e-06, 1.1767122692384724e-06, -4.527926003295595e-06, -2.0089570002728056e-06, 1.5558404911625884e-07, -2.51207164734636e-06, -2.7362818182263787e-06, -6.623938442854795e-06, -3.517951730489471e-06, -3.037066376418729e-06, 3.264648643020791e-07, 9.01073327084048e-07, -5.2288731713198805e-06, 6.025753426116297e-06, -6.920846415479787e-06, 3.327274131044183e-05, 3.093602182028982e-06, 4.829028084843392e-05, -6.443902845811486e-05, -3.108881315692765e-07, 2.6995434335925944e-05, 4.378594151043639e-06, -3.3871838799299846e-06, 3.14452701321429e-05, 0.0004028720899139978, -5.98231897240402e-07, 0.0001694366313116554, -8.35608639782283e-06, 9.23575705891654e-06, -6.9657877178706e-05, -1.2279467511475175e-05, 1.1552117014815553e-06, 3.1618576212791466e-06, -5.5994880759738735e-05, -0.0002725426316771404, 9.489828413730146e-06, -0.000195323452551223, 4.053662057478303e-07, -1.2187943613447667e-05, 0.00020759426539654092, 3.22609256111837e-06, -1.0040151949940168e-05, 2.220721185435179e-06, 6.160847624623576e-05, -3.8040857591042094e-06, 2.0387312190203444e-06, 1.9069483274932368e-06, -3.832493890383046e-08, 1.44354610828552e-05, 1.632906804728667e-05, 2.3082094544663166e-06, -8.052929065441025e-05, 3.986315832406302e-07, 4.162323587519884e-06, -9.226207862603107e-05, 1.2606695119383103e-05, 4.088693920835125e-06, 2.018112034418614e-06, -0.00011231457550134108, 3.0203953407097716e-06, 3.8020831573982658e-06, 6.837482664745257e-06, 6.680673795067434e-07, -1.2104090560240816e-05, -4.712262843913123e-06, -2.7932843614743727e-06, 8.160585353222712e-06, 6.787327448298085e-06, 2.869581451223746e-07, 1.4176151835652457e-06, 7.54760024925463e-06, 3.117231370226604e-06, 1.5495500070990296e-05, 4.627067950655152e-06, 1.7371713930326567e-06, 9.24864691656858e-06, -6.938914314498419e-06, 2.615362554599863e-06, -2.9892662680672772e-06, -1.198819390236779e-05, 2.639067911006011e-06, 1.7581747437090508e-06, 6.675466596164368e-06, -5.160146165911513e-07, -1.575585221148836e-05, -4.1778741453837914e-06, -1.3072132662711353e-06, 1.5082017550767257e-06, -4.300093180310013e-06, 2.265262432953049e-06, -2.436993743014977e-06, 2.238085114630998e-06, 2.129602612720469e-06, -2.5635785218412526e-06, 8.649571895759856e-07, 5.956693228918606e-06, -4.6254858785497015e-05]
    geometry_hash: "30cb44200fcd62d3"
    max_error: 0.0006269265693157888
    rms_error: 0.00010026862533833196
    switch_max_error: 0
    test_samples: 3016
  - muscle: "pect_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 4
    coefficients: [0.09908951013092338, -0.014493271723717937, -0.024426035184969188, 0.0009229857511999914, 0.0031414021955573656, -0.007335076442685991, 0.004328068486445095, -0.0015392339382644111, -0.00029003201018651755, -0.001625383409500722, 0.0010102006650673132, 0.001660362572784942, 0.0011466401533069832, 0.00044462680556097307, 0.0001595589547050046, 5.094361886839521e-05, 0.0003307643008987941, -0.0004736495778561801, -0.00010982400314814393, -1.5950968889796662e-05, -2.4573223988290633e-05, 0.0006770446514722529, -0.00018352291916717107, -0.00030068719284242606, 0.0007967952951316133, 0.00014552276971924167, 0.0001235175175020059, -9.919000766796524e-06, 0.0002942346708358312, -7.833582346517586e-05, 3.847297274458064e-05, -5.704474334412726e-05, 0.00015574767805271158, 5.8167168879879094e-06, 1.5678574455307428e-05]
    geometry_hash: "e94d1f47e7cc2bb4"
    max_error: 0.00039985570776834845
    rms_error: 7.505809256428172e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "grac_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 6
    coefficients: [0.44288745409027314, 0.02086422767044293, -0.04013589460764807, 0.002457719188071439, 0.037017329070314665, 0.01052558359006148, 0.0036794451543516026, -0.0030151299297109806, 0.000928709943537393, 0.0024225709698798246, -0.0008658742609779367, -4.453698102188365e-06, 0.001011806117053716, -0.0010382109773356062, -0.0017446458572612008, -0.0013200834293968327, 0.0016767235920648817, 0.0003963093830619314, -0.0002167592938946288, -0.003120500870698498, 0.0009515352037959516, 2.471046145555768e-05, 0.0005003718577708367, 0.0002710333169996361, 0.0008249564388293938, 0.0009816765717351886, -0.0005929153751661189, 3.283823492565933e-05, -0.00010714147704838044, 0.0002084616044082963, -4.927878877702299e-05, -6.831595742999648e-05, -0.00012621730491297478, -0.0009109351287036897, -0.0022272204776072274, -0.00029318462979650015, -0.00029579958559556, 0.00017758658918199424, -3.0194007549705892e-05, -0.0012530232179082277, 0.0005588611122706574, -6.572527746226811e-05, -0.0001671889186012402, 2.4205666549515936e-05, -0.000145495849761986, -0.0002461145164245943, 0.00015732946276368802, -3.2983722052961366e-06, 0.00027345576523532013, -0.00029846609033118014, 8.74090925478541e-05, 8.387379681729115e-05, -0.00016540607352743286, 4.239380304712482e-05, -4.482079744565644e-05, 7.338348490424546e-06, -9.563710234279149e-06, -9.633668009312354e-06, -0.00010501020855777597, 0.0001726423989997234, 1.289452706489716e-06, 2.4406177308973486e-05, -9.636836027342387e-06, 0.00017462015050427374, 9.562333060807333e-06, -1.26888134010896e-05, 3.0514957271118645e-05, -5.617378621567825e-05, 4.4802742426417994e-05, 3.307465314268103e-05, 4.140500208814571e-05, -6.119423393869189e-05, -2.4799696018376703e-05, 1.2705172134917946e-05, 0.000222621333812957, -5.7759101026199146e-05, 9.881954340475634e-06, -2.6079969534118657e-05, -1.938824352809894e-05, -5.0480071274718174e-05, -9.974318637626412e-05, 5.102706490915296e-05, -1.7079866937841637e-06, 6.51399744486232e-05, -0.00015359589025205217, -1.2715496201756409e-05, -9.443617715156618e-06, 4.376864620590771e-05, 5.910581484642993e-05, 2.7934329135463054e-06, 2.3221926783254216e-05, -8.41561272330775e-06, 9.579392158457264e-06, 3.447929097541521e-05, -4.62563419595673e-05, -5.706121007463491e-06, -2.3802947120116367e-05, -2.4538843892942493e-05, -0.0002885705591427173, -4.825478032448873e-06, -6.567170204446216e-06, -6.411761366743794e-06, -0.00013688903579990182, 1.1064558493537634e-05, 5.0390538392291406e-05, -8.075236021642829e-06, 7.142936166801419e-06, -3.6156446716597676e-06, -1.206179583422193e-06, 6.989681089803265e-06, 3.7499244537779836e-06, 1.8743949755367522e-05, 5.372512658905646e-06, 0.0001353531986187846, -3.3508697680250955e-06, 4.426074606304502e-06, -4.201408028336178e-06, -7.86069126325736e-06, -1.5425277302903483e-06, -5.1096183891260485e-06, 5.729305321738393e-07, 2.2471672111512263e-06, 2.5049538670929246e-05, -2.0572444792821014e-06, -4.837691473087994e-05, -0.0002115513651301172, 3.172299150272804e-06, 1.4952080116522606e-05, -1.6277879971966523e-06, -1.4697186561707087e-06, 4.054963520679984e-05, -4.0046404816430454e-05, -3.449015086523058e-06, 6.460125975297362e-06, -3.1875534789752168e-06, 6.205149933687264e-06, 2.9930327227377813e-05, -1.8672323352252018e-05, -5.608687414133895e-06, -2.195926525239187e-05, 3.067908549618877e-05, -5.709308787272378e-06, -1.9169759670047173e-06, 1.0226093512875396e-05, -2.892375903926017e-06, 4.892245728164182e-06, 7.028474817417388e-06, -1.2553090873981862e-05, 3.957342630904453e-06, 1.8492610934474805e-05, -1.3739943912551274e-05, 4.827014360949213e-06, -1.1801415414832495e-05, 6.56906401057886e-06, -0.00011157245011103833, 1.7074733120970295e-06, 1.3025837890221012e-06, -3.893905822356823e-06, 2.668770692297184e-05, -5.752207609118532e-06, -1.9574403584313107e-05, 7.653958992118458e-06, -6.059241476286638e-06, 1.5910571025694576e-06, -3.0393096233328663e-06, 6.341164797115215e-06, -7.145418043436804e-06, -2.622909873227329e-06, -2.187696996771236e-06, -3.986384581504342e-05, -2.2500572827134945e-06, -5.142701639154245e-06, 5.8388093592413846e-06, -1.4435319035675489e-05, 4.1047550984151635e-06, 1.2086872926625573e-05, -4.156937384619367e-07, 3.777245578945303e-06, -2.6419584283706797e-06, 6.024892807785831e-06, 6.249900301497178e-05, 9.602084274521491e-05, -1.748588257387718e-06, 2.888986238771545e-06, -1.5965051490795603e-06, 2.171903181612101e-06, -3.1510882659431452e-06, 1.0770436365982914e-07, 9.17442464555307e-07, 2.2627494478181634e-06, -1.8963285515654297e-06, -5.263952029025512e-07, 4.700395054238503e-06, -2.442852455460611e-06, -1.8802931554972023e-06, -4.1547711742912695e-06, -3.3840848047413786e-06, 5.859854464656922e-06, 9.238560143834291e-08, -2.359039269383009e-06, 4.784815428617829e-06, 1.5174487669434988e-05, -1.220652584818049e-05, 5.146531320942454e-07, -2.643034912575084e-06, -1.669475760592972e-06, -2.674795909457566e-06, -2.0372109660184115e-05, -9.70387308771488e-05, -0.0001655420847390618]
    geometry_hash: "b4ff7dca127e8f3c"
    max_error: 0.00029374354176070483
    rms_error: 6.520763390176546e-05
    switch_max_error: 0.0035896777660191503
    test_samples: 1747
  - muscle: "glut_max1_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.21154520055126355, 0.031054514841018722, 0.015038892804191961, 0.0010495416390238475, -0.003981291104174439, 0.000730795782839492, -0.02235036290830134, -0.001807176079679999, 0.012118694070752611, 0.001710836505132542, -0.000797754641777565, -0.004542224828808847, 0.0032279029358697957, 1.72057633496683e-05, 0.002839456292710085, -0.005188579338038384, -0.00017125782699421024, -0.0001571753459029172, -0.0025050546763940394, -0.00029331684600092487, 8.774745316850238e-05, 0.0003596870355855957, 0.00026163361610026374, 0.0007828573970340523, -0.0044374596958315525, -0.00021037509333206105, -2.762973650907357e-05, -0.00042990686329809694, 0.0016923282259905035, 0.0009460203863116978, 1.739246045706355e-05, -0.0001373768079290477, -5.797793966651191e-05, -0.00025314868380649485, -2.1552060549449602e-05, -8.404149436454902e-06, 1.515266720688201e-05, -9.440957636080553e-05, -9.339551432334389e-05, 4.353795689050389e-05, 0.0003866797880911408, -4.520239315093472e-06, 0.0004362627816382602, 0.000593378029652891, -0.0004895098830045138, 2.1791458834041335e-06, -1.1723847956770256e-05, -0.00021649511381804283, -0.00018306428975615037, 6.03597667656782e-05, -8.325376751456982e-07, 1.0915372527683605e-05, 3.270673781193826e-05, 4.9365327688002315e-05, 8.604149927759789e-05, 1.746701622159982e-05, 3.538027284997437e-06, -2.3505161729920268e-06, 1.952922058336668e-05, -1.8902838451889413e-05, 0.0001189484626814653, -7.31505135519033e-05, 6.0742551324406095e-06, 4.880002188423269e-05, -0.0004760518752549092, 9.71928075696892e-05, -2.3047728240344645e-06, -1.92240853904501e-05, 1.586000629921681e-05, 0.00036744385928560736, 2.7496780940091124e-05, -1.4530196076870384e-06, 3.927725552944184e-06, 1.5972334452477044e-05, -6.33589097898204e-06, -0.00013923082178741615, -3.0538534203050744e-05, 5.027781991085248e-08, -1.373529446394947e-06, -2.485244960123931e-06, 7.849876649831939e-06, -9.872752439563169e-06, -1.5343482168329052e-05, -2.2752917913920712e-06]
    geometry_hash: "45d8200734ec09bb"
    max_error: 0.00044991830448681824
    rms_error: 8.069097090590194e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_max2_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.2297851681583107, 0.037516769245312685, 0.009215186696715503, 0.006882305549832872, -0.004000879761388363, 0.008145737705925051, -0.015000720178814946, -0.0014984229039241498, 0.005050213594812896, 0.0032927295404766273, -0.0009059950563124438, -0.003517820975395154, 0.0007819765232208338, -0.002875189050251701, 0.00920742846958978, -0.003228395447207885, -7.158627612548304e-05, -3.418214669065965e-05, -0.0006783469425401601, -0.0005244549625245089, 0.00013179728203485203, 0.00025356644509460396, 0.00029227924870172805, 0.0012854041444989583, -0.003094451814863206, -0.0005121626161623089, -4.6020548617025056e-05, -2.2374403299436882e-05, -0.001456318180515588, 0.0009906457863248042, -1.9458383974257708e-06, 5.211738827811444e-06, -9.152114328116487e-05, -0.00017439919361280197, -2.472885326667871e-05, -2.2045545209177406e-05, -2.7164295457482928e-05, -8.650138796826743e-05, -0.0001273517818657425, 1.8639692503899432e-06, 0.00020733073246911087, 3.7575643701053775e-05, -0.0004012089886055951, 0.0014066853696066317, -0.0002743784177872145, 2.730334298684678e-05, -0.00012640229851335825, 4.5873695376822726e-05, -0.0002749373788068901, 1.5149491738507038e-06, -2.1627694256324115e-06, 9.769205199420556e-06, -1.9439468859827236e-05, 5.552150401561855e-05, -1.6783559959886465e-05, 2.662741729997988e-05, 5.788527700430884e-06, 4.685025109107141e-06, 2.9489453664016328e-05, 1.6080696190558143e-05, 4.089646029941914e-05, -2.1448006577947658e-05, -4.021903926976262e-05, 0.00032611441354402386, -0.000451690640192794, 2.351886084440913e-06, -1.9542036641077264e-05, 0.00010630035951955023, -0.00014177006885933346, 8.145605833269015e-05, 6.64433794461544e-05, 3.642402368670132e-06, -1.4706996465662355e-05, 6.186417484739332e-05, -4.784464272378139e-05, 8.309936151667024e-05, -4.2467925254305944e-05, -1.4713292119115946e-07, -2.3961571040523812e-06, 2.7259411641151544e-06, 1.3203843106876533e-06, -7.737530511525891e-06, 1.5284601118120302e-05, -6.2413223690512565e-06]
    geometry_hash: "2c907644c18329db"
    max_error: 0.00041689020928634135
    rms_error: 8.229492428270519e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_max3_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 7
    coefficients: [0.274489726337112, 0.05627199641489717, -0.024071994204126246, 0.011819677069216415, -0.0032310407502027945, 0.02186588196093834, -0.007012899746120069, -0.0019833033670120506, 0.002886710942634732, 0.0014818978071830552, -0.0017994995375906207, -0.004951363742219146, -2.0126974630060692e-05, -0.004362785606800522, 0.00432041676534815, -0.0004496612163661188, 0.0006273351485807052, -0.0009330505928753041, 0.0004426457272344023, -0.00042719251102368676, 0.0002548427771745705, 0.00037954368215867686, 0.00018718700886383196, 0.00010124314436799642, -1.8082257108691868e-05, -0.0005573060800978143, -0.0008884263945352646, 0.0013013216425504348, -0.0014805638620399716, 0.00032147599762594593, 0.00013154715973500244, -0.000286450396592655, 0.00033197739795106556, -0.00019942144843916506, 1.1720561394139084e-06, -4.160240139767105e-05, 2.9992449270659016e-05, -4.846461553784457e-05, 0.0004680284182251272, -0.0004160192429998435, 9.663628864488359e-05, 0.0003743294484244549, -0.0005628948394667089, 0.00038879570512889987, -2.3929148988049478e-05, -0.000201420373218383, 0.00043623910082791426, -0.0004930187794085665, 7.193042862484633e-05, -2.373736002978712e-05, 2.583670512638324e-05, -8.021287913878254e-05, 8.545258228608504e-05, -2.3421577875433213e-05, 8.57670661376354e-06, 7.928063513864372e-06, 1.1189677129240873e-05, -4.12582995215372e-05, 1.259706706761593e-05, -0.0001574697719990258, 8.808497222355811e-05, -1.0880408830987618e-05, -7.634083536434533e-05, 8.441097672378272e-05, -3.055075715640317e-06, -5.357367161556846e-06, 0.00013389673350541073, -0.00028337834500245134, 0.00025994844219198753, -9.726639533521088e-05, 2.2026785629853902e-05, -4.6475762417754985e-05, 0.00014574054426768287, -0.000143714355800726, 5.3934107658817864e-05, 6.571146752922097e-06, -9.188484088369634e-06, 1.8540830827169742e-06, -1.4435166335461948e-05, 1.4379792806754363e-05, -2.054723722982487e-06, -7.923000264246065e-06, 8.760492328998352e-06, -1.678230961978885e-06, -3.432871161782344e-06, 1.843250937846255e-05, -3.4022868786572714e-06, 3.820697072246653e-05, -9.053635444141636e-06, 2.8643174921999364e-06, -1.0101262061471582e-05, 2.3657403939163796e-05, -2.537213778168046e-05, 1.5023447369268962e-06, -7.136680954711642e-05, 0.00014089346715942535, -0.00011983453458307735, 5.393230046144483e-05, -6.169610482029974e-06, 3.7792936259933954e-05, -0.00011173660460686254, 0.0001069483101673789, -4.468165615390765e-05, 6.246941429344055e-06, 2.291791558958752e-06, -6.531056356862241e-06, 3.113417263938394e-05, -3.0428445261977605e-05, 7.557400314284671e-06, 1.2924447303437398e-05, -1.1390546866681175e-05, 1.8609419718278728e-06, -2.112496296794815e-06, 2.2100265077885806e-06, -1.403524993743185e-06, 4.665987289126868e-06, -6.186719186079204e-06, 5.0223370590458304e-06, -1.3642043955500085e-06, -6.935441692227046e-07]
    geometry_hash: "456e3b604a420548"
    max_error: 0.00032306835117723587
    rms_error: 5.0436255165855936e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "iliacus_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 14
    coefficients: [0.18915521630645693, -0.03754229145435225, -0.006964307250287911, -0.002787310946739628, -0.0007003583339261272, -0.007298977945173816, 1.436377184195274e-05, 0.003363567359291485, 2.3624976255574796e-05, 4.8819532759429944e-05, 0.0016038952628148774, -0.00040709325341958135, 0.00044585654432151414, 0.004067581609711443, 8.079150669987222e-05, -7.352774337200348e-05, 0.0007351903757431067, 0.0003091193710356356, 0.0003182674121716104, 7.845910464149626e-05, 0.0007374495610561307, -0.0008776388374254808, 0.00011380605127719275, 0.0001122747657077315, 7.313349362939405e-06, 6.547800701875662e-06, 0.001051751020937271, 0.0003898051357121486, 0.00038378710948644553, -4.339597128320326e-07, -5.9508597383932306e-05, 9.470049694442658e-05, 7.360042693236629e-05, 1.0658821069540019e-05, 2.7735578495911056e-06, -0.00017220752867327317, -0.0006718678322223058, 0.00013518378238504898, 0.000527118337205896, 5.962145150074226e-05, -3.3868619267339205e-06, 0.0004539227475731417, 6.60702785589192e-05, 1.4362524401788861e-05, -1.1272487418558309e-05, -6.355424189190633e-05, 0.00014934231276902122, 0.00010177157250814614, 9.569942448882679e-06, 1.954713836931648e-06, -9.462746445092684e-05, -2.1657402193229383e-05, -2.5814354382310566e-05, -5.478978086196216e-06, -7.188793481700176e-06, 1.2048293801565738e-06, -0.0004070195603520075, 0.00033263290793899186, 6.251201490534732e-05, 0.000413768716042045, 2.5358690497737476e-05, -7.149415333079336e-06, 0.00027009435759607734, 5.097924045046626e-05, 5.512978908449346e-05, -2.547657278902298e-06, 1.6821126110487684e-05, 7.596125724626239e-05, 3.7732211623074605e-05, -6.911129806490531e-07, -2.846665141561075e-06, -0.00015799194572675048, -3.0129945864068488e-05, -2.931618770744737e-05, -1.2787323026759264e-06, -7.483556256154905e-06, 1.8682198457353917e-06, -2.342908626647142e-05, -3.0342225259504827e-05, -1.7331646659225713e-05, -6.702783652142692e-06, -9.930542576455016e-07, 1.9535973876018298e-07, 2.2059920763246736e-08, 4.290504481427738e-05, 0.0005322277711135127, -2.6922858422910853e-05, -0.000201321254900695, 1.181876399160706e-05, 6.304457341750208e-06, 0.00017709943598330236, 5.1635964366074446e-05, 4.131919437093952e-05, -4.72928544553661e-06, 1.1955259811934013e-05, 3.5133900735656123e-05, 2.4765915943041693e-05, -7.889273087007872e-07, -3.893105674298512e-06, -0.00010076320700125858, -1.2873835597440394e-05, -9.199359742884937e-06, 8.192331267488762e-06, 1.8864447414987004e-06, -3.1693227445943412e-06, -4.8186041263885296e-05, -5.5555104780052384e-05, -3.543820622393256e-05, -1.034171313412174e-05, -2.207330340875419e-07, -2.879660481439332e-06, -3.2225297923388525e-07, 6.1273753241311705e-06, -9.019413606640483e-06, -6.072786610870938e-06, 1.3197404341487335e-06, -4.899339893052155e-06, 4.362291465552269e-07, -1.4254066417192294e-06, 1.7352576879117855e-06, 0.00029514202711119, -2.933567278314381e-05, -2.8080017031068022e-05, -0.00031916033868655165, 1.3315451416624211e-05, 9.094945875480149e-06, 6.150414916074636e-06, -1.8865002198881312e-05, -1.931520500944096e-05, 1.592251147251695e-06, 6.629454785889412e-06, 1.3815583293560837e-05, 1.2998131237459198e-05, -2.5507113101779346e-07, -8.488777918359675e-07, -6.162488701144913e-05, 2.4591349626038264e-06, -8.071220683841883e-06, -4.484173773931161e-06, 5.074400390381479e-06, -2.0655174161338568e-07, -4.0878978061860096e-05, -3.9728135605130474e-05, -1.7488879672825416e-05, -4.54032832048596e-06, -5.35365820974429e-06, 1.6074392875015944e-06, -1.2575890472926747e-06, 1.2898991320783964e-05, -1.7385649369912508e-05, -1.2486578860648497e-05, 1.9688500353557837e-07, -2.304333092106261e-06, -1.1491157138512976e-06, -3.4805628610099654e-06, 6.979821787698714e-07, 1.256995473175289e-05, 7.95730173196524e-06, 2.181512825616664e-06, -2.8213872309606136e-06, 5.779765127097591e-06, -2.012010035044237e-06, 3.4505605221963234e-06, -1.803743088198789e-06, 2.270677237501194e-06, 6.237451714153905e-05, -0.00033350708101591466, 1.5164615162817005e-05, 2.3925887428442884e-05, 6.301067894469931e-06, -3.0789148134223976e-07, -7.434133935360468e-05, -4.704905965154337e-05, -2.5133128688237595e-05, 2.563937096147559e-06, 1.705941147262197e-05, -4.653740758871907e-06, 4.747074332152312e-07, -4.176340903962894e-06, -1.4075593149119952e-06, -3.970235029022758e-05, 7.123857113144888e-06, -1.4268721741822033e-06, -3.887492131200685e-06, 4.130651090427193e-07, 1.7023580688812884e-06, -2.564507761692398e-05, -2.9827012193428532e-05, -1.1947152222792513e-05, 3.1897628678521673e-06, -4.4773037652640035e-06, 4.530310657525063e-08, -5.605024335516922e-07, 8.04631474577014e-06, -1.1818784377829926e-05, -1.0898137009523333e-05, -1.361073577063269e-06, 7.324029442739629e-07, -7.420360244996524e-06, 3.519751123239546e-06, -3.697221641824362e-06, 1.5644692735588207e-05, 7.506519247744918e-06, 7.07184952792955e-06, -2.507448344833734e-06, 1.9434988647584712e-06, 2.178285779308979e-06, -1.1499689810359106e-06, 2.3847821600807795e-06, 1.0837673214213108e-06, 1.2191009029073542e-06, 1.1378564434626362e-05, 6.0377069456973715e-06, 7.780887449236509e-06, -1.1542712894604308e-06, 2.4787757138203245e-06, -5.112789264848204e-06, -1.0660411412803746e-07, -5.459979336445824e-06, -2.6518142447071503e-07, -0.00017053085560558634, -7.143271427433476e-05, 2.305687956201343e-05, 0.00020650510618587466, -4.448154904881682e-06, -2.433993924640193e-06, -1.9514754299483053e-05, -4.6034407510133975e-06, 2.1287478014923325e-06, 1.9780044137358584e-07, 1.4320441072629707e-05, -1.4551796859466702e-05, -8.497244602048045e-06, 5.5262127627946777e-08, 2.089236047705328e-06, -1.388259078340353e-05, 5.523716899480433e-08, -3.253787922647177e-06, 5.299934434258856e-06, -5.3767011314613565e-06, -4.180631876866706e-06, -1.8493021623365185e-05, -1.795649133954855e-05, -1.358445635191178e-05, 1.0236508956537228e-06, -4.411358100182219e-06, -1.2840168636931707e-06, -4.702263568954592e-06, 3.066810228550439e-06, -4.912101783494123e-06, -5.413931086563508e-06, -6.531200114892818e-06, -1.1380546955275093e-06, -1.1674296935492323e-06, 4.852175377630481e-06, 3.271782357860336e-07, 1.0686181248477334e-05, 4.57688690597157e-06, 5.582309014840787e-06, 6.809037857239668e-06, 2.7123732003335983e-06, 5.450636877290352e-06, -5.8615774024504275e-06, 4.370692955725447e-06, -4.174720777639527e-06, 4.100395701731474e-06, 1.6798488796385292e-05, 3.434424885961016e-06, 9.05326301725843e-06, 1.1057243116496807e-06, 6.695177145184943e-07, 7.990842046002154e-07, -2.6913523655221197e-06, -7.7114199849098e-06, -2.539359535606634e-06, 1.8368330683333558e-06, -7.74985646186167e-06, -2.330896383266084e-06, -4.042831110783078e-06, 1.3567046846267808e-06, -1.7104619346356355e-06, 2.518176429736221e-06, -1.894105287372743e-06, 1.2025771024848111e-05, 2.398876813115014e-06, -7.700573468837618e-07, -8.571929368031537e-05, 0.00018938965565357368, -4.7859132792713646e-06, 4.117788108761961e-05, -3.3042226202007485e-06, 1.529225936350438e-06, 3.9038773659694625e-05, 2.382936754535295e-05, 1.1273447425465427e-05, -3.6397844971163446e-07, 5.972888943384518e-07, -1.2460000205717389e-05, -4.562639685203755e-06, -1.2976919272453413e-06, -6.427333226700939e-07, 4.75267216557746e-06, -4.4842333124009955e-06, -2.762267567239701e-06, 1.693229834840458e-07, -6.892040664451368e-07, -3.6771051639909135e-06, -9.772074513041722e-06, -8.422486259436305e-06, 1.087888786468908e-06, -3.4457002653142085e-06, 6.358700913163644e-06, 6.698586603151983e-06, -1.3442260702441048e-06, 1.5983192570967859e-06, -1.763759861314656e-06, -3.774155404658435e-07, -6.281784061666802e-06, 3.350858568022466e-06, 5.142981000820292e-06, 9.492323234500297e-06, -1.9258673707156113e-07, 1.2437670013088491e-05, 6.323408650294575e-06, 1.5975759950553602e-06, 8.587494838960592e-06, 1.2437578851516584e-06, 2.852411590144411e-07, -5.138602058851692e-06, 1.1016639183194334e-06, 1.8261920407966037e-06, 6.0103617551458705e-06, 6.560726224718897e-06, 1.1733799091605383e-06, -6.641414826700643e-06, -2.4856645828800908e-06, -5.462927257186351e-06, 7.034932366219682e-06, 3.6583173354949833e-06, 1.6046762468383732e-06, -7.536767947111399e-07, -1.942405238280588e-06, -1.7422059209520251e-06, -4.955183283587714e-06, 1.5536676500904227e-07, 2.707045210444608e-06, -3.0250357569068584e-06, -1.3610816322658867e-06, 2.447939463202261e-07, 4.015337386240985e-06, -3.995726912320184e-06, -1.8574063087706242e-06, -1.5912896651727918e-06, 3.6624739275037657e-06, -2.8978652442097987e-07, 6.399826846795017e-06, -1.5408881621846176e-06, 1.7442914361974508e-06, -3.3519851100792863e-06, 4.450272997156073e-06, -1.9395348789004982e-05, 2.2366579909699827e-06, -1.2496840516384284e-06, -7.324157809162898e-07, 8.278392574826568e-05, 9.970408216288417e-05, -1.4255974693305542e-05, -0.0001189605231713035, -3.105812644553493e-06, 2.1127744906796693e-06, 1.572246765183006e-05, 3.063728683236293e-06, 1.6321574305366203e-06, -9.936261036487947e-07, -4.188365393588266e-06, 3.910698390759868e-06, 9.109103018969022e-06, -3.473636126016847e-06, -1.5882043801045248e-06, 3.0719682486177386e-06, -1.77034495337199e-06, 7.237378172216576e-07, -4.4035827631941975e-06, 1.8890872578704349e-06, 4.751432492134577e-06, -6.214696138464961e-06, 5.594868361067994e-06, 4.999700755633206e-06, 3.076238504720566e-06, 1.7247181714751352e-07, 5.347506285879462e-06, 4.884850548507046e-06, 1.8926762424415808e-06, -5.5877434362790824e-06, -2.197004422496209e-06, 3.4870384586920947e-06, -4.506859368817625e-06, -9.243607147468247e-07, -1.6224292461170203e-06, 5.407690968236678e-06, 1.096386972384536e-05, 4.4224707202221235e-06, -2.3816564259492506e-06, 2.9768614817955e-07, -1.6281879600081488e-06, -1.7272766914969597e-06, -1.93529590919497e-06, -6.687362952620412e-07, 2.3329415841843624e-06, -3.2165153565821996e-10, 6.889344149664841e-06, 4.020992780889173e-06, -6.883440060589289e-06, -2.568235781528405e-06, -3.1215061852307394e-06, 3.859002211516568e-06, -8.629740437982073e-07, -6.930622361744387e-07, 1.4969531828946762e-06, -7.752247796458033e-06, -1.1033268925914537e-06, 4.698639599911271e-06, 1.0922754347754034e-05, -1.8333325110287578e-06, 3.3619714649041996e-06, -1.22670824971278e-06, 8.378651504873633e-06, -1.5670674122579228e-05, 5.442540507377501e-07, -8.705830782906013e-07, -4.268324585799564e-06, 3.966235328717422e-06, 9.70286298808148e-06, 1.6689209414008e-07, 5.049894868931919e-06, 4.171777437144383e-06, -2.758968748625707e-07, -6.601257743683845e-07, -4.4515555640938445e-06, -1.7899563854657674e-06, -4.907685309640813e-07, -1.6591362644614326e-06, 7.301924616589873e-08, 2.5649258830920515e-07, -8.38612603737309e-06, -1.4579037335303338e-06, 2.453701796583649e-06, -2.2504011871458623e-06, 2.0841377547082396e-07, -5.905139380153603e-06, 1.6831967688810405e-05, 6.524392893246127e-07, -1.2708248757066062e-06, -3.28333551008447e-07, -9.059132468505477e-07, 7.745803586832092e-05, -9.2726137161767e-05, -5.022958439724391e-06, -5.970175241527817e-05, -1.0566644387739122e-07, 1.927521394534651e-06, -2.4788930733214187e-05, -9.108185713032158e-06, -4.659342978399587e-06, -1.988624348814736e-06, -1.2330169100764553e-06, 5.218638423533419e-06, 3.065567368704214e-06, 5.19130848780146e-06, 7.022306841168935e-07, -8.486489116334636e-06, -1.4389985061620882e-06, -5.284435822380399e-06, -1.8006887459425322e-06, -6.1504021485155265e-06, 2.5806336777429885e-06, 9.991430812294555e-07, 4.31261728436163e-06, 2.4273935606389082e-06, -2.7258771229943615e-06, 3.558519519851006e-06, -8.161310272843749e-06, -8.114594370260173e-07, -7.843356780020315e-07, -2.4407384104120574e-06, -5.015671629587257e-06, 1.6050977621495278e-06, -4.363797897125092e-06, -9.196713192730243e-06, -2.3538745472836328e-07, -9.471867338005983e-07, 2.5133766856199764e-06, 1.0946625222266972e-06, -3.919342379503282e-06, -5.714916231399092e-06, 1.1759090526449436e-06, 2.59993010168327e-06, -3.47998995776479e-06, -5.589567932625489e-06, -2.103102807623334e-06, -5.914287200965098e-07, 1.087107469897523e-05, 5.350248206285707e-06, 3.7810740622353403e-06, 7.88677408761129e-07, 5.099061568721309e-08, -2.561782868966773e-06, 3.4267780156504543e-06, -1.8441628307053014e-06, 2.2214536734433977e-08, -2.072564278362238e-07, 2.2947762206121843e-06, -6.897867713966629e-07, 8.96727446979241e-06, 3.0156103982810436e-06, -1.1858021103264045e-06, 3.207360027191099e-06, 3.0701546222091974e-06, -2.8644467564050866e-06, -1.2669664483089707e-06, 2.538831329225947e-07, -7.728791995786424e-07, -3.043074571723829e-06, -8.800828249010224e-06, -4.868542186465221e-06, -1.2212292085560802e-06, -6.3166978242036764e-06, 2.20945024051537e-06, -2.9187786179620517e-06, 5.6064465379425765e-06, 4.1579491518769047e-07, 1.0925395467869794e-06, 3.704976650551742e-06, -7.08151626246729e-07, -5.3734945567962055e-06, -2.6721412065189093e-06, 1.9189253888951912e-07, -2.8265489222735452e-06, -6.271291551931942e-07, -1.053023572052927e-06, -1.3371618178873057e-06, 8.290298310862245e-07, 5.922387995757412e-06, -3.1452245958214084e-06, -1.099396736412588e-06, -2.6130884483452435e-06, 2.1817414020943216e-06, 1.3358012035062752e-06, 5.57625651001716e-06, 2.8922571091527427e-07, 9.730335471102332e-07, 1.472393745771918e-06, -1.5738030931759893e-06, 2.000407545486576e-06, -1.822036693167969e-06, -9.736190632474495e-06, -6.759512254459195e-07, 1.4625637693719865e-06, 1.367970864366581e-06, 1.5177987786873108e-06, -2.940920911045146e-05, -8.928861869125211e-05, 9.898381297058708e-06, 5.717930049581646e-05, -1.349155202700973e-06, -1.6729517344540527e-07, -2.0071691177355582e-05, -8.283100862683018e-06, -2.1749814851297663e-06, 2.474292473924709e-07, 5.473193963270619e-06, -1.027677870675038e-05, -4.000542480082459e-06, -1.3956600136535017e-06, 1.3842616856888149e-06, -3.6531456008210926e-06, -1.2840586238791754e-06, 5.354540509846567e-07, -2.9699550236978378e-06, -2.7773254798601074e-08, -1.7708155839727025e-06, 3.5271755146328787e-06, 9.117463472293785e-07, -3.262062227621061e-06, 7.886817390899671e-06, 4.337640351481931e-06, -1.170351142192876e-05, -1.420514986300469e-06, 1.6722715377116835e-06, -2.8709337277608956e-06, -4.548404903017699e-06, -4.5087596506467485e-06, -6.147329111110129e-06, 4.206126411880403e-06, -8.336306406834429e-07, 1.2408412795468641e-06, 5.1997543394821515e-08, 2.268429374053028e-06, 2.7246577260440323e-06, 2.5729450806755605e-06, -2.9798985122634025e-07, -9.489848983022353e-08, -2.683448693592641e-06, -8.667135826827248e-07, 1.067713370022161e-06, 1.7342353370959134e-06, 9.099790777719057e-06, -2.771488955724379e-06, 9.912364993028229e-06, -4.273092758057024e-06, -1.8538947200873763e-07, 6.685423664636906e-06, 3.0244778549522136e-06, 2.580553985988509e-07, -5.158549249372875e-06, 1.1158828601124712e-06, -6.138437130494798e-06, -3.086345935430602e-06, -4.601839573836338e-06, 5.78050641217112e-06, 1.4423248337377144e-06, 2.571674737262307e-06, -8.183503779411792e-06, 4.1434355252494665e-06, -5.088847763016942e-06, 1.5391795245731822e-07, -2.0438438657646217e-06, -5.740999022315207e-07, 3.799496821175289e-06, -8.088516387533207e-06, -4.73824780265104e-06, -6.35755215254497e-06, -3.897964271244214e-06, 1.5294130620193643e-07, 7.5970987403258635e-06, 2.3938416272383603e-06, -4.524371530782212e-06, 3.155622154604236e-06, 1.0759040315715347e-06, -3.1571285223711704e-06, 3.531491277562607e-06, 5.8451619362300384e-06, 1.7549575034266175e-06, 2.035433306233918e-06, -4.333898235418446e-06, 7.090189678128276e-06, -7.904378239200187e-06, -1.562781870569722e-05, 1.1900391146785103e-06, 2.296553361658611e-07, -2.1055335957781485e-07, 2.3052184360830316e-06, -9.85711797509016e-07, -1.6827396186122275e-06, 4.991791024619207e-07, 3.252665690983658e-07, 3.0158970892041677e-06, 4.4838141889727584e-06, 4.318813700740924e-06, -7.346144748028091e-06, -1.8668355775303627e-06, 4.187180461871112e-06, 3.6933961289504637e-06, -9.448230239463077e-07, 6.296361333806373e-07, -3.1500151406574744e-06, 2.544353464886228e-07, -1.8938249420444835e-06, -2.960135440622929e-06, 3.004734976446918e-07, 2.5363995926610524e-07, 2.335169913517597e-06, -5.323812710026755e-10, -5.3049987549334485e-06, 1.95397920518728e-05, -1.3957089699690405e-06, -2.5996092606449955e-06, -1.1572955352151251e-06, -4.133024406869048e-06, -1.3519178142265444e-06]
    geometry_hash: "dda4c1fda87ddbb1"
    max_error: 0.0003756237731031564
    rms_error: 6.50743622246714e-05
    switch_max_error: 0.010363406119497126
    test_samples: 2055
  - muscle: "psoas_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 12
    coefficients: [0.24383753107721706, -0.036243128526598445, -0.00861624265149439, -0.0020267039875186154, -0.0005468427742411757, -0.010006886957238425, -8.23934497205254e-05, 0.003080332906740598, 4.6157022549716514e-05, 5.928427151626872e-05, 0.0014457291897932432, -0.0015297084589076337, 0.0003197924713384267, 0.0035828397981481188, 5.346555350409249e-05, -9.109349312194626e-05, 0.0009386858367395371, 0.00025806441460088576, 0.00024014568060026976, 5.579542904704371e-05, 0.0006157497399656103, -0.00042417258079099397, 9.978154274689308e-05, -0.00017169623538499613, -4.905722178744978e-05, -1.587941691339722e-05, 0.0013901790448042448, 0.00032710423552255826, 0.0002872303615686047, 3.594122522069088e-06, 7.868181497449443e-05, 0.00011679040407244397, 6.92434280075025e-05, 6.724723363124219e-06, -5.429429558408689e-07, -0.00011992496772379195, -0.0002215099781377993, 9.869913478315593e-05, 0.0004114794592912956, 8.867401226494051e-05, 4.16496558436853e-06, 0.0006407357599783587, 6.697592877663868e-05, 1.669618602592645e-05, -9.072046954567217e-06, 0.00019095382353426696, 0.0001882306116375398, 0.0001103777683115001, 5.356971439124504e-06, 1.6794474588873493e-06, -7.640575586412534e-05, 8.791806213529829e-06, -3.6247230942395514e-06, -6.661737191221084e-06, -1.835126327120995e-06, 4.09833724249776e-06, -0.00031269983069309336, 0.00013817838852206923, 4.1074553441238266e-05, 0.00040529144875496787, 6.556558930284006e-05, -1.7553449754030807e-06, 0.0003210348295046914, 4.8830525671204806e-05, 4.1526602990240254e-05, -5.046520946897947e-06, 0.00020225721618001905, 0.00011321244535898995, 4.973446688666821e-05, 1.103291914370845e-06, -1.0697421836964912e-06, -0.00012529381266545577, 1.799467655416406e-05, -5.543157021065827e-06, -4.1116613830780254e-06, -6.770723617601422e-06, 8.238769629276151e-07, -5.9751904948484046e-05, -2.7703248658749318e-05, -1.7053418310142358e-05, -2.356082928181388e-06, -2.366336264986652e-06, -1.6466941843216696e-06, -2.5318422241747354e-07, 3.648581858719697e-05, 0.00021320354078666455, -1.985543512822971e-05, -0.00019254179341316743, 8.195403256983644e-06, 1.439698987709398e-06, 0.00018874706882003858, 5.602316046483498e-05, 3.2481170831869656e-05, -3.592798838250713e-06, 0.00012039923282050509, 5.51342531634318e-05, 1.833923064588403e-05, -4.5586016162865325e-07, 1.6325161005218337e-06, -6.799054283297965e-05, 2.6033131448699313e-05, 8.295400782694398e-06, 5.4420477684978955e-06, 2.0321224330046799e-07, -1.6280400331814291e-06, -0.00011144976138463115, -4.864984026640845e-05, -3.052081930810704e-05, -1.0187408424894202e-05, -3.9636137734426555e-06, -9.474413550506602e-07, 1.451104013214707e-06, -1.682616294869526e-05, -2.1572668689845015e-05, -1.058424152021361e-05, -3.805455404957644e-06, -6.686457316283853e-07, 5.323406614340043e-06, -1.6250514321334315e-06, 2.0455526225641246e-06, 0.00023402990872951136, 9.072960881873498e-06, -1.44394690659589e-05, -0.0003243840282017925, -5.896918738063955e-06, 3.1306108747203613e-06, 2.895974627311103e-05, -9.124081384466858e-06, -1.1631762495936678e-05, 5.744355570419959e-07, 5.228316433078087e-05, 2.256532832416183e-05, 1.3608169326749642e-05, -3.1953913556211483e-06, -1.3242921080734385e-06, -3.42551077783629e-05, 2.1043211281864568e-05, 3.0191784576776733e-06, -5.940732945393232e-06, 1.6683599878934698e-06, 3.050997165474781e-06, -9.216852626331781e-05, -3.5482327908515896e-05, -2.312568684216184e-05, -6.6403968554359375e-06, -5.508516693079283e-06, -2.3869445861867777e-06, 3.5983268014293475e-06, -3.3244720077806466e-05, -4.487059092686367e-05, -1.715879237189088e-05, -1.4882118210145624e-06, 8.448076340898769e-07, -3.465269106081195e-06, -1.4846811465053381e-06, -3.126684135872164e-07, 9.08226365711734e-06, -9.25781822382733e-07, -6.437902167317529e-06, -1.698956403700491e-06, -7.082434235186177e-07, -3.724028271020511e-06, -1.417752232653851e-06, -1.983870573157014e-06, -1.4485662392417072e-06, 4.748905515503164e-05, -0.00011229147841249651, 1.551986114619007e-05, 2.6468851206815772e-05, 1.3190428216145781e-05, -1.1074361763461774e-06, -5.8507461784628976e-05, -4.0991441074007146e-05, -1.4720285256647992e-05, 2.6518213784948053e-06, 3.543452203261936e-05, 1.0120493361952877e-05, -7.031802797326972e-06, -8.3824144550907e-07, -1.7288638630866171e-06, -1.9894019503371736e-05, 1.2488477954699688e-05, 1.598226887928638e-06, -4.634670195587581e-06, 2.059911723098752e-06, 4.863721359985253e-06, -6.328861435011923e-05, -2.014759629851189e-05, -8.864681058999532e-06, 3.6415686124620587e-06, -3.654077821552402e-06, -1.3109964346837496e-06, 1.4884974859174613e-06, -3.337762151289151e-05, -4.0188648228259667e-05, -1.9767776777113134e-05, -2.2255125794948245e-06, -1.938633123458902e-06, -6.213435008210112e-06, -2.334028502295176e-06, 2.5322064079960464e-07, 1.3064631195770512e-05, -7.37116365364322e-06, -5.37483345126582e-06, -4.046348933894798e-06, 4.490942073316682e-06, -1.851206899948229e-06, 2.9067135755565628e-06, -1.5798197020358733e-06, -1.3171940083586718e-06, 1.3423186250709276e-05, 6.739873724779584e-06, 1.1114082738558537e-05, 2.4390312200005366e-06, 2.967208189709301e-06, 5.262484203040316e-06, -6.13603578174491e-06, -2.539254102518735e-06, 2.2566563951617088e-07, -5.27766019222747e-07, -0.000136248537300682, -2.5985628372094154e-05, 1.4796760134100875e-05, 0.00020941992700939356, 1.9810360423798776e-05, -3.856434684388519e-06, -2.1921559411225258e-05, -4.029920725163213e-06, 2.385979680046291e-06, -2.4746425056565885e-06, 2.333847140469982e-05, -4.777674909196696e-06, -4.354174292251041e-06, -2.0979242229118253e-06, -1.3122497217405113e-06, -3.382170233217276e-06, -3.824098854608365e-06, 2.203777371658772e-06, 4.632200671894469e-06, -2.5690104702465137e-06, -2.550226579123171e-06, -3.504920345694006e-05, -1.2622533094385562e-05, -1.1236696623006286e-05, -7.209912486971712e-06, 9.613357062009646e-07, 1.8311424323874563e-06, -3.397533842569373e-06, -2.5190819086568842e-05, -2.0856296844076627e-05, -1.0668522608558881e-05, -6.879061032073783e-06, -1.147749410708243e-06, -1.643627163713018e-06, 8.767726210348364e-06, -3.7242134583584976e-06, 3.349719540902555e-06, -1.5108053664708153e-05, -7.293905374621511e-07, 3.529949288740188e-06, -4.374971467169311e-06, 2.2131939162759282e-07, -2.500578382030973e-06, 5.44596545298948e-07, -7.437689021073489e-07, 1.8862615774080712e-05, 8.904117059210759e-06, 4.799808962801815e-06, 6.1749456172987466e-06, 3.4511925969554853e-06, 4.494917213006403e-06, -3.884931522808923e-06, 2.7052070978921025e-06, 1.0924937809604875e-06, 7.808448145661265e-07, 6.906807782372459e-06, 9.686821339035218e-06, -1.4349417946798233e-07, -4.0359372005781474e-06, 1.960338664877045e-06, -3.2585120955603963e-06, 6.186252879146491e-07, -2.5536985976393147e-06, 4.5962165480343346e-07, 2.105848478970362e-06, -2.3828146343790643e-07, -6.624024407121379e-05, 6.995013451126249e-05, -3.5299664854574668e-06, 4.24668834364385e-05, 3.0160425413226506e-06, 7.420853067039614e-07, 3.202060927135559e-05, 2.2053541584855268e-05, 9.531514919768068e-06, -3.08464789318179e-06, 1.4398493808991443e-06, -8.009661559826174e-06, 2.886492019832668e-07, -1.4209218393536214e-06, 2.635558729255443e-06, 1.1996492222649096e-05, -3.7659689097541746e-06, -4.367716336704741e-08, 3.0256004064751646e-06, -2.4649447174033785e-06, -2.5055780464073877e-06, -2.3701554027793734e-05, 1.3427757828957536e-06, -8.140269340527654e-06, -2.075959081517958e-06, -2.1192662785329497e-07, 5.45184948724989e-06, 1.764427757044354e-07, -1.542002177397419e-05, -1.591597830950513e-05, -6.79717900499243e-07, -4.257516248507253e-06, 4.320950886432589e-06, 7.85974476309815e-06, 1.2396522666596106e-06, 3.4790912730081475e-06, 5.908828360549439e-06, -6.61911148625679e-06, -1.4048857639298116e-06, 4.591410120483027e-06, -2.4455148326891894e-06, -1.7197669807112145e-06, -2.996989779183545e-06, 4.4780223632688754e-06, -1.027906075622398e-06, 1.491468016112407e-05, 5.505761968162913e-06, -5.963005455711001e-06, -5.033512126093351e-07, 2.3812551954526944e-06, -8.379132075163974e-06, 5.4293853125971795e-06, -5.449317406315956e-08, 2.4846893482989133e-06, 4.739188715400928e-07, 6.752046778688474e-06, 1.0234580801732613e-05, 6.066828171983068e-06, -2.778935545866266e-06, -6.189224865557474e-07, 3.663478222786313e-06, 2.4568179077386216e-07, -6.884477928646165e-06, 1.77348182474567e-06, 1.826714111376248e-06, 2.0184860200416447e-07, -6.929512544860358e-07, 3.3009351224404132e-06, 9.448776328017855e-06, 3.0364099645774617e-06, 3.063388653812519e-06, 5.069980811840167e-06, -3.669869017101639e-06, 1.0549093363923101e-06, 2.849838746945274e-06, -3.1101411477406074e-06, 1.0004658003965531e-06, -2.842376258386518e-06, 6.715259836498104e-05, 3.891388438226701e-05, -1.0738817047787654e-05, -0.00012495613193754673, -6.145862245013793e-06, -7.156148262138306e-07, 1.837554719066756e-05, 6.202654909844029e-06, -5.871168288450785e-07, -2.6625724178654787e-06, -1.139968379775794e-05, 3.820453437527605e-06, -2.1611464594700017e-06, -4.738098139780837e-06, -3.988624182526575e-06, 7.6079597877212026e-06, -2.0372571127220298e-06, -9.084871311196708e-07, -7.249833311843523e-06, 9.948708264679485e-07, 2.9151941013687716e-06, -1.157425356327349e-05, 1.3207916695492042e-06, 5.460825678114968e-06, -1.7539635265556753e-06, 5.358193848143024e-06, -1.6718145922192636e-06, 3.390039375514842e-06, -1.2028634986321932e-05, -1.3926086758910262e-05, 1.0553312301589454e-06, 8.57084244892927e-06, -5.818020004591285e-06, 2.4454947222129088e-06, -1.8005291494945653e-06, 1.3802996588419221e-06, 6.2155981328598755e-06, -2.791954284889121e-06, -1.8219033888852586e-06, -1.6833387679056065e-06, 4.19251375948344e-06, -2.1364624774831217e-06, 1.8983466771272704e-06, -6.705150741580159e-07, 4.043368052128976e-06, 1.614150275338307e-05, 5.433134162272413e-06, 3.7759626556034374e-06, -9.77077834806942e-06, 9.112305439933209e-07, -7.665569756163617e-07, -1.0159010154022016e-06, -5.802261578264537e-06, 9.538740093827166e-06, 5.92286582035602e-06, 3.2615474220221926e-06, 9.838013946950152e-06, 1.2519006395927653e-05, 7.5258930199766845e-06, -4.99277308673403e-06, 1.3252101514785382e-06, -4.6092824136509835e-06, 4.630343353454236e-06, -1.920022284868233e-05, -1.7369946748518077e-06, 1.935465439386468e-06, -1.866828767661448e-06, 7.993174581793189e-07, -2.5014699292586565e-06, 7.061345794779195e-06, 2.6613037485443994e-06, 2.5088760332319655e-06, 3.235485138165391e-06, -1.0290811531157976e-06, -2.2194898241802537e-06, -5.357452499161003e-06, 4.734275958937042e-07, -1.4907362328382896e-06, -2.2023109062696593e-06, 2.429538446532086e-07, -5.332481150210968e-06, -7.197364162897553e-06, -2.0192701525019937e-06, 3.688599333636703e-06, 3.2607213914394536e-06, -4.5299351013996486e-06, 5.620906928595053e-06, 5.164318630156092e-06, 1.1525013408934281e-07, 1.4529543498386297e-06, -1.9062558281687903e-06]
    geometry_hash: "a67e93bcb8053331"
    max_error: 0.00034954610230381045
    rms_error: 7.540716955099894e-05
    switch_max_error: 0.006946318761963111
    test_samples: 2055
  - muscle: "quad_fem_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 10
    coefficients: [0.08370086675658907, 0.011258807395801351, -0.013460002515628696, 0.02481944500131424, 0.008525675698660855, 0.01646656296461986, 0.0005424442017858448, -0.0017433633180346834, 0.0013955898235919015, -0.000717261174493598, -0.0014686277632280091, 0.002458619794524578, -0.008545785635642815, -0.0010722816322188443, 0.008223389643815384, 0.0015554380593716388, 0.00018224385009602475, -0.0011891266509424928, 0.00010356534378156711, -0.0005134655414470419, -0.0005005696119746377, -0.001918167668039954, 0.0009678992763854383, -9.713595980699703e-05, -0.0020135514953536346, 0.00036057781151768237, -0.00024415935270008385, 0.0014294996996910942, -0.0029773580134121827, -0.00020210145762903183, 2.5009221256263806e-05, -0.00014068095981791692, 0.0005478898494732425, -5.024383476236398e-05, 5.442688975744712e-05, 0.0002430320338840454, -0.0001715293906188305, 0.0008151958756446325, -5.838029892823683e-05, 0.000561079049655242, -0.00027745852080069403, 1.0339019909516852e-05, -0.0006104622737337269, 0.0002614458390640942, 0.00013577642112697994, -1.8952887668006436e-05, 0.00015235843008619667, -0.0005427609574532528, 0.00011583465438646189, 7.218611035268953e-06, 2.5253892127947996e-06, -1.574941197082638e-05, 7.010099356052028e-05, -4.902782368190817e-05, 3.108242572207548e-05, -6.050217915344197e-06, 2.8018561709582078e-05, 0.00030745669915128776, -0.0003551222065988102, -3.1530882465134488e-06, 0.0004915047004383981, -0.0002834864125581743, 4.083466091226709e-05, -5.053937834457782e-05, 0.0003036217125113865, 5.831829620449142e-05, -4.048449230019641e-06, -6.771732990365317e-05, 8.662127995642383e-05, -3.547925433159951e-05, -4.831716127219705e-05, -1.7994250604764335e-06, 2.384546905284709e-05, -7.963534520917467e-05, 8.529416214540809e-05, 1.9028954030214242e-05, 1.8234113403810274e-06, 8.491306651077706e-07, -2.4075332471206055e-06, 7.694872233194169e-06, -1.2621085505418753e-05, 5.941470824040248e-06, -1.0330886907095028e-05, 1.6898206193777941e-06, -6.178170050420392e-05, 1.3548840776747304e-06, -6.519209868887062e-05, 5.987336143726831e-05, -0.00042178501399528235, 0.00014548092754472099, -1.899170582879232e-05, 0.00017908481742345906, -0.0002724432378649634, 4.894738566282099e-05, 1.2328066082668427e-05, -3.966330258046146e-05, 0.00016558523642981244, -0.00012924215913311481, -4.486358557420189e-06, -3.833859404571165e-06, 7.021498298115055e-06, -1.593865516219681e-05, 5.08993276267879e-05, -4.974914497338373e-06, 1.3039966105407014e-05, 4.628249781464225e-07, 1.518644832973693e-06, -4.732498052521352e-06, 3.764699894985109e-06, -1.5424930155943628e-05, -6.159510579394663e-06, -3.073295497628367e-07, 1.5789980616739065e-06, -1.7244189898648972e-06, 7.943990922595421e-07, 1.4294839588103048e-06, 1.1275277390183592e-06, -1.8154182174485231e-06, 9.536554979154962e-07, 9.803403927866973e-07, 9.454153969146346e-06, -8.535457964028421e-05, 0.00010752503044112632, 1.7419003822760723e-06, -4.2080680394617624e-05, 5.399015365931251e-05, 1.0096817289126437e-06, -9.7239393671797e-05, 0.00012416735782247646, -3.8427924299789e-05, -5.392553771455368e-06, 5.500391810238371e-05, -0.0001431979441560336, 8.542072958270438e-05, 9.689740054437483e-07, 4.287594138580763e-06, -1.956746605669517e-05, 6.436847928033913e-05, -8.082008428381646e-05, 2.6729793531521798e-05, -2.054425777603341e-06, -1.1801084744277476e-06, 6.359166484591407e-06, -1.1176969779056407e-05, 2.6781780901041066e-05, -1.9071362908135998e-05, 7.006166069272793e-06, -1.2714778590474506e-06, -1.3026476042548253e-06, 3.772870406205529e-07, 1.7965614476249594e-06, -5.566375180876398e-06, -4.977870708290727e-07, 4.145446482049484e-06, -6.06806366439992e-07, 7.024094471484274e-07, 3.88149756212869e-07, -1.0757756222077802e-06, -2.3297493690083488e-07, 1.0706082250825136e-06, -3.5060093097861837e-07, -3.140676548254267e-07, -1.5913328355676513e-07, 3.3683596948710957e-07, -1.242638151880638e-06, 1.609690021605569e-05, 1.720118864370767e-05, -1.2312443135880777e-05, -2.8380219032509028e-05, 0.0001471249325852366, -6.469450372603417e-05, 7.121628371744646e-06, -2.4398256890049278e-05, 6.467038028604117e-05, -2.5382115865745216e-05, -3.455393975254764e-06, -1.0951417068510845e-05, 2.134437988057044e-05, -6.313079131029111e-06, 5.301063152717004e-06, 6.96845501895329e-07, 7.83554069745879e-06, -3.932161976144966e-05, 4.156303889200138e-05, -1.6681654257750148e-05, -4.436792756912355e-06, 2.035099403853102e-06, -6.2564033417316045e-06, 2.153804609176703e-05, -3.570496002869399e-05, 2.4513915909957656e-05, -2.734843649122288e-06, 2.3410621562190075e-07, -7.918456129880693e-07, 2.9228466770217463e-06, -3.3902895729375044e-06, 1.2134949165434417e-05, -8.731403963821668e-06, 2.3077575806639248e-06, -1.8264831231974257e-06, -1.107918467744113e-06, -1.2783235205814395e-06, 1.3405259113668186e-06, -1.1021474314829422e-06, -1.8328756540128601e-06, 2.2945009973751296e-06, 3.935071947184296e-06, -1.633888313079125e-06, -3.2885585281750234e-07, 9.361884576091177e-07, -2.4444439244119853e-07, 1.4482775126402033e-07, -9.137500428125092e-07, 1.3697297832324277e-06, -9.312386999269332e-07, 7.379580766814909e-07, 2.595891585306673e-07, -2.0756724758030652e-07, -2.0031232274599008e-06, 1.0569650001846092e-06, -6.8855389944889135e-06, 2.3350434358412538e-05, -2.9555170242167407e-05, 7.279001464331643e-06, -2.522810291658908e-05, 1.884664512328052e-06, -5.695412299582154e-06, 5.4194106693693624e-05, -8.618799209737869e-05, 2.570966023717858e-05, 4.09429233320882e-06, -1.7504649214006197e-05, 4.285912086543429e-05, -4.183406971801373e-05, 6.367651947576913e-06, -1.702315266645968e-06, 6.208683419713467e-06, -4.647262640855588e-06, 1.2587988991086427e-05, -7.794968448313592e-06, 4.1187478579043356e-07, -3.620030547749912e-07, 3.7731285678387544e-07, -6.3930516641782494e-06, 9.511275101553343e-06, -5.922388375249071e-06, 1.0527124038919978e-06, 9.845699427617586e-07, -3.403525198502486e-07, -1.8674901330302382e-06, 4.292359827198916e-06, -1.1123053645235931e-05, 7.388174239597844e-06, -3.5140102939656355e-06, -3.3010770057743558e-06, 5.217827714780855e-07, 1.2753270403270686e-06, -2.430413397525818e-06, 8.15490833287915e-07, 1.0034849161615918e-06, -2.1823266198211327e-07, -6.65568218770542e-06, 4.4413649832422684e-06, -5.04122079082785e-06, 1.9929287808676944e-06, -1.4324679708410539e-06, 7.091412922505449e-07, -1.2427552446195369e-06, -9.322081472414181e-07, 4.239583628919981e-07, 4.212397516718241e-06, -9.936155520177868e-06, 3.2341920088440625e-06, 4.872074888820557e-07, -1.8111385043278789e-06, -8.026030700981372e-07, 4.039311595189846e-06, -4.103987332135818e-06, 1.918401967322054e-06, -1.7758054390324375e-06, 3.717973652087788e-07, -6.314093341080147e-07, -2.506927452341535e-06, 1.0554241954661958e-06, 1.2464801270166057e-06, 3.6120753954705506e-08]
    geometry_hash: "57d11c03d3431b34"
    max_error: 0.00040234981049050086
    rms_error: 3.428019499528613e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "gem_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.06396954717881054, -0.00027285002815633614, 0.0026109918005378374, 0.018632301494116734, 0.002761667341122844, 0.01561820129179928, -0.004579950400207874, -0.0013195124998652318, 0.0006050573300024643, -0.0011792151311686007, -6.801642061244173e-05, -0.0008482503605791715, -0.006685150762543012, -3.2375357295932675e-05, 0.0008765857896226104, 0.0010679554401852454, -2.3911206382340137e-05, 8.514576502693821e-05, -0.0006652662702296192, -0.00029586699355919926, -0.0001506212757769548, -0.0011808562666291659, 0.000355242056915605, -0.0003201271072401622, 0.0007324157766425694, 0.000737063558489067, -0.00014017151068943683, -7.041748532990266e-05, -0.002610803981820218, -3.769314948159739e-05, 8.694262399907102e-06, -6.947106837475364e-06, 0.0002613475669155267, 4.813484979445171e-05, 2.5193004593835733e-05, 1.063470951313745e-05, 9.813820870762089e-05, 0.00032955701679766977, 5.670983299177625e-05, 0.0008253072433947461, -0.0002405643530695562, 1.1006739319069279e-05, -0.00015754536662299293, -3.256015562283047e-05, 6.3678266069611135e-06, 2.46633950939617e-06, -5.019873226738042e-05, 7.0113372200465e-05, 0.0002511784806462458, -1.1068688433007129e-05, 1.808442875869371e-07, 5.872903844856797e-06, -3.0563265869321576e-06, -4.3878212026359525e-05, 1.1133950413944006e-05, -2.5461137796450115e-06, 8.176477087779308e-06, 8.497510144914351e-05, -2.282283103427094e-05, 6.977734217622122e-05, -0.0001893181770773041, -0.00016350588170546622, 1.862953462720174e-05, -6.041694106188442e-05, 2.0720716919426282e-05, 8.606832191606716e-05, 2.0849748049563913e-06, 1.2780685667392218e-05, 0.00016590534860118483, -8.801047724266495e-05, -1.666091088603175e-05, -2.4227507143484017e-06, -1.2078905382985244e-06, -1.1961420876622512e-05, 5.565339922249239e-06, -7.5582237008194755e-06, 4.513882690388222e-06, -3.5831720119969094e-07, 2.6589423393306686e-06, -6.763933884104319e-07, 2.715194134771185e-06, 4.83051472887229e-07, -3.3835313404138307e-06, 1.361155493497173e-06]
    geometry_hash: "b5359951e952ee20"
    max_error: 0.0004500359504306939
    rms_error: 6.911474514127663e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "peri_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.13522326340430835, 0.00822919338866202, 0.013402291876694875, 0.008773425509396545, 0.000867740828376611, 0.005418484848244945, -0.022384378502341692, -0.001453910381483192, 0.003185847207483637, -0.0010530721794668905, -0.00047106448737917856, -0.004613097077580551, -0.000932329589162627, -0.00019626910101503957, 0.003942070458226216, 0.0001834549149922223, -0.00014186318044797817, -0.00031320668375257616, -0.0021528643396430402, -0.00013912672545302892, 4.7568322369957256e-05, -2.480949467628671e-05, 0.0013286786003165968, 0.000267348503827081, -0.0001549342867457893, -0.001102310684777812, -5.1613403602449844e-05, -0.0005990564314728603, -0.0005885843129379725, 0.00039630216532794113, 1.4113446279973853e-05, -1.4419305937362866e-05, 0.00023392252872118208, 1.162049607350562e-05, 2.836436792428727e-05, 1.4691443634220172e-06, 7.642962645838267e-05, -9.046166306734071e-05, 5.4722881481131755e-05, -0.0008406914538391261, -5.2333694782061536e-05, 3.422233165898005e-05, -3.279060255246851e-05, 0.0011662023870338619, 0.00010226391588634717, 3.878140464155726e-06, 2.4804845900442362e-05, -9.155696310509687e-06, -0.00027313096879373193, -2.2839591369683233e-05, -1.0468921270445326e-06, 4.796436032954721e-07, 1.1406869470983794e-05, 1.1506187701985183e-05, -3.922714090959565e-06, -7.087158497322333e-07, -5.670101813166105e-06, -1.5071549601480658e-05, -1.3725082131950092e-05, -2.670715829657366e-05, 2.070597977950698e-05, 0.00013860143722976205, -9.621248673490104e-06, 0.00016014372890908773, 5.269721496830384e-05, -0.00011830801057576197, -3.219467601172739e-06, 1.0899969359743845e-05, -0.0001787988601371038, -8.515532195788077e-05, 2.2802947195183157e-05, 2.60325946367606e-06, -6.454437856444012e-07, 1.3737672989718326e-05, 6.677365692429693e-05, 1.9431820324941223e-05, 3.7796846845414187e-06, 1.9732473401950494e-07, -3.3019654626098177e-06, -7.744984592348054e-08, -7.014072191416781e-06, -4.0706793004920945e-06, -9.262522085754817e-08, -5.449350031231109e-07]
    geometry_hash: "1b9dfe7f23eb7e37"
    max_error: 0.00037247499955168906
    rms_error: 6.864936372414558e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "rect_fem_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 6
    coefficients: [0.4208987908345351, -0.04229072022452851, 0.009072526242985723, 0.0009030340646066124, -0.04387750624237891, -0.0018139911063552554, -0.004688041934982661, -0.0005642189530530808, -0.0002286399162946399, -0.00031410882386437495, -0.0001533884727089044, -2.828733375750648e-05, 0.0006687562712399472, 0.0004132441279481907, -0.005106687478059091, 0.001978997457875809, -0.0004496991391299722, -1.0394780516708784e-05, 0.00044837107759531774, 0.00554757085757809, 0.002579320244781575, 6.869224251418298e-05, 0.00020202185035437528, -0.00019765677706502815, -2.2050219367027805e-05, -0.00017429848728069187, -0.00012240592897674922, 1.2205188596439061e-05, -1.3109566423805738e-05, -5.4663118655484054e-05, -2.1211792364968886e-05, -2.429728718220317e-05, 0.0002601644515054054, 8.521802461025417e-05, 0.0009097151516616895, 0.00011956279309139185, 0.00020043853605830456, 2.702213191181876e-05, 2.9536679891366642e-05, 0.0005357148742888708, 0.00024431059755596963, -1.5199708514619932e-05, -0.00021212326530027956, -2.3369061336883197e-05, 8.03220657300242e-05, 3.766433381094882e-05, 2.8103427169287842e-05, -1.3847339177897665e-05, 1.4702359769455867e-05, 0.0010073033874367907, 3.4308626058979944e-05, 1.4025586825886146e-05, 8.423674971807655e-05, -5.174667263715666e-05, 2.367518448510498e-05, -5.705724189454039e-06, -3.94951865987118e-06, 1.6151527110420881e-06, -2.4009118195067704e-06, -4.581393887731688e-05, 1.2632504384525203e-05, 5.247067700857391e-06, -4.6304911224676365e-06, -8.840121955933711e-06, 1.7717104400839668e-07, -1.0682695081604013e-05, -1.2888446866012681e-05, 6.661753913343857e-05, -2.4298723901041894e-05, 0.0006636723626625106, -1.7973998580903038e-05, 2.4313325417978987e-05, 2.5206093270858808e-06, -5.360397837082684e-06, -0.0002333594773841014, -0.00010945252793172826, -2.614692217623404e-06, -2.0892463076926396e-05, 7.60090177697952e-06, 2.5679587083019617e-06, 1.4957038857304889e-05, 1.1611768725503593e-05, 1.3831191693265072e-05, 8.94175485036839e-06, 0.00010205403730028493, -9.926233259086247e-06, -9.525890071494072e-07, -8.259766699244037e-05, -1.0975879787596188e-06, -2.4640643056443474e-05, -6.179243834739887e-05, -5.688804067011992e-05, -3.589375936857193e-06, -9.858021247089316e-06, 1.328710755051112e-05, -6.2227788767233416e-06, -7.175749561070322e-05, 3.024429907438861e-06, 0.0002563722152991097, -5.555098839802811e-06, -4.245710941018411e-06, 7.917049768542993e-06, 2.2490785270147112e-05, 1.375661730498919e-05, -2.7353251933224883e-05, 5.002661433806852e-07, -7.734592955534433e-07, 2.0514852161640193e-07, 2.3139376620538065e-06, -1.3896534506060825e-06, 1.0607076191007705e-06, 2.0975179378307733e-06, -1.506068662308217e-06, -1.3169210604254441e-05, -3.6602014586116185e-06, -1.951467694952943e-06, 4.630295343150436e-07, -2.5198867868295603e-06, 4.160020710130401e-06, 1.762085755752231e-06, 3.3734270275685616e-07, -3.132062366770207e-06, -4.389220333541191e-06, -1.6042062182350896e-05, 4.244248490802039e-05, 2.2532348922501393e-05, -3.951287492968417e-06, -1.0564570384258327e-06, -4.6171427303124563e-07, -1.370367856668255e-06, -3.329911439266196e-05, 7.450400315155533e-07, -9.99782806550741e-07, 1.9587357062199665e-06, 1.895004660484367e-06, 4.455394977431252e-07, 1.3874257436537791e-06, -1.5433083862232061e-06, -1.1906449020634207e-06, 2.7975201589493172e-06, -3.649257487429587e-05, -8.295601654123632e-07, -3.742174686738673e-06, -1.1236139591079327e-05, 2.0318289301150846e-06, 1.0429761242254298e-06, -1.4967145935980068e-05, -1.7504927158699625e-05, 4.827792415245519e-07, -8.754127191232582e-06, 2.439333637151659e-06, 1.1048492244307212e-05, -8.920777282456702e-06, -6.000160298697399e-06, 2.8234580873866393e-05, 2.334645049300523e-06, 3.6384123107394824e-06, 2.5376025099224737e-06, -1.9625606371763588e-05, 2.6455355901375297e-07, 5.509892082405912e-05, -2.1275449693036175e-07, 9.179801711727807e-06, -2.1513316833271325e-06, -4.242732786314098e-06, -2.2098229343865548e-05, -5.71318964776142e-06, 6.8254113351831675e-06, 1.0501035080778444e-06, 6.982302813366703e-06, 4.1483140870192534e-07, -3.849587652346878e-06, -1.593946299259888e-05, 1.2654610241135008e-05, -6.543063198234448e-05, -4.144632036604518e-06, -3.7088155382492524e-06, -7.2790794318445595e-06, 3.0498059543400793e-06, -4.189659988807251e-06, -1.8092806459242e-05, -1.909279487451121e-05, -4.3974405981066755e-07, -9.5209302955279e-07, 6.741533796768978e-07, -6.908776041126871e-07, -7.098131442645074e-07, -1.5412014915334093e-07, -9.755833550186367e-07, -4.811246283484575e-07, 4.859522357472741e-07, -5.792961831147727e-07, -5.4114894185707225e-06, 1.701626040109164e-06, -3.6968925704022115e-06, 8.707521513962501e-07, -3.708086314826609e-06, -7.631215108082448e-06, 1.651478208944612e-06, -1.756960329473683e-06, -2.631571316682753e-06, -5.76219936557987e-06, -3.872686601287831e-06, -7.984853691624388e-07, 5.6557483599353875e-06, 4.313388258957427e-08, 1.2449949658037906e-06, 2.394079045720088e-05, 3.667621482579437e-05, -6.671547820242249e-05]
    geometry_hash: "ca839c7646c0b7a3"
    max_error: 0.0003779262842315556
    rms_error: 7.600786258156506e-05
    switch_max_error: 0.0002498909658398829
    test_samples: 2113
  - muscle: "vas_int_r"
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
  - muscle: "med_gas_r"
    coordinates: ["knee_angle_r", "ankle_angle_r", "subtalar_angle_r"]
    center: [-0.9599310849999999, 0, 0]
    half_width: [1.1344640149999998, 1.57079633, 1.57079633]
    degree: 6
    coefficients: [0.4326454683455289, 0.019327702899320787, 0.0445883989185905, 0.0018801716687906688, 0.0009365784350394753, 0.00010258307468028202, 1.0547132014236e-05, -0.00889871225091299, -0.004824039529933768, 0.005372934840558559, -0.0011740141738711587, -0.00010679803049457062, -2.17634038775719e-06, 9.243097455196318e-05, -3.095996096778063e-05, 3.1681288727026836e-06, -0.004955605268805278, 0.004558360144763899, -0.008115908334557663, -0.0002577968986726641, -0.0007716857647171843, -4.153283390160387e-05, -4.903398971917235e-05, -9.72617675744068e-05, 5.778990207792868e-05, -1.731801528996949e-05, -2.450197433031718e-05, -1.4047803386928004e-05, 5.1092542743186675e-05, -1.3531895719188177e-06, 0.0006508536239916225, 0.00028997888753100093, -0.00421604298453684, 0.000650021921713265, -0.00034016572182920786, -0.00047275030702449705, -5.2147491784422756e-05, -3.280210331736803e-05, -6.250466197495076e-05, 4.090302871261524e-05, -1.362026080296887e-05, 1.71335494777995e-05, 5.205579745885953e-06, -5.287398562271269e-05, 8.869181221429154e-07, -6.0401386612883355e-06, 1.0721836012916515e-05, -3.193663884653156e-05, -1.056596664407236e-06, 1.7257380189877098e-06, 9.292469683177974e-05, -0.00022817003863051107, 0.0011478661789199737, -0.0005993948378311888, 0.00048760624459519617, 1.4077800279436919e-05, -0.0002480874031282601, -3.715030430172559e-05, 4.987608213612618e-06, -6.14277640779728e-05, 3.6338203601583736e-05, -1.1903546056882492e-05, 1.1689218581801555e-05, -4.0291542812577834e-06, -3.0146865140815977e-05, 6.26967036219774e-06, 2.8357148080477288e-06, -6.943840074467827e-06, 2.4045254534474218e-05, -1.2788886722767477e-05, 2.037507177546319e-06, 2.6468574155882926e-06, -3.063037058278709e-06, -7.424535319689384e-06, 3.1365327341798966e-06, -5.810258397715075e-08, 7.77227245295104e-07, -2.2517943423421986e-05, 2.6676454763133062e-05, 9.993801253596207e-05, -3.113049732414786e-05, 0.0002510124387286898, -3.3756582162506116e-05, 1.1316592099549222e-05]
    geometry_hash: "867e3eb6beb6cc15"
    max_error: 0.00023840734497060367
    rms_error: 7.072028160784306e-05
    switch_max_error: 0.0058080069225275865
    test_samples: 1658
  - muscle: "soleus_r"
    coordinates: ["ankle_angle_r", "subtalar_angle_r"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 5
    coefficients: [0.2899422468491951, 0.04374690564831721, -0.0001403820014282899, -0.010285794876170361, -0.004198632032184469, 0.005284407409810595, -0.00454127215089034, 0.004636758624722833, -0.008900670286721432, -5.217192602485669e-06, 0.0007482517206145145, 7.755303486545169e-05, -0.003739945976232774, 0.0005743379068727975, -0.0003626383476656755, 4.312715141277282e-05, -0.00018714510680476073, 0.0012382109542760846, -0.0006400106424215653, 0.0005602022322150009, 4.8558189513552016e-06]
    geometry_hash: "b0ed525dc169a891"
    max_error: 0.000451540321683902
    rms_error: 0.0001294672487138407
    switch_max_error: 0
    test_samples: 3004
  - muscle: "tib_post_r"
    coordinates: ["ankle_angle_r", "subtalar_angle_r"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 9
    coefficients: [0.34967857843465666, 0.009345685049409002, -0.010200040245401602, -0.000619873738928285, 0.0005383067908557892, 0.007033393104979911, -0.0011502294084698393, 0.008049020954230048, -0.004703044300125403, 0.002292555449121665, -3.97538034954162e-05, -0.000900487824741663, 0.001350041473159585, -0.0007201914931210952, -0.0005528212594258463, 9.37843955886292e-05, -0.00039498758431876955, 0.0003376697680156994, -0.0016171294209333961, 0.0007901942190167024, -0.0003557343808690661, -2.6169015436305886e-06, 0.00016133446265761308, -0.00028788821141583284, 0.0006302799532772299, -0.0007502511615841827, 0.000310192358727095, 1.0665757387610999e-05, -1.2919491687751337e-05, -5.860506484855951e-06, 5.672217993970773e-05, -9.630752441659176e-05, 0.00018842280845335493, 0.00010041214511447637, -0.0001277104758546378, 5.989436294536115e-05, 7.1002776558272305e-06, -2.4202191917579556e-05, 2.805722237367499e-05, -7.051899251150288e-05, 0.00010959629453760436, -0.00017829804306924247, 0.0002416281122171659, -9.84572121596151e-05, 5.335104485038396e-06, -1.0984457976210564e-06, 6.261543515754614e-06, -1.931966040825947e-05, 4.9941147922693403e-05, -9.866414022306226e-05, 0.0001287868951029003, -0.0001445997678943039, 5.1559110927643866e-05, 1.987518111770452e-05, -1.099683834869353e-05]
    geometry_hash: "fef96a766c59bb98"
    max_error: 0.00029374378765661957
    rms_error: 8.218824964258371e-05
    switch_max_error: 0
    test_samples: 3004
  - muscle: "tib_ant_r"
    coordinates: ["ankle_angle_r", "subtalar_angle_r"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 10
    coefficients: [0.3067443709458857, -0.023475834565368333, -0.018564912330260093, 0.007594048376557289, 0.007932851351193359, 0.0015598363610746214, 0.004040932908085632, -0.002548956871031077, 0.02112500629608345, 0.0022884852277874996, 0.0001815907166330939, -0.0016179863200425008, 0.0040587428802173154, 0.0018838973848481955, -0.0008717669708519116, -0.000129311536441625, 0.0001301786967819768, -0.00330727524044177, 0.0007842228114326737, -0.001897315151199415, -0.0004353392897793469, -8.236104194139488e-05, 0.00022566450788017285, -0.0014854293086060109, -0.00024151103451499262, -0.0008039440836814455, -0.000751685988858214, 0.0001482447390357973, -4.3560456624361853e-05, 3.843696276822171e-05, -0.00014510045892417707, -0.00012704910853477604, 4.533113600953675e-05, -0.0003316737579578136, 0.00023585770857397168, 0.00015401006300620724, -2.5111943105729092e-05, -2.2569726591850522e-05, 0.00014689796495442672, -4.9773165111697114e-05, 0.0004230109109171313, 1.164194054780251e-05, 0.00013928092362033016, 0.00024104837097457647, -1.015170985006826e-05, -4.357396552348409e-06, -8.090019227679543e-06, 0.00010992726573591909, -2.5558172837718314e-05, 0.0002618060578998006, 0.0001546876067913511, 1.943965460770135e-05, 0.00013331529534142455, -2.25288900830951e-05, -5.3405362052426276e-05, 2.482901714169628e-07, 2.712562663859388e-06, 3.243069679825423e-05, 5.891877684113265e-06, 1.6636820963460344e-05, 9.938553998566234e-05, -6.444675409929783e-05, 1.0191146420037461e-05, -1.9871738778570465e-05, -9.500666446362764e-05, -7.939720156087688e-06]
    geometry_hash: "efb3bfaea7758476"
    max_error: 0.00038046535512326063
    rms_error: 8.911519086099377e-05
    switch_max_error: 0
    test_samples: 3004
  - muscle: "glut_med1_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.11725676856096763, 0.007864187107304672, 0.015625843714920873, -0.02459134979036596, -0.003231628581109763, -0.020026827239517375, -0.018571657489931625, 0.0006309376657089454, 0.005789022483240553, 3.4023727298925426e-05, -0.00027519270071355907, -0.004409574334523822, 0.006703617568326128, 0.0015001010130382478, -0.007588331080567974, -0.004524591596739866, -0.0002973164756459337, 0.0002593152953763921, -0.002167039878320833, 0.0005627473663572211, 2.1536573923687958e-05, 0.0008405754591921981, 0.0002835440974683728, -1.4593957053269608e-05, -0.004365403579380232, 0.0009483920186714521, 0.0003783412330985802, 0.0008529070915081307, 0.0034992177176782387, 2.1046436493274425e-05, 2.2990197114488626e-05, -8.791638800848778e-05, -6.34030653042687e-05, -0.0003520029574204822, 1.0783546668278795e-05, 1.1060371764987187e-05, 9.4924511477664e-05, -0.0001265503371643316, -0.00030502535722996555, 0.0006397647945349861, 0.00031112791157157855, 0.00016700759093290127, 0.0001466421440161249, -0.0007486062133160744, -0.0002290542217315158, -5.447176582754257e-05, 0.00012859874556765718, -0.00014533759376869092, 0.0004873664603812545, 0.00010460831871497127, -2.6263898575223486e-06, 1.51362870235128e-05, 4.6673185443057874e-05, 7.084356358814348e-05, 3.727214950163484e-05, -6.983634063453706e-06, 3.5547338803379624e-06, -1.6121146431001395e-05, 2.3367148152706057e-05, -7.740376139497537e-06, 0.0002223843968885738, -9.099581988828654e-05, 2.8409024553340435e-05, -0.00038140864957932584, -0.000142662155206409, 0.0001549374132149006, -2.1630998265065758e-06, 0.0001439662178235426, 0.00024575978613971275, 0.0001117576113043588, -8.698704339629368e-05, -1.3144910160923324e-07, -2.82723057688899e-05, -5.266219611674849e-05, -0.00013155483441077171, -8.633249441276999e-05, 2.3068723511201275e-05, -1.1360550054278469e-06, 1.0368907298673416e-07, -8.470591250102361e-06, -3.025944596987865e-06, -3.4436423600862786e-06, 1.4824696180821585e-05, 2.5067045090671738e-06]
    geometry_hash: "390ef2f205dc19e3"
    max_error: 0.0006614808003732181
    rms_error: 9.927729974952971e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_med2_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.1305579246891521, 0.01647334467932944, 0.018479395001622326, -0.00922603993147936, -0.0019863322667277626, -0.010454035815223844, -0.025928213556227913, -0.0010399436449885697, 0.007812685230824972, -0.0009238975267666702, -0.0005594198331342694, -0.00540831517410851, 0.0053315542005887215, 0.0006806498335801113, -0.0018795925282698318, -0.0038950992396242813, -0.000278253085565436, -0.0004827424197324488, -0.0030033066428066203, 7.649149214995486e-05, 3.2941822398409086e-05, 0.0006088297398661936, 0.0006953217793902732, 0.0002725465060534224, -0.004160881052827073, -0.00011680298536755591, 0.00012460224350856552, 8.451036753972641e-05, 0.0028187255156423103, 0.0004949026814357871, 2.4102166366131287e-05, -9.16401521797068e-05, 0.00016416037335844654, -0.00015182047243141207, 2.559041038868689e-06, -5.356098169880296e-07, 9.137371592022297e-05, -0.00018116083365427016, -0.00015539665613277938, 3.346251729472937e-05, 0.00045954255512091106, 7.302436550786408e-05, 0.00041839882372245353, 0.00024784760175512575, -0.000334585722901067, -1.6410757969965893e-05, 1.1164465319152711e-05, -0.00029102713737863057, -8.869983876846969e-05, 5.501711197086192e-05, -1.4246701146348318e-06, 1.3558547274981868e-05, 3.62470497557397e-05, 4.896468533098796e-05, 4.3201722135374165e-05, 2.526401644113678e-06, 3.3368954056942646e-06, -6.125562070146573e-06, 1.3522469296189185e-05, -2.8947244985358842e-05, 0.0002388085626441487, -5.6906866400034534e-05, 1.649078220097216e-05, -0.00010720369129767008, -0.0004293570758176734, 6.741791447464539e-05, -8.556260542254188e-06, 1.4816877126715821e-05, 0.00010072433696329484, 0.0003134080238111729, -1.2836744482865472e-05, 1.9931621053717236e-08, -9.752721492471613e-07, -8.227613989630408e-06, -2.5070567327026753e-05, -8.582899541721786e-05, -1.3392920545609165e-06, -2.61450186469551e-07, -7.363740428427552e-07, -5.843159095937198e-06, -2.9860636178216085e-06, -1.552194012931592e-05, -4.650881230049169e-06, 8.747791614867802e-07]
    geometry_hash: "44309b123513cbcb"
    max_error: 0.00037757783015825164
    rms_error: 6.824688542733011e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_med3_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.11288993827758367, 0.02020702824235281, 0.01823209679280132, 0.00456942429052451, -0.00033302001144497827, -0.0004871256120214734, -0.02957825299817679, -0.001537723560971588, 0.00849401032073507, -0.000759308758256202, -0.0007927988184371559, -0.005828849869113434, 0.0029863262370414174, 0.00019821581116505864, 0.003374701127062551, -0.0025041730636821678, -0.0002280868349029588, -0.000707118769235074, -0.003147268369083234, -0.00022414182431968702, 7.008723382987196e-05, 0.00032912295572641115, 0.0011523602096685326, 0.00042166494767240315, -0.0034140097546520435, -0.0011567237156903576, -1.1665441711801468e-05, -0.0004485979692006442, 0.0014217518802334087, 0.0007432194223415231, 2.0488943501978085e-05, -7.591712746930539e-05, 0.00023660801676867938, 6.303284666198012e-07, 3.638057623166918e-05, -1.4292997593169999e-05, 7.891662194887313e-05, -0.0002348052248124198, -3.4917224634203895e-05, -0.0005931683027764293, 0.0004885703050356298, 3.787271070168119e-05, 0.0004110265625876199, 0.001183122251487793, -0.00023213146903317366, 6.569325583836845e-07, -1.1085846848148315e-06, -0.00028412027445960826, -0.0004330380290839684, -2.9527692504489208e-05, -1.6696866414947128e-06, 1.1166917320400984e-05, 3.13430089840272e-05, 2.762390643095276e-05, 1.1391596377330986e-05, 1.2852052729724328e-06, 2.0288432165178264e-06, 1.4368556946304328e-06, 1.9192259244082526e-05, -3.8717799409426305e-05, 0.00024129380935446199, 2.879187893056531e-05, -1.1007565854275995e-06, 0.00010304967550065934, -0.0005203947097186371, -8.931137117585806e-05, -8.547021018807074e-06, -1.749443780891128e-05, -9.860473730978497e-05, 0.00027716035646348474, 5.9199779785908486e-05, 1.2712478715112893e-06, 6.038195941317549e-06, 2.713408214272773e-05, 6.029619170659485e-05, -6.253858133451887e-06, 4.097734120760802e-06, 1.274473797198079e-06, -3.71202491221076e-06, -2.4366689413374683e-06, -4.1839037935445655e-06, -1.3068669166530602e-05, -7.694514394991085e-06, -1.6046432221635902e-06]
    geometry_hash: "ff8277b01b1adde7"
    max_error: 0.0004391105729282252
    rms_error: 8.512992473974899e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "bifemlh_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 5
    coefficients: [0.42915588093385504, 0.05108336497841262, -0.009971954448056172, 0.0033690842660462116, 0.03037413230271132, 0.0004995062382617681, 0.010376440958232532, -0.0007016896756520195, 7.95920617118127e-05, 0.0002830161488794026, -5.970036839648322e-05, 4.440664332923702e-05, 0.00044357377800764085, -0.00010516139191306836, 0.003689306756912925, -0.002543841133758757, -0.00038403796892305344, -0.0008589939352153827, 0.00024329770851133048, -0.006720097859476568, 0.0022266783726929158, -0.0002627046040823682, 9.477537839670038e-05, -4.07939798835636e-05, 7.298472539975345e-05, 0.00026160523215795013, -0.0001324538257686392, -1.3486221499191887e-05, 4.052176493355244e-05, -2.0472574158847426e-05, 7.671301133379486e-06, -9.213787818162463e-05, 7.90921645578993e-05, -0.00024769601827361715, -0.0021536530207870155, 0.00011554811747200318, -0.0004983354107199778, 9.314745395741851e-05, -1.8329459912096854e-05, 0.00023527580334718905, -9.147506657378075e-05, 5.624302075786677e-05, -0.00019880126289290728, 6.392885296802504e-05, -0.00033646191237785445, -0.00031640035220268227, 0.00016738073435621713, -2.3376602391324862e-05, -0.00043266133243853876, 0.0002743472143899028, -1.78732724088957e-05, 1.911613567059573e-05, -8.623376884942004e-06, 0.0001842316664432804, 6.0270397307391845e-06, -1.2390999239947862e-05, 7.327307130132165e-06, -6.08446425000528e-06, 2.2526618312031178e-05, -7.355945208142778e-06, -5.630056124633644e-07, 2.6642104799806366e-06, -1.857165930703652e-06, 3.867472775045165e-05, -4.92035526132171e-06, -6.331417267155348e-06, 1.9603739738745376e-06, -0.0001719954923928099, -2.0435512933929484e-06, -7.162144353861047e-05, 2.9187595135877672e-05, 5.7634115437404364e-05, 1.4259709754149955e-05, -1.3705637650587078e-05, 0.0003241279162704448, -9.541501403399832e-05, 6.103322834505136e-06, 6.512950288389195e-06, -4.927212852577366e-06, 1.9189035035930675e-05, 5.4277346289915175e-05, -2.5533681765058105e-05, -2.1238935808290687e-05, 1.1368660665648042e-05, -1.9295695448665217e-06, -5.955058917247558e-06, 2.422848525546004e-05, -2.5453993937853068e-05, 4.230990979451438e-06, -3.7626623896482195e-05, 6.830602006561023e-05, -4.594914221538006e-05, 1.4442004075509949e-05, -1.528418758498934e-05, 4.9246009219183596e-06, -3.618740278532687e-07, -6.258651796799801e-05, 3.268652935696886e-05, -0.0006745235018143401, 2.375813100814974e-05, -1.179908934519201e-06, 8.840111665573101e-07, 4.649880165641894e-06, 1.160708703137129e-05, -7.295213591367431e-06, -2.9905863879387315e-06, 3.6766310633835876e-06, 2.221120896260179e-06, -4.0494739586730334e-06, 1.1673889596151226e-06, -1.9028298109902513e-07, 5.95943185752587e-06, -4.743182222905483e-06, 3.988700180045728e-05, 7.989040572044887e-07, -7.896034874427103e-07, 2.4498092238542685e-07, -4.055038995828396e-06, 8.642960226121001e-07, 2.2805486845253565e-06, 1.5685195334224498e-06, -6.935800321170828e-07, 4.499315075813354e-06, -1.5369162116668354e-05, 4.087791167155546e-06, -3.966737293385459e-05]
    geometry_hash: "26157a6b4c1b5c68"
    max_error: 0.00036129523385064477
    rms_error: 4.471092240000707e-05
    switch_max_error: 0
    test_samples: 3016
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
  - muscle: "sar_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 4
    coefficients: [0.5084289582174587, -0.06053055317351814, 0.025944523206195363, 0.004768165323734343, 0.014986235820221913, -0.008183583062045178, 0.0005224179133885828, 0.0028236314787796085, 1.8091344508922067e-06, -0.0017595115548726015, -0.00030970886025084024, -1.8594321867005748e-06, -0.0007043918773477372, 3.5762212777170974e-06, -0.00355386914870437, 0.0023113843311073344, 0.00022835048159228422, -0.00129574463048995, 1.0329877085166454e-06, 0.007864706266477731, -0.0005073158157906386, -9.769332147630927e-08, 5.480255253461968e-05, -2.1275630918804232e-06, 1.7065835446636496e-06, -0.0005079927374306423, 2.6728275113217423e-05, 4.3117864702679983e-08, 0.0001362111115497821, -5.257773291256808e-06, 6.673506965338758e-07, -0.0001225871694187103, -2.3504313512167439e-07, -1.3367074135978305e-06, -0.0007820007090309207, 0.00028051104995891135, 3.4411408867211375e-05, -0.0002066252081925344, -3.0409508447873114e-06, 0.0013134997441272196, 2.2762562847479568e-05, -4.439599283276945e-06, 3.853825869691304e-05, 1.8527037673149716e-06, -3.268068975559636e-06, -0.00028097489352810445, -7.040347006965938e-05, -3.735405598599144e-06, -0.0007610505082118719, -2.674301082435029e-06, -8.513859300918005e-07, -7.37129932499255e-05, -5.239416997453514e-06, -3.7977545296119e-06, -3.759209695760907e-09, 9.620037742830782e-06, 9.450774800371296e-06, 1.8818196053108314e-07, 7.698677848992141e-05, 1.2143335114634895e-06, -9.377414483024762e-07, 9.506847747665734e-06, 5.776281480268602e-06, -3.8882011052181995e-06, 3.802495001709768e-07, 1.0994119833776965e-05, -3.18698312835813e-06, -1.1505577035363119e-06, -8.092319941808976e-07, 7.793332133368668e-05]
    geometry_hash: "6bfc7fdb078e6da3"
    max_error: 0.0005756395627010691
    rms_error: 0.00014006483518070313
    switch_max_error: 0
    test_samples: 3016
  - muscle: "add_mag2_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 4
    coefficients: [0.22656969983745404, 0.030424110627952743, -0.039575996913122635, 0.0010235358951241353, 0.007666339506020323, 0.010527742889081423, 0.002601510055653805, 0.00029842366855672054, 0.00037194764467559114, -0.0008345509731497494, -0.0020918808581245627, 0.002394906604852975, -0.0008780383874556951, -0.0029932714544661384, 6.575326412547992e-07, 3.09777423204747e-05, 0.0009176700133786098, 0.00016598460240182877, 7.362017927696944e-05, -2.5004080698803474e-05, -0.00012149703840414462, -0.0009514414466941967, -0.00010506706709178432, -0.0008224954467662355, -0.00034335712859948395, 7.568019249896362e-05, -0.0004883369487893326, -2.9951325469034036e-05, -0.00028099462338138217, -6.404233754262662e-05, 6.426743924723868e-05, 6.8958689160336406e-06, 0.00011177190690790104, -6.049298340243363e-06, 1.0188605416184973e-05]
    geometry_hash: "8746115c32cce72b"
    max_error: 0.0004970438788119425
    rms_error: 0.00012929187677582975
    switch_max_error: 0
    test_samples: 3008
  - muscle: "tfl_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 6
    coefficients: [0.5044788091841578, -0.04704053371942855, 0.026572124640825076, -0.013881999411476342, -0.008164608873199556, -0.007746789979877933, -0.01387304420774335, -0.021544291225682244, -2.265129163749384e-06, -0.0011010431960301863, -0.0002358361524455732, 3.713270849927021e-07, 0.0037277883642115824, 2.3642507842287317e-06, -0.002080623426962616, 0.0010246864964197683, -0.00466128974278678, 0.0014947131613052085, 3.1064612419090393e-06, 0.0062801173721310334, 0.009200841396199094, -1.9953623152039606e-06, 0.0007650264312048057, 8.590888252949525e-07, 2.095839724498735e-06, -0.0003855348926172656, -0.00021747284102035483, -3.38212325259135e-06, -0.0011229917859220573, -1.9057859762938253e-06, -3.0944061766261017e-06, 0.0006170378707211937, -3.0074791502533916e-06, -1.540880413250388e-07, 1.451128670444691e-06, 0.00016512397015801204, -0.00017350623712251206, 0.0006684149736322317, 1.3163662209744886e-06, 0.00219717455908802, 0.0009851954246690713, -2.7948094204737817e-06, -0.0007607926485520574, 2.1964586394905782e-06, -1.6028341927204365e-06, -0.00022950091894884353, 8.141921618174171e-05, -8.449716782304675e-06, 0.003297743005955522, -2.1944305449167558e-05, 8.945669861961655e-07, 0.0009641363776181144, -7.841825120028787e-06, 1.1744474815046708e-05, 9.901433995912881e-07, -1.367609209257684e-05, -0.00011344673296215157, 5.15139637031883e-06, -0.00023812331628890422, 2.247102063388333e-06, -4.087330438574162e-06, 4.7468742891716236e-05, 3.850865472447957e-06, -6.6863864002100056e-06, 8.074923447154877e-07, -1.0076129349991562e-05, 5.614304502536713e-07, -7.018541415498741e-06, 1.4532289267171142e-06, 2.7402266618206953e-05, 2.3715799570208494e-05, -4.1980506671993615e-05, 0.00011380322178992594, 3.1530243777782907e-06, 0.00022354678061247684, -0.00032928077512025714, -3.232849718184453e-06, -3.923061426601902e-05, -1.000381576478715e-07, -9.559403880190729e-07, -4.69189438964505e-05, 0.0008590885724828806, -7.675873450080918e-06, 0.00162277117896687, -7.824706482685069e-06, 5.173376865557144e-06, -3.777079144481918e-05, -4.5115455102114025e-06, 6.345968800030414e-06, 3.138281429653846e-07, -6.442672899944734e-05, -0.0003024885377584975, 1.2075481364007257e-05, -0.00044710209453380245, -2.5267023345778866e-06, -6.401278410634976e-06, -0.00022562397771473973, -6.445739130368009e-07, -3.0968149086365927e-06, 4.855966229762804e-06, 8.271813252496755e-05, -3.749618449255829e-06, -1.975675006044231e-06, 6.6118111451876805e-06, 4.833984444354761e-06, 7.514786993710448e-06, 7.027993313567945e-06, 4.437769156907415e-06, -2.8972364628034885e-05, 3.112755120175058e-06, 1.6116115953052192e-06, -7.029289649268217e-05, 5.0938866223228445e-06, -6.894408098481269e-06, 1.1767122692384724e-06, -4.527926003295595e-06, -2.0089570002728056e-06, 1.5558404911625884e-07, -2.51207164734636e-06, -2.7362818182263787e-06, -6.623938442854795e-06, -3.517951730489471e-06, -3.037066376418729e-06, 3.264648643020791e-07, 9.01073327084048e-07, -5.2288731713198805e-06, 6.025753426116297e-06, -6.920846415479787e-06, 3.327274131044183e-05, 3.093602182028982e-06, 4.829028084843392e-05, -6.443902845811486e-05, -3.108881315692765e-07, 2.6995434335925944e-05, 4.378594151043639e-06, -3.3871838799299846e-06, 3.14452701321429e-05, 0.0004028720899139978, -5.98231897240402e-07, 0.0001694366313116554, -8.35608639782283e-06, 9.23575705891654e-06, -6.9657877178706e-05, -1.2279467511475175e-05, 1.1552117014815553e-06, 3.1618576212791466e-06, -5.5994880759738735e-05, -0.0002725426316771404, 9.489828413730146e-06, -0.000195323452551223, 4.053662057478303e-07, -1.2187943613447667e-05, 0.00020759426539654092, 3.22609256111837e-06, -1.0040151949940168e-05, 2.220721185435179e-06, 6.160847624623576e-05, -3.8040857591042094e-06, 2.0387312190203444e-06, 1.9069483274932368e-06, -3.832493890383046e-08, 1.44354610828552e-05, 1.632906804728667e-05, 2.3082094544663166e-06, -8.052929065441025e-05, 3.986315832406302e-07, 4.162323587519884e-06, -9.226207862603107e-05, 1.2606695119383103e-05, 4.088693920835125e-06, 2.018112034418614e-06, -0.00011231457550134108, 3.0203953407097716e-06, 3.8020831573982658e-06, 6.837482664745257e-06, 6.680673795067434e-07, -1.2104090560240816e-05, -4.712262843913123e-06, -2.7932843614743727e-06, 8.160585353222712e-06, 6.787327448298085e-06, 2.869581451223746e-07, 1.4176151835652457e-06, 7.54760024925463e-06, 3.117231370226604e-06, 1.5495500070990296e-05, 4.627067950655152e-06, 1.7371713930326567e-06, 9.24864691656858e-06, -6.938914314498419e-06, 2.615362554599863e-06, -2.9892662680672772e-06, -1.198819390236779e-05, 2.639067911006011e-06, 1.7581747437090508e-06, 6.675466596164368e-06, -5.160146165911513e-07, -1.575585221148836e-05, -4.1778741453837914e-06, -1.3072132662711353e-06, 1.5082017550767257e-06, -4.300093180310013e-06, 2.265262432953049e-06, -2.436993743014977e-06, 2.238085114630998e-06, 2.129602612720469e-06, -2.5635785218412526e-06, 8.649571895759856e-07, 5.956693228918606e-06, -4.6254858785497015e-05]
    geometry_hash: "d852cf9a8525b99c"
    max_error: 0.0006269265693157888
    rms_error: 0.00010026862533833196
    switch_max_error: 0
    test_samples: 3016
  - muscle: "pect_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 4
    coefficients: [0.09908951013092338, -0.014493271723717937, -0.024426035184969188, 0.0009229857511999914, 0.0031414021955573656, -0.007335076442685991, 0.004328068486445095, -0.0015392339382644111, -0.00029003201018651755, -0.001625383409500722, 0.0010102006650673132, 0.001660362572784942, 0.0011466401533069832, 0.00044462680556097307, 0.0001595589547050046, 5.094361886839521e-05, 0.0003307643008987941, -0.0004736495778561801, -0.00010982400314814393, -1.5950968889796662e-05, -2.4573223988290633e-05, 0.0006770446514722529, -0.00018352291916717107, -0.00030068719284242606, 0.0007967952951316133, 0.00014552276971924167, 0.0001235175175020059, -9.919000766796524e-06, 0.0002942346708358312, -7.833582346517586e-05, 3.847297274458064e-05, -5.704474334412726e-05, 0.00015574767805271158, 5.8167168879879094e-06, 1.5678574455307428e-05]
    geometry_hash: "5d09d80544e51555"
    max_error: 0.00039985570776834845
    rms_error: 7.505809256428172e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "grac_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 6
    coefficients: [0.44288745409027314, 0.02086422767044293, -0.04013589460764807, 0.002457719188071439, 0.037017329070314665, 0.01052558359006148, 0.0036794451543516026, -0.0030151299297109806, 0.000928709943537393, 0.0024225709698798246, -0.0008658742609779367, -4.453698102188365e-06, 0.001011806117053716, -0.0010382109773356062, -0.0017446458572612008, -0.0013200834293968327, 0.0016767235920648817, 0.0003963093830619314, -0.0002167592938946288, -0.003120500870698498, 0.0009515352037959516, 2.471046145555768e-05, 0.0005003718577708367, 0.0002710333169996361, 0.0008249564388293938, 0.0009816765717351886, -0.0005929153751661189, 3.283823492565933e-05, -0.00010714147704838044, 0.0002084616044082963, -4.927878877702299e-05, -6.831595742999648e-05, -0.00012621730491297478, -0.0009109351287036897, -0.0022272204776072274, -0.00029318462979650015, -0.00029579958559556, 0.00017758658918199424, -3.0194007549705892e-05, -0.0012530232179082277, 0.0005588611122706574, -6.572527746226811e-05, -0.0001671889186012402, 2.4205666549515936e-05, -0.000145495849761986, -0.0002461145164245943, 0.00015732946276368802, -3.2983722052961366e-06, 0.00027345576523532013, -0.00029846609033118014, 8.74090925478541e-05, 8.387379681729115e-05, -0.00016540607352743286, 4.239380304712482e-05, -4.482079744565644e-05, 7.338348490424546e-06, -9.563710234279149e-06, -9.633668009312354e-06, -0.00010501020855777597, 0.0001726423989997234, 1.289452706489716e-06, 2.4406177308973486e-05, -9.636836027342387e-06, 0.00017462015050427374, 9.562333060807333e-06, -1.26888134010896e-05, 3.0514957271118645e-05, -5.617378621567825e-05, 4.4802742426417994e-05, 3.307465314268103e-05, 4.140500208814571e-05, -6.119423393869189e-05, -2.4799696018376703e-05, 1.2705172134917946e-05, 0.000222621333812957, -5.7759101026199146e-05, 9.881954340475634e-06, -2.6079969534118657e-05, -1.938824352809894e-05, -5.0480071274718174e-05, -9.974318637626412e-05, 5.102706490915296e-05, -1.7079866937841637e-06, 6.51399744486232e-05, -0.00015359589025205217, -1.2715496201756409e-05, -9.443617715156618e-06, 4.376864620590771e-05, 5.910581484642993e-05, 2.7934329135463054e-06, 2.3221926783254216e-05, -8.41561272330775e-06, 9.579392158457264e-06, 3.447929097541521e-05, -4.62563419595673e-05, -5.706121007463491e-06, -2.3802947120116367e-05, -2.4538843892942493e-05, -0.0002885705591427173, -4.825478032448873e-06, -6.567170204446216e-06, -6.411761366743794e-06, -0.00013688903579990182, 1.1064558493537634e-05, 5.0390538392291406e-05, -8.075236021642829e-06, 7.142936166801419e-06, -3.6156446716597676e-06, -1.206179583422193e-06, 6.989681089803265e-06, 3.7499244537779836e-06, 1.8743949755367522e-05, 5.372512658905646e-06, 0.0001353531986187846, -3.3508697680250955e-06, 4.426074606304502e-06, -4.201408028336178e-06, -7.86069126325736e-06, -1.5425277302903483e-06, -5.1096183891260485e-06, 5.729305321738393e-07, 2.2471672111512263e-06, 2.5049538670929246e-05, -2.0572444792821014e-06, -4.837691473087994e-05, -0.0002115513651301172, 3.172299150272804e-06, 1.4952080116522606e-05, -1.6277879971966523e-06, -1.4697186561707087e-06, 4.054963520679984e-05, -4.0046404816430454e-05, -3.449015086523058e-06, 6.460125975297362e-06, -3.1875534789752168e-06, 6.205149933687264e-06, 2.9930327227377813e-05, -1.8672323352252018e-05, -5.608687414133895e-06, -2.195926525239187e-05, 3.067908549618877e-05, -5.709308787272378e-06, -1.9169759670047173e-06, 1.0226093512875396e-05, -2.892375903926017e-06, 4.892245728164182e-06, 7.028474817417388e-06, -1.2553090873981862e-05, 3.957342630904453e-06, 1.8492610934474805e-05, -1.3739943912551274e-05, 4.827014360949213e-06, -1.1801415414832495e-05, 6.56906401057886e-06, -0.00011157245011103833, 1.7074733120970295e-06, 1.3025837890221012e-06, -3.893905822356823e-06, 2.668770692297184e-05, -5.752207609118532e-06, -1.9574403584313107e-05, 7.653958992118458e-06, -6.059241476286638e-06, 1.5910571025694576e-06, -3.0393096233328663e-06, 6.341164797115215e-06, -7.145418043436804e-06, -2.622909873227329e-06, -2.187696996771236e-06, -3.986384581504342e-05, -2.2500572827134945e-06, -5.142701639154245e-06, 5.8388093592413846e-06, -1.4435319035675489e-05, 4.1047550984151635e-06, 1.2086872926625573e-05, -4.156937384619367e-07, 3.777245578945303e-06, -2.6419584283706797e-06, 6.024892807785831e-06, 6.249900301497178e-05, 9.602084274521491e-05, -1.748588257387718e-06, 2.888986238771545e-06, -1.5965051490795603e-06, 2.171903181612101e-06, -3.1510882659431452e-06, 1.0770436365982914e-07, 9.17442464555307e-07, 2.2627494478181634e-06, -1.8963285515654297e-06, -5.263952029025512e-07, 4.700395054238503e-06, -2.442852455460611e-06, -1.8802931554972023e-06, -4.1547711742912695e-06, -3.3840848047413786e-06, 5.859854464656922e-06, 9.238560143834291e-08, -2.359039269383009e-06, 4.784815428617829e-06, 1.5174487669434988e-05, -1.220652584818049e-05, 5.146531320942454e-07, -2.643034912575084e-06, -1.669475760592972e-06, -2.674795909457566e-06, -2.0372109660184115e-05, -9.70387308771488e-05, -0.0001655420847390618]
    geometry_hash: "4084cf6739a0b221"
    max_error: 0.00029374354176070483
    rms_error: 6.520763390176546e-05
    switch_max_error: 0.0035896777660191503
    test_samples: 1747
  - muscle: "glut_max1_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.21154520055126355, 0.031054514841018722, 0.015038892804191961, 0.0010495416390238475, -0.003981291104174439, 0.000730795782839492, -0.02235036290830134, -0.001807176079679999, 0.012118694070752611, 0.001710836505132542, -0.000797754641777565, -0.004542224828808847, 0.0032279029358697957, 1.72057633496683e-05, 0.002839456292710085, -0.005188579338038384, -0.00017125782699421024, -0.0001571753459029172, -0.0025050546763940394, -0.00029331684600092487, 8.774745316850238e-05, 0.0003596870355855957, 0.00026163361610026374, 0.0007828573970340523, -0.0044374596958315525, -0.00021037509333206105, -2.762973650907357e-05, -0.00042990686329809694, 0.0016923282259905035, 0.0009460203863116978, 1.739246045706355e-05, -0.0001373768079290477, -5.797793966651191e-05, -0.00025314868380649485, -2.1552060549449602e-05, -8.404149436454902e-06, 1.515266720688201e-05, -9.440957636080553e-05, -9.339551432334389e-05, 4.353795689050389e-05, 0.0003866797880911408, -4.520239315093472e-06, 0.0004362627816382602, 0.000593378029652891, -0.0004895098830045138, 2.1791458834041335e-06, -1.1723847956770256e-05, -0.00021649511381804283, -0.00018306428975615037, 6.03597667656782e-05, -8.325376751456982e-07, 1.0915372527683605e-05, 3.270673781193826e-05, 4.9365327688002315e-05, 8.604149927759789e-05, 1.746701622159982e-05, 3.538027284997437e-06, -2.3505161729920268e-06, 1.952922058336668e-05, -1.8902838451889413e-05, 0.0001189484626814653, -7.31505135519033e-05, 6.0742551324406095e-06, 4.880002188423269e-05, -0.0004760518752549092, 9.71928075696892e-05, -2.3047728240344645e-06, -1.92240853904501e-05, 1.586000629921681e-05, 0.00036744385928560736, 2.7496780940091124e-05, -1.4530196076870384e-06, 3.927725552944184e-06, 1.5972334452477044e-05, -6.33589097898204e-06, -0.00013923082178741615, -3.0538534203050744e-05, 5.027781991085248e-08, -1.373529446394947e-06, -2.485244960123931e-06, 7.849876649831939e-06, -9.872752439563169e-06, -1.5343482168329052e-05, -2.2752917913920712e-06]
    geometry_hash: "16842afe124744d8"
    max_error: 0.00044991830448681824
    rms_error: 8.069097090590194e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_max2_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.2297851681583107, 0.037516769245312685, 0.009215186696715503, 0.006882305549832872, -0.004000879761388363, 0.008145737705925051, -0.015000720178814946, -0.0014984229039241498, 0.005050213594812896, 0.0032927295404766273, -0.0009059950563124438, -0.003517820975395154, 0.0007819765232208338, -0.002875189050251701, 0.00920742846958978, -0.003228395447207885, -7.158627612548304e-05, -3.418214669065965e-05, -0.0006783469425401601, -0.0005244549625245089, 0.00013179728203485203, 0.00025356644509460396, 0.00029227924870172805, 0.0012854041444989583, -0.003094451814863206, -0.0005121626161623089, -4.6020548617025056e-05, -2.2374403299436882e-05, -0.001456318180515588, 0.0009906457863248042, -1.9458383974257708e-06, 5.211738827811444e-06, -9.152114328116487e-05, -0.00017439919361280197, -2.472885326667871e-05, -2.2045545209177406e-05, -2.7164295457482928e-05, -8.650138796826743e-05, -0.0001273517818657425, 1.8639692503899432e-06, 0.00020733073246911087, 3.7575643701053775e-05, -0.0004012089886055951, 0.0014066853696066317, -0.0002743784177872145, 2.730334298684678e-05, -0.00012640229851335825, 4.5873695376822726e-05, -0.0002749373788068901, 1.5149491738507038e-06, -2.1627694256324115e-06, 9.769205199420556e-06, -1.9439468859827236e-05, 5.552150401561855e-05, -1.6783559959886465e-05, 2.662741729997988e-05, 5.788527700430884e-06, 4.685025109107141e-06, 2.9489453664016328e-05, 1.6080696190558143e-05, 4.089646029941914e-05, -2.1448006577947658e-05, -4.021903926976262e-05, 0.00032611441354402386, -0.000451690640192794, 2.351886084440913e-06, -1.9542036641077264e-05, 0.00010630035951955023, -0.00014177006885933346, 8.145605833269015e-05, 6.64433794461544e-05, 3.642402368670132e-06, -1.4706996465662355e-05, 6.186417484739332e-05, -4.784464272378139e-05, 8.309936151667024e-05, -4.2467925254305944e-05, -1.4713292119115946e-07, -2.3961571040523812e-06, 2.7259411641151544e-06, 1.3203843106876533e-06, -7.737530511525891e-06, 1.5284601118120302e-05, -6.2413223690512565e-06]
    geometry_hash: "b7fe580bc7a9a3d0"
    max_error: 0.00041689020928634135
    rms_error: 8.229492428270519e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_max3_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 7
    coefficients: [0.274489726337112, 0.05627199641489717, -0.024071994204126246, 0.011819677069216415, -0.0032310407502027945, 0.02186588196093834, -0.007012899746120069, -0.0019833033670120506, 0.002886710942634732, 0.0014818978071830552, -0.0017994995375906207, -0.004951363742219146, -2.0126974630060692e-05, -0.004362785606800522, 0.00432041676534815, -0.0004496612163661188, 0.0006273351485807052, -0.0009330505928753041, 0.0004426457272344023, -0.00042719251102368676, 0.0002548427771745705, 0.00037954368215867686, 0.00018718700886383196, 0.00010124314436799642, -1.8082257108691868e-05, -0.0005573060800978143, -0.0008884263945352646, 0.0013013216425504348, -0.0014805638620399716, 0.00032147599762594593, 0.00013154715973500244, -0.000286450396592655, 0.00033197739795106556, -0.00019942144843916506, 1.1720561394139084e-06, -4.160240139767105e-05, 2.9992449270659016e-05, -4.846461553784457e-05, 0.0004680284182251272, -0.0004160192429998435, 9.663628864488359e-05, 0.0003743294484244549, -0.0005628948394667089, 0.00038879570512889987, -2.3929148988049478e-05, -0.000201420373218383, 0.00043623910082791426, -0.0004930187794085665, 7.193042862484633e-05, -2.373736002978712e-05, 2.583670512638324e-05, -8.021287913878254e-05, 8.545258228608504e-05, -2.3421577875433213e-05, 8.57670661376354e-06, 7.928063513864372e-06, 1.1189677129240873e-05, -4.12582995215372e-05, 1.259706706761593e-05, -0.0001574697719990258, 8.808497222355811e-05, -1.0880408830987618e-05, -7.634083536434533e-05, 8.441097672378272e-05, -3.055075715640317e-06, -5.357367161556846e-06, 0.00013389673350541073, -0.00028337834500245134, 0.00025994844219198753, -9.726639533521088e-05, 2.2026785629853902e-05, -4.6475762417754985e-05, 0.00014574054426768287, -0.000143714355800726, 5.3934107658817864e-05, 6.571146752922097e-06, -9.188484088369634e-06, 1.8540830827169742e-06, -1.4435166335461948e-05, 1.4379792806754363e-05, -2.054723722982487e-06, -7.923000264246065e-06, 8.760492328998352e-06, -1.678230961978885e-06, -3.432871161782344e-06, 1.843250937846255e-05, -3.4022868786572714e-06, 3.820697072246653e-05, -9.053635444141636e-06, 2.8643174921999364e-06, -1.0101262061471582e-05, 2.3657403939163796e-05, -2.537213778168046e-05, 1.5023447369268962e-06, -7.136680954711642e-05, 0.00014089346715942535, -0.00011983453458307735, 5.393230046144483e-05, -6.169610482029974e-06, 3.7792936259933954e-05, -0.00011173660460686254, 0.0001069483101673789, -4.468165615390765e-05, 6.246941429344055e-06, 2.291791558958752e-06, -6.531056356862241e-06, 3.113417263938394e-05, -3.0428445261977605e-05, 7.557400314284671e-06, 1.2924447303437398e-05, -1.1390546866681175e-05, 1.8609419718278728e-06, -2.112496296794815e-06, 2.2100265077885806e-06, -1.403524993743185e-06, 4.665987289126868e-06, -6.186719186079204e-06, 5.0223370590458304e-06, -1.3642043955500085e-06, -6.935441692227046e-07]
    geometry_hash: "3b7090745759d3ff"
    max_error: 0.00032306835117723587
    rms_error: 5.0436255165855936e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "iliacus_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 14
    coefficients: [0.18915521630645693, -0.03754229145435225, -0.006964307250287911, -0.002787310946739628, -0.0007003583339261272, -0.007298977945173816, 1.436377184195274e-05, 0.003363567359291485, 2.3624976255574796e-05, 4.8819532759429944e-05, 0.0016038952628148774, -0.00040709325341958135, 0.00044585654432151414, 0.004067581609711443, 8.079150669987222e-05, -7.352774337200348e-05, 0.0007351903757431067, 0.0003091193710356356, 0.0003182674121716104, 7.845910464149626e-05, 0.0007374495610561307, -0.0008776388374254808, 0.00011380605127719275, 0.0001122747657077315, 7.313349362939405e-06, 6.547800701875662e-06, 0.001051751020937271, 0.0003898051357121486, 0.00038378710948644553, -4.339597128320326e-07, -5.9508597383932306e-05, 9.470049694442658e-05, 7.360042693236629e-05, 1.0658821069540019e-05, 2.7735578495911056e-06, -0.00017220752867327317, -0.0006718678322223058, 0.00013518378238504898, 0.000527118337205896, 5.962145150074226e-05, -3.3868619267339205e-06, 0.0004539227475731417, 6.60702785589192e-05, 1.4362524401788861e-05, -1.1272487418558309e-05, -6.355424189190633e-05, 0.00014934231276902122, 0.00010177157250814614, 9.569942448882679e-06, 1.954713836931648e-06, -9.462746445092684e-05, -2.1657402193229383e-05, -2.5814354382310566e-05, -5.478978086196216e-06, -7.188793481700176e-06, 1.2048293801565738e-06, -0.0004070195603520075, 0.00033263290793899186, 6.251201490534732e-05, 0.000413768716042045, 2.5358690497737476e-05, -7.149415333079336e-06, 0.00027009435759607734, 5.097924045046626e-05, 5.512978908449346e-05, -2.547657278902298e-06, 1.6821126110487684e-05, 7.596125724626239e-05, 3.7732211623074605e-05, -6.911129806490531e-07, -2.846665141561075e-06, -0.00015799194572675048, -3.0129945864068488e-05, -2.931618770744737e-05, -1.2787323026759264e-06, -7.483556256154905e-06, 1.8682198457353917e-06, -2.342908626647142e-05, -3.0342225259504827e-05, -1.7331646659225713e-05, -6.702783652142692e-06, -9.930542576455016e-07, 1.9535973876018298e-07, 2.2059920763246736e-08, 4.290504481427738e-05, 0.0005322277711135127, -2.6922858422910853e-05, -0.000201321254900695, 1.181876399160706e-05, 6.304457341750208e-06, 0.00017709943598330236, 5.1635964366074446e-05, 4.131919437093952e-05, -4.72928544553661e-06, 1.1955259811934013e-05, 3.5133900735656123e-05, 2.4765915943041693e-05, -7.889273087007872e-07, -3.893105674298512e-06, -0.00010076320700125858, -1.2873835597440394e-05, -9.199359742884937e-06, 8.192331267488762e-06, 1.8864447414987004e-06, -3.1693227445943412e-06, -4.8186041263885296e-05, -5.5555104780052384e-05, -3.543820622393256e-05, -1.034171313412174e-05, -2.207330340875419e-07, -2.879660481439332e-06, -3.2225297923388525e-07, 6.1273753241311705e-06, -9.019413606640483e-06, -6.072786610870938e-06, 1.3197404341487335e-06, -4.899339893052155e-06, 4.362291465552269e-07, -1.4254066417192294e-06, 1.7352576879117855e-06, 0.00029514202711119, -2.933567278314381e-05, -2.8080017031068022e-05, -0.00031916033868655165, 1.3315451416624211e-05, 9.094945875480149e-06, 6.150414916074636e-06, -1.8865002198881312e-05, -1.931520500944096e-05, 1.592251147251695e-06, 6.629454785889412e-06, 1.3815583293560837e-05, 1.2998131237459198e-05, -2.5507113101779346e-07, -8.488777918359675e-07, -6.162488701144913e-05, 2.4591349626038264e-06, -8.071220683841883e-06, -4.484173773931161e-06, 5.074400390381479e-06, -2.0655174161338568e-07, -4.0878978061860096e-05, -3.9728135605130474e-05, -1.7488879672825416e-05, -4.54032832048596e-06, -5.35365820974429e-06, 1.6074392875015944e-06, -1.2575890472926747e-06, 1.2898991320783964e-05, -1.7385649369912508e-05, -1.2486578860648497e-05, 1.9688500353557837e-07, -2.304333092106261e-06, -1.1491157138512976e-06, -3.4805628610099654e-06, 6.979821787698714e-07, 1.256995473175289e-05, 7.95730173196524e-06, 2.181512825616664e-06, -2.8213872309606136e-06, 5.779765127097591e-06, -2.012010035044237e-06, 3.4505605221963234e-06, -1.803743088198789e-06, 2.270677237501194e-06, 6.237451714153905e-05, -0.00033350708101591466, 1.5164615162817005e-05, 2.3925887428442884e-05, 6.301067894469931e-06, -3.0789148134223976e-07, -7.434133935360468e-05, -4.704905965154337e-05, -2.5133128688237595e-05, 2.563937096147559e-06, 1.705941147262197e-05, -4.653740758871907e-06, 4.747074332152312e-07, -4.176340903962894e-06, -1.4075593149119952e-06, -3.970235029022758e-05, 7.123857113144888e-06, -1.4268721741822033e-06, -3.887492131200685e-06, 4.130651090427193e-07, 1.7023580688812884e-06, -2.564507761692398e-05, -2.9827012193428532e-05, -1.1947152222792513e-05, 3.1897628678521673e-06, -4.4773037652640035e-06, 4.530310657525063e-08, -5.605024335516922e-07, 8.04631474577014e-06, -1.1818784377829926e-05, -1.0898137009523333e-05, -1.361073577063269e-06, 7.324029442739629e-07, -7.420360244996524e-06, 3.519751123239546e-06, -3.697221641824362e-06, 1.5644692735588207e-05, 7.506519247744918e-06, 7.07184952792955e-06, -2.507448344833734e-06, 1.9434988647584712e-06, 2.178285779308979e-06, -1.1499689810359106e-06, 2.3847821600807795e-06, 1.0837673214213108e-06, 1.2191009029073542e-06, 1.1378564434626362e-05, 6.0377069456973715e-06, 7.780887449236509e-06, -1.1542712894604308e-06, 2.4787757138203245e-06, -5.112789264848204e-06, -1.0660411412803746e-07, -5.459979336445824e-06, -2.6518142447071503e-07, -0.00017053085560558634, -7.143271427433476e-05, 2.305687956201343e-05, 0.00020650510618587466, -4.448154904881682e-06, -2.433993924640193e-06, -1.9514754299483053e-05, -4.6034407510133975e-06, 2.1287478014923325e-06, 1.9780044137358584e-07, 1.4320441072629707e-05, -1.4551796859466702e-05, -8.497244602048045e-06, 5.5262127627946777e-08, 2.089236047705328e-06, -1.388259078340353e-05, 5.523716899480433e-08, -3.253787922647177e-06, 5.299934434258856e-06, -5.3767011314613565e-06, -4.180631876866706e-06, -1.8493021623365185e-05, -1.795649133954855e-05, -1.358445635191178e-05, 1.0236508956537228e-06, -4.411358100182219e-06, -1.2840168636931707e-06, -4.702263568954592e-06, 3.066810228550439e-06, -4.912101783494123e-06, -5.413931086563508e-06, -6.531200114892818e-06, -1.1380546955275093e-06, -1.1674296935492323e-06, 4.852175377630481e-06, 3.271782357860336e-07, 1.0686181248477334e-05, 4.57688690597157e-06, 5.582309014840787e-06, 6.809037857239668e-06, 2.7123732003335983e-06, 5.450636877290352e-06, -5.8615774024504275e-06, 4.370692955725447e-06, -4.174720777639527e-06, 4.100395701731474e-06, 1.6798488796385292e-05, 3.434424885961016e-06, 9.05326301725843e-06, 1.1057243116496807e-06, 6.695177145184943e-07, 7.990842046002154e-07, -2.6913523655221197e-06, -7.7114199849098e-06, -2.539359535606634e-06, 1.8368330683333558e-06, -7.74985646186167e-06, -2.330896383266084e-06, -4.042831110783078e-06, 1.3567046846267808e-06, -1.7104619346356355e-06, 2.518176429736221e-06, -1.894105287372743e-06, 1.2025771024848111e-05, 2.398876813115014e-06, -7.700573468837618e-07, -8.571929368031537e-05, 0.00018938965565357368, -4.7859132792713646e-06, 4.117788108761961e-05, -3.3042226202007485e-06, 1.529225936350438e-06, 3.9038773659694625e-05, 2.382936754535295e-05, 1.1273447425465427e-05, -3.6397844971163446e-07, 5.972888943384518e-07, -1.2460000205717389e-05, -4.562639685203755e-06, -1.2976919272453413e-06, -6.427333226700939e-07, 4.75267216557746e-06, -4.4842333124009955e-06, -2.762267567239701e-06, 1.693229834840458e-07, -6.892040664451368e-07, -3.6771051639909135e-06, -9.772074513041722e-06, -8.422486259436305e-06, 1.087888786468908e-06, -3.4457002653142085e-06, 6.358700913163644e-06, 6.698586603151983e-06, -1.3442260702441048e-06, 1.5983192570967859e-06, -1.763759861314656e-06, -3.774155404658435e-07, -6.281784061666802e-06, 3.350858568022466e-06, 5.142981000820292e-06, 9.492323234500297e-06, -1.9258673707156113e-07, 1.2437670013088491e-05, 6.323408650294575e-06, 1.5975759950553602e-06, 8.587494838960592e-06, 1.2437578851516584e-06, 2.852411590144411e-07, -5.138602058851692e-06, 1.1016639183194334e-06, 1.8261920407966037e-06, 6.0103617551458705e-06, 6.560726224718897e-06, 1.1733799091605383e-06, -6.641414826700643e-06, -2.4856645828800908e-06, -5.462927257186351e-06, 7.034932366219682e-06, 3.6583173354949833e-06, 1.6046762468383732e-06, -7.536767947111399e-07, -1.942405238280588e-06, -1.7422059209520251e-06, -4.955183283587714e-06, 1.5536676500904227e-07, 2.707045210444608e-06, -3.0250357569068584e-06, -1.3610816322658867e-06, 2.447939463202261e-07, 4.015337386240985e-06, -3.995726912320184e-06, -1.8574063087706242e-06, -1.5912896651727918e-06, 3.6624739275037657e-06, -2.8978652442097987e-07, 6.399826846795017e-06, -1.5408881621846176e-06, 1.7442914361974508e-06, -3.3519851100792863e-06, 4.450272997156073e-06, -1.9395348789004982e-05, 2.2366579909699827e-06, -1.2496840516384284e-06, -7.324157809162898e-07, 8.278392574826568e-05, 9.970408216288417e-05, -1.4255974693305542e-05, -0.0001189605231713035, -3.105812644553493e-06, 2.1127744906796693e-06, 1.572246765183006e-05, 3.063728683236293e-06, 1.6321574305366203e-06, -9.936261036487947e-07, -4.188365393588266e-06, 3.910698390759868e-06, 9.109103018969022e-06, -3.473636126016847e-06, -1.5882043801045248e-06, 3.0719682486177386e-06, -1.77034495337199e-06, 7.237378172216576e-07, -4.4035827631941975e-06, 1.8890872578704349e-06, 4.751432492134577e-06, -6.214696138464961e-06, 5.594868361067994e-06, 4.999700755633206e-06, 3.076238504720566e-06, 1.7247181714751352e-07, 5.347506285879462e-06, 4.884850548507046e-06, 1.8926762424415808e-06, -5.5877434362790824e-06, -2.197004422496209e-06, 3.4870384586920947e-06, -4.506859368817625e-06, -9.243607147468247e-07, -1.6224292461170203e-06, 5.407690968236678e-06, 1.096386972384536e-05, 4.4224707202221235e-06, -2.3816564259492506e-06, 2.9768614817955e-07, -1.6281879600081488e-06, -1.7272766914969597e-06, -1.93529590919497e-06, -6.687362952620412e-07, 2.3329415841843624e-06, -3.2165153565821996e-10, 6.889344149664841e-06, 4.020992780889173e-06, -6.883440060589289e-06, -2.568235781528405e-06, -3.1215061852307394e-06, 3.859002211516568e-06, -8.629740437982073e-07, -6.930622361744387e-07, 1.4969531828946762e-06, -7.752247796458033e-06, -1.1033268925914537e-06, 4.698639599911271e-06, 1.0922754347754034e-05, -1.8333325110287578e-06, 3.3619714649041996e-06, -1.22670824971278e-06, 8.378651504873633e-06, -1.5670674122579228e-05, 5.442540507377501e-07, -8.705830782906013e-07, -4.268324585799564e-06, 3.966235328717422e-06, 9.70286298808148e-06, 1.6689209414008e-07, 5.049894868931919e-06, 4.171777437144383e-06, -2.758968748625707e-07, -6.601257743683845e-07, -4.4515555640938445e-06, -1.7899563854657674e-06, -4.907685309640813e-07, -1.6591362644614326e-06, 7.301924616589873e-08, 2.5649258830920515e-07, -8.38612603737309e-06, -1.4579037335303338e-06, 2.453701796583649e-06, -2.2504011871458623e-06, 2.0841377547082396e-07, -5.905139380153603e-06, 1.6831967688810405e-05, 6.524392893246127e-07, -1.2708248757066062e-06, -3.28333551008447e-07, -9.059132468505477e-07, 7.745803586832092e-05, -9.2726137161767e-05, -5.022958439724391e-06, -5.970175241527817e-05, -1.0566644387739122e-07, 1.927521394534651e-06, -2.4788930733214187e-05, -9.108185713032158e-06, -4.659342978399587e-06, -1.988624348814736e-06, -1.2330169100764553e-06, 5.218638423533419e-06, 3.065567368704214e-06, 5.19130848780146e-06, 7.022306841168935e-07, -8.486489116334636e-06, -1.4389985061620882e-06, -5.284435822380399e-06, -1.8006887459425322e-06, -6.1504021485155265e-06, 2.5806336777429885e-06, 9.991430812294555e-07, 4.31261728436163e-06, 2.4273935606389082e-06, -2.7258771229943615e-06, 3.558519519851006e-06, -8.161310272843749e-06, -8.114594370260173e-07, -7.843356780020315e-07, -2.4407384104120574e-06, -5.015671629587257e-06, 1.6050977621495278e-06, -4.363797897125092e-06, -9.196713192730243e-06, -2.3538745472836328e-07, -9.471867338005983e-07, 2.5133766856199764e-06, 1.0946625222266972e-06, -3.919342379503282e-06, -5.714916231399092e-06, 1.1759090526449436e-06, 2.59993010168327e-06, -3.47998995776479e-06, -5.589567932625489e-06, -2.103102807623334e-06, -5.914287200965098e-07, 1.087107469897523e-05, 5.350248206285707e-06, 3.7810740622353403e-06, 7.88677408761129e-07, 5.099061568721309e-08, -2.561782868966773e-06, 3.4267780156504543e-06, -1.8441628307053014e-06, 2.2214536734433977e-08, -2.072564278362238e-07, 2.2947762206121843e-06, -6.897867713966629e-07, 8.96727446979241e-06, 3.0156103982810436e-06, -1.1858021103264045e-06, 3.207360027191099e-06, 3.0701546222091974e-06, -2.8644467564050866e-06, -1.2669664483089707e-06, 2.538831329225947e-07, -7.728791995786424e-07, -3.043074571723829e-06, -8.800828249010224e-06, -4.868542186465221e-06, -1.2212292085560802e-06, -6.3166978242036764e-06, 2.20945024051537e-06, -2.9187786179620517e-06, 5.6064465379425765e-06, 4.1579491518769047e-07, 1.0925395467869794e-06, 3.704976650551742e-06, -7.08151626246729e-07, -5.3734945567962055e-06, -2.6721412065189093e-06, 1.9189253888951912e-07, -2.8265489222735452e-06, -6.271291551931942e-07, -1.053023572052927e-06, -1.3371618178873057e-06, 8.290298310862245e-07, 5.922387995757412e-06, -3.1452245958214084e-06, -1.099396736412588e-06, -2.6130884483452435e-06, 2.1817414020943216e-06, 1.3358012035062752e-06, 5.57625651001716e-06, 2.8922571091527427e-07, 9.730335471102332e-07, 1.472393745771918e-06, -1.5738030931759893e-06, 2.000407545486576e-06, -1.822036693167969e-06, -9.736190632474495e-06, -6.759512254459195e-07, 1.4625637693719865e-06, 1.367970864366581e-06, 1.5177987786873108e-06, -2.940920911045146e-05, -8.928861869125211e-05, 9.898381297058708e-06, 5.717930049581646e-05, -1.349155202700973e-06, -1.6729517344540527e-07, -2.0071691177355582e-05, -8.283100862683018e-06, -2.1749814851297663e-06, 2.474292473924709e-07, 5.473193963270619e-06, -1.027677870675038e-05, -4.000542480082459e-06, -1.3956600136535017e-06, 1.3842616856888149e-06, -3.6531456008210926e-06, -1.2840586238791754e-06, 5.354540509846567e-07, -2.9699550236978378e-06, -2.7773254798601074e-08, -1.7708155839727025e-06, 3.5271755146328787e-06, 9.117463472293785e-07, -3.262062227621061e-06, 7.886817390899671e-06, 4.337640351481931e-06, -1.170351142192876e-05, -1.420514986300469e-06, 1.6722715377116835e-06, -2.8709337277608956e-06, -4.548404903017699e-06, -4.5087596506467485e-06, -6.147329111110129e-06, 4.206126411880403e-06, -8.336306406834429e-07, 1.2408412795468641e-06, 5.1997543394821515e-08, 2.268429374053028e-06, 2.7246577260440323e-06, 2.5729450806755605e-06, -2.9798985122634025e-07, -9.489848983022353e-08, -2.683448693592641e-06, -8.667135826827248e-07, 1.067713370022161e-06, 1.7342353370959134e-06, 9.099790777719057e-06, -2.771488955724379e-06, 9.912364993028229e-06, -4.273092758057024e-06, -1.8538947200873763e-07, 6.685423664636906e-06, 3.0244778549522136e-06, 2.580553985988509e-07, -5.158549249372875e-06, 1.1158828601124712e-06, -6.138437130494798e-06, -3.086345935430602e-06, -4.601839573836338e-06, 5.78050641217112e-06, 1.4423248337377144e-06, 2.571674737262307e-06, -8.183503779411792e-06, 4.1434355252494665e-06, -5.088847763016942e-06, 1.5391795245731822e-07, -2.0438438657646217e-06, -5.740999022315207e-07, 3.799496821175289e-06, -8.088516387533207e-06, -4.73824780265104e-06, -6.35755215254497e-06, -3.897964271244214e-06, 1.5294130620193643e-07, 7.5970987403258635e-06, 2.3938416272383603e-06, -4.524371530782212e-06, 3.155622154604236e-06, 1.0759040315715347e-06, -3.1571285223711704e-06, 3.531491277562607e-06, 5.8451619362300384e-06, 1.7549575034266175e-06, 2.035433306233918e-06, -4.333898235418446e-06, 7.090189678128276e-06, -7.904378239200187e-06, -1.562781870569722e-05, 1.1900391146785103e-06, 2.296553361658611e-07, -2.1055335957781485e-07, 2.3052184360830316e-06, -9.85711797509016e-07, -1.6827396186122275e-06, 4.991791024619207e-07, 3.252665690983658e-07, 3.0158970892041677e-06, 4.4838141889727584e-06, 4.318813700740924e-06, -7.346144748028091e-06, -1.8668355775303627e-06, 4.187180461871112e-06, 3.6933961289504637e-06, -9.448230239463077e-07, 6.296361333806373e-07, -3.1500151406574744e-06, 2.544353464886228e-07, -1.8938249420444835e-06, -2.960135440622929e-06, 3.004734976446918e-07, 2.5363995926610524e-07, 2.335169913517597e-06, -5.323812710026755e-10, -5.3049987549334485e-06, 1.95397920518728e-05, -1.3957089699690405e-06, -2.5996092606449955e-06, -1.1572955352151251e-06, -4.133024406869048e-06, -1.3519178142265444e-06]
    geometry_hash: "d915d65014ca60a5"
    max_error: 0.0003756237731031564
    rms_error: 6.50743622246714e-05
    switch_max_error: 0.010363406119497126
    test_samples: 2055
  - muscle: "psoas_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 12
    coefficients: [0.24383753107721706, -0.036243128526598445, -0.00861624265149439, -0.0020267039875186154, -0.0005468427742411757, -0.010006886957238425, -8.23934497205254e-05, 0.003080332906740598, 4.6157022549716514e-05, 5.928427151626872e-05, 0.0014457291897932432, -0.0015297084589076337, 0.0003197924713384267, 0.0035828397981481188, 5.346555350409249e-05, -9.109349312194626e-05, 0.0009386858367395371, 0.00025806441460088576, 0.00024014568060026976, 5.579542904704371e-05, 0.0006157497399656103, -0.00042417258079099397, 9.978154274689308e-05, -0.00017169623538499613, -4.905722178744978e-05, -1.587941691339722e-05, 0.0013901790448042448, 0.00032710423552255826, 0.0002872303615686047, 3.594122522069088e-06, 7.868181497449443e-05, 0.00011679040407244397, 6.92434280075025e-05, 6.724723363124219e-06, -5.429429558408689e-07, -0.00011992496772379195, -0.0002215099781377993, 9.869913478315593e-05, 0.0004114794592912956, 8.867401226494051e-05, 4.16496558436853e-06, 0.0006407357599783587, 6.697592877663868e-05, 1.669618602592645e-05, -9.072046954567217e-06, 0.00019095382353426696, 0.0001882306116375398, 0.0001103777683115001, 5.356971439124504e-06, 1.6794474588873493e-06, -7.640575586412534e-05, 8.791806213529829e-06, -3.6247230942395514e-06, -6.661737191221084e-06, -1.835126327120995e-06, 4.09833724249776e-06, -0.00031269983069309336, 0.00013817838852206923, 4.1074553441238266e-05, 0.00040529144875496787, 6.556558930284006e-05, -1.7553449754030807e-06, 0.0003210348295046914, 4.8830525671204806e-05, 4.1526602990240254e-05, -5.046520946897947e-06, 0.00020225721618001905, 0.00011321244535898995, 4.973446688666821e-05, 1.103291914370845e-06, -1.0697421836964912e-06, -0.00012529381266545577, 1.799467655416406e-05, -5.543157021065827e-06, -4.1116613830780254e-06, -6.770723617601422e-06, 8.238769629276151e-07, -5.9751904948484046e-05, -2.7703248658749318e-05, -1.7053418310142358e-05, -2.356082928181388e-06, -2.366336264986652e-06, -1.6466941843216696e-06, -2.5318422241747354e-07, 3.648581858719697e-05, 0.00021320354078666455, -1.985543512822971e-05, -0.00019254179341316743, 8.195403256983644e-06, 1.439698987709398e-06, 0.00018874706882003858, 5.602316046483498e-05, 3.2481170831869656e-05, -3.592798838250713e-06, 0.00012039923282050509, 5.51342531634318e-05, 1.833923064588403e-05, -4.5586016162865325e-07, 1.6325161005218337e-06, -6.799054283297965e-05, 2.6033131448699313e-05, 8.295400782694398e-06, 5.4420477684978955e-06, 2.0321224330046799e-07, -1.6280400331814291e-06, -0.00011144976138463115, -4.864984026640845e-05, -3.052081930810704e-05, -1.0187408424894202e-05, -3.9636137734426555e-06, -9.474413550506602e-07, 1.451104013214707e-06, -1.682616294869526e-05, -2.1572668689845015e-05, -1.058424152021361e-05, -3.805455404957644e-06, -6.686457316283853e-07, 5.323406614340043e-06, -1.6250514321334315e-06, 2.0455526225641246e-06, 0.00023402990872951136, 9.072960881873498e-06, -1.44394690659589e-05, -0.0003243840282017925, -5.896918738063955e-06, 3.1306108747203613e-06, 2.895974627311103e-05, -9.124081384466858e-06, -1.1631762495936678e-05, 5.744355570419959e-07, 5.228316433078087e-05, 2.256532832416183e-05, 1.3608169326749642e-05, -3.1953913556211483e-06, -1.3242921080734385e-06, -3.42551077783629e-05, 2.1043211281864568e-05, 3.0191784576776733e-06, -5.940732945393232e-06, 1.6683599878934698e-06, 3.050997165474781e-06, -9.216852626331781e-05, -3.5482327908515896e-05, -2.312568684216184e-05, -6.6403968554359375e-06, -5.508516693079283e-06, -2.3869445861867777e-06, 3.5983268014293475e-06, -3.3244720077806466e-05, -4.487059092686367e-05, -1.715879237189088e-05, -1.4882118210145624e-06, 8.448076340898769e-07, -3.465269106081195e-06, -1.4846811465053381e-06, -3.126684135872164e-07, 9.08226365711734e-06, -9.25781822382733e-07, -6.437902167317529e-06, -1.698956403700491e-06, -7.082434235186177e-07, -3.724028271020511e-06, -1.417752232653851e-06, -1.983870573157014e-06, -1.4485662392417072e-06, 4.748905515503164e-05, -0.00011229147841249651, 1.551986114619007e-05, 2.6468851206815772e-05, 1.3190428216145781e-05, -1.1074361763461774e-06, -5.8507461784628976e-05, -4.0991441074007146e-05, -1.4720285256647992e-05, 2.6518213784948053e-06, 3.543452203261936e-05, 1.0120493361952877e-05, -7.031802797326972e-06, -8.3824144550907e-07, -1.7288638630866171e-06, -1.9894019503371736e-05, 1.2488477954699688e-05, 1.598226887928638e-06, -4.634670195587581e-06, 2.059911723098752e-06, 4.863721359985253e-06, -6.328861435011923e-05, -2.014759629851189e-05, -8.864681058999532e-06, 3.6415686124620587e-06, -3.654077821552402e-06, -1.3109964346837496e-06, 1.4884974859174613e-06, -3.337762151289151e-05, -4.0188648228259667e-05, -1.9767776777113134e-05, -2.2255125794948245e-06, -1.938633123458902e-06, -6.213435008210112e-06, -2.334028502295176e-06, 2.5322064079960464e-07, 1.3064631195770512e-05, -7.37116365364322e-06, -5.37483345126582e-06, -4.046348933894798e-06, 4.490942073316682e-06, -1.851206899948229e-06, 2.9067135755565628e-06, -1.5798197020358733e-06, -1.3171940083586718e-06, 1.3423186250709276e-05, 6.739873724779584e-06, 1.1114082738558537e-05, 2.4390312200005366e-06, 2.967208189709301e-06, 5.262484203040316e-06, -6.13603578174491e-06, -2.539254102518735e-06, 2.2566563951617088e-07, -5.27766019222747e-07, -0.000136248537300682, -2.5985628372094154e-05, 1.4796760134100875e-05, 0.00020941992700939356, 1.9810360423798776e-05, -3.856434684388519e-06, -2.1921559411225258e-05, -4.029920725163213e-06, 2.385979680046291e-06, -2.4746425056565885e-06, 2.333847140469982e-05, -4.777674909196696e-06, -4.354174292251041e-06, -2.0979242229118253e-06, -1.3122497217405113e-06, -3.382170233217276e-06, -3.824098854608365e-06, 2.203777371658772e-06, 4.632200671894469e-06, -2.5690104702465137e-06, -2.550226579123171e-06, -3.504920345694006e-05, -1.2622533094385562e-05, -1.1236696623006286e-05, -7.209912486971712e-06, 9.613357062009646e-07, 1.8311424323874563e-06, -3.397533842569373e-06, -2.5190819086568842e-05, -2.0856296844076627e-05, -1.0668522608558881e-05, -6.879061032073783e-06, -1.147749410708243e-06, -1.643627163713018e-06, 8.767726210348364e-06, -3.7242134583584976e-06, 3.349719540902555e-06, -1.5108053664708153e-05, -7.293905374621511e-07, 3.529949288740188e-06, -4.374971467169311e-06, 2.2131939162759282e-07, -2.500578382030973e-06, 5.44596545298948e-07, -7.437689021073489e-07, 1.8862615774080712e-05, 8.904117059210759e-06, 4.799808962801815e-06, 6.1749456172987466e-06, 3.4511925969554853e-06, 4.494917213006403e-06, -3.884931522808923e-06, 2.7052070978921025e-06, 1.0924937809604875e-06, 7.808448145661265e-07, 6.906807782372459e-06, 9.686821339035218e-06, -1.4349417946798233e-07, -4.0359372005781474e-06, 1.960338664877045e-06, -3.2585120955603963e-06, 6.186252879146491e-07, -2.5536985976393147e-06, 4.5962165480343346e-07, 2.105848478970362e-06, -2.3828146343790643e-07, -6.624024407121379e-05, 6.995013451126249e-05, -3.5299664854574668e-06, 4.24668834364385e-05, 3.0160425413226506e-06, 7.420853067039614e-07, 3.202060927135559e-05, 2.2053541584855268e-05, 9.531514919768068e-06, -3.08464789318179e-06, 1.4398493808991443e-06, -8.009661559826174e-06, 2.886492019832668e-07, -1.4209218393536214e-06, 2.635558729255443e-06, 1.1996492222649096e-05, -3.7659689097541746e-06, -4.367716336704741e-08, 3.0256004064751646e-06, -2.4649447174033785e-06, -2.5055780464073877e-06, -2.3701554027793734e-05, 1.3427757828957536e-06, -8.140269340527654e-06, -2.075959081517958e-06, -2.1192662785329497e-07, 5.45184948724989e-06, 1.764427757044354e-07, -1.542002177397419e-05, -1.591597830950513e-05, -6.79717900499243e-07, -4.257516248507253e-06, 4.320950886432589e-06, 7.85974476309815e-06, 1.2396522666596106e-06, 3.4790912730081475e-06, 5.908828360549439e-06, -6.61911148625679e-06, -1.4048857639298116e-06, 4.591410120483027e-06, -2.4455148326891894e-06, -1.7197669807112145e-06, -2.996989779183545e-06, 4.4780223632688754e-06, -1.027906075622398e-06, 1.491468016112407e-05, 5.505761968162913e-06, -5.963005455711001e-06, -5.033512126093351e-07, 2.3812551954526944e-06, -8.379132075163974e-06, 5.4293853125971795e-06, -5.449317406315956e-08, 2.4846893482989133e-06, 4.739188715400928e-07, 6.752046778688474e-06, 1.0234580801732613e-05, 6.066828171983068e-06, -2.778935545866266e-06, -6.189224865557474e-07, 3.663478222786313e-06, 2.4568179077386216e-07, -6.884477928646165e-06, 1.77348182474567e-06, 1.826714111376248e-06, 2.0184860200416447e-07, -6.929512544860358e-07, 3.3009351224404132e-06, 9.448776328017855e-06, 3.0364099645774617e-06, 3.063388653812519e-06, 5.069980811840167e-06, -3.669869017101639e-06, 1.0549093363923101e-06, 2.849838746945274e-06, -3.1101411477406074e-06, 1.0004658003965531e-06, -2.842376258386518e-06, 6.715259836498104e-05, 3.891388438226701e-05, -1.0738817047787654e-05, -0.00012495613193754673, -6.145862245013793e-06, -7.156148262138306e-07, 1.837554719066756e-05, 6.202654909844029e-06, -5.871168288450785e-07, -2.6625724178654787e-06, -1.139968379775794e-05, 3.820453437527605e-06, -2.1611464594700017e-06, -4.738098139780837e-06, -3.988624182526575e-06, 7.6079597877212026e-06, -2.0372571127220298e-06, -9.084871311196708e-07, -7.249833311843523e-06, 9.948708264679485e-07, 2.9151941013687716e-06, -1.157425356327349e-05, 1.3207916695492042e-06, 5.460825678114968e-06, -1.7539635265556753e-06, 5.358193848143024e-06, -1.6718145922192636e-06, 3.390039375514842e-06, -1.2028634986321932e-05, -1.3926086758910262e-05, 1.0553312301589454e-06, 8.57084244892927e-06, -5.818020004591285e-06, 2.4454947222129088e-06, -1.8005291494945653e-06, 1.3802996588419221e-06, 6.2155981328598755e-06, -2.791954284889121e-06, -1.8219033888852586e-06, -1.6833387679056065e-06, 4.19251375948344e-06, -2.1364624774831217e-06, 1.8983466771272704e-06, -6.705150741580159e-07, 4.043368052128976e-06, 1.614150275338307e-05, 5.433134162272413e-06, 3.7759626556034374e-06, -9.77077834806942e-06, 9.112305439933209e-07, -7.665569756163617e-07, -1.0159010154022016e-06, -5.802261578264537e-06, 9.538740093827166e-06, 5.92286582035602e-06, 3.2615474220221926e-06, 9.838013946950152e-06, 1.2519006395927653e-05, 7.5258930199766845e-06, -4.99277308673403e-06, 1.3252101514785382e-06, -4.6092824136509835e-06, 4.630343353454236e-06, -1.920022284868233e-05, -1.7369946748518077e-06, 1.935465439386468e-06, -1.866828767661448e-06, 7.993174581793189e-07, -2.5014699292586565e-06, 7.061345794779195e-06, 2.6613037485443994e-06, 2.5088760332319655e-06, 3.235485138165391e-06, -1.0290811531157976e-06, -2.2194898241802537e-06, -5.357452499161003e-06, 4.734275958937042e-07, -1.4907362328382896e-06, -2.2023109062696593e-06, 2.429538446532086e-07, -5.332481150210968e-06, -7.197364162897553e-06, -2.0192701525019937e-06, 3.688599333636703e-06, 3.2607213914394536e-06, -4.5299351013996486e-06, 5.620906928595053e-06, 5.164318630156092e-06, 1.1525013408934281e-07, 1.4529543498386297e-06, -1.9062558281687903e-06]
    geometry_hash: "6b0208685a198e65"
    max_error: 0.00034954610230381045
    rms_error: 7.540716955099894e-05
    switch_max_error: 0.006946318761963111
    test_samples: 2055
  - muscle: "quad_fem_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 10
    coefficients: [0.08370086675658907, 0.011258807395801351, -0.013460002515628696, 0.02481944500131424, 0.008525675698660855, 0.01646656296461986, 0.0005424442017858448, -0.0017433633180346834, 0.0013955898235919015, -0.000717261174493598, -0.0014686277632280091, 0.002458619794524578, -0.008545785635642815, -0.0010722816322188443, 0.008223389643815384, 0.0015554380593716388, 0.00018224385009602475, -0.0011891266509424928, 0.00010356534378156711, -0.0005134655414470419, -0.0005005696119746377, -0.001918167668039954, 0.0009678992763854383, -9.713595980699703e-05, -0.0020135514953536346, 0.00036057781151768237, -0.00024415935270008385, 0.0014294996996910942, -0.0029773580134121827, -0.00020210145762903183, 2.5009221256263806e-05, -0.00014068095981791692, 0.0005478898494732425, -5.024383476236398e-05, 5.442688975744712e-05, 0.0002430320338840454, -0.0001715293906188305, 0.0008151958756446325, -5.838029892823683e-05, 0.000561079049655242, -0.00027745852080069403, 1.0339019909516852e-05, -0.0006104622737337269, 0.0002614458390640942, 0.00013577642112697994, -1.8952887668006436e-05, 0.00015235843008619667, -0.0005427609574532528, 0.00011583465438646189, 7.218611035268953e-06, 2.5253892127947996e-06, -1.574941197082638e-05, 7.010099356052028e-05, -4.902782368190817e-05, 3.108242572207548e-05, -6.050217915344197e-06, 2.8018561709582078e-05, 0.00030745669915128776, -0.0003551222065988102, -3.1530882465134488e-06, 0.0004915047004383981, -0.0002834864125581743, 4.083466091226709e-05, -5.053937834457782e-05, 0.0003036217125113865, 5.831829620449142e-05, -4.048449230019641e-06, -6.771732990365317e-05, 8.662127995642383e-05, -3.547925433159951e-05, -4.831716127219705e-05, -1.7994250604764335e-06, 2.384546905284709e-05, -7.963534520917467e-05, 8.529416214540809e-05, 1.9028954030214242e-05, 1.8234113403810274e-06, 8.491306651077706e-07, -2.4075332471206055e-06, 7.694872233194169e-06, -1.2621085505418753e-05, 5.941470824040248e-06, -1.0330886907095028e-05, 1.6898206193777941e-06, -6.178170050420392e-05, 1.3548840776747304e-06, -6.519209868887062e-05, 5.987336143726831e-05, -0.00042178501399528235, 0.00014548092754472099, -1.899170582879232e-05, 0.00017908481742345906, -0.0002724432378649634, 4.894738566282099e-05, 1.2328066082668427e-05, -3.966330258046146e-05, 0.00016558523642981244, -0.00012924215913311481, -4.486358557420189e-06, -3.833859404571165e-06, 7.021498298115055e-06, -1.593865516219681e-05, 5.08993276267879e-05, -4.974914497338373e-06, 1.3039966105407014e-05, 4.628249781464225e-07, 1.518644832973693e-06, -4.732498052521352e-06, 3.764699894985109e-06, -1.5424930155943628e-05, -6.159510579394663e-06, -3.073295497628367e-07, 1.5789980616739065e-06, -1.7244189898648972e-06, 7.943990922595421e-07, 1.4294839588103048e-06, 1.1275277390183592e-06, -1.8154182174485231e-06, 9.536554979154962e-07, 9.803403927866973e-07, 9.454153969146346e-06, -8.535457964028421e-05, 0.00010752503044112632, 1.7419003822760723e-06, -4.2080680394617624e-05, 5.399015365931251e-05, 1.0096817289126437e-06, -9.7239393671797e-05, 0.00012416735782247646, -3.8427924299789e-05, -5.392553771455368e-06, 5.500391810238371e-05, -0.0001431979441560336, 8.542072958270438e-05, 9.689740054437483e-07, 4.287594138580763e-06, -1.956746605669517e-05, 6.436847928033913e-05, -8.082008428381646e-05, 2.6729793531521798e-05, -2.054425777603341e-06, -1.1801084744277476e-06, 6.359166484591407e-06, -1.1176969779056407e-05, 2.6781780901041066e-05, -1.9071362908135998e-05, 7.006166069272793e-06, -1.2714778590474506e-06, -1.3026476042548253e-06, 3.772870406205529e-07, 1.7965614476249594e-06, -5.566375180876398e-06, -4.977870708290727e-07, 4.145446482049484e-06, -6.06806366439992e-07, 7.024094471484274e-07, 3.88149756212869e-07, -1.0757756222077802e-06, -2.3297493690083488e-07, 1.0706082250825136e-06, -3.5060093097861837e-07, -3.140676548254267e-07, -1.5913328355676513e-07, 3.3683596948710957e-07, -1.242638151880638e-06, 1.609690021605569e-05, 1.720118864370767e-05, -1.2312443135880777e-05, -2.8380219032509028e-05, 0.0001471249325852366, -6.469450372603417e-05, 7.121628371744646e-06, -2.4398256890049278e-05, 6.467038028604117e-05, -2.5382115865745216e-05, -3.455393975254764e-06, -1.0951417068510845e-05, 2.134437988057044e-05, -6.313079131029111e-06, 5.301063152717004e-06, 6.96845501895329e-07, 7.83554069745879e-06, -3.932161976144966e-05, 4.156303889200138e-05, -1.6681654257750148e-05, -4.436792756912355e-06, 2.035099403853102e-06, -6.2564033417316045e-06, 2.153804609176703e-05, -3.570496002869399e-05, 2.4513915909957656e-05, -2.734843649122288e-06, 2.3410621562190075e-07, -7.918456129880693e-07, 2.9228466770217463e-06, -3.3902895729375044e-06, 1.2134949165434417e-05, -8.731403963821668e-06, 2.3077575806639248e-06, -1.8264831231974257e-06, -1.107918467744113e-06, -1.2783235205814395e-06, 1.3405259113668186e-06, -1.1021474314829422e-06, -1.8328756540128601e-06, 2.2945009973751296e-06, 3.935071947184296e-06, -1.633888313079125e-06, -3.2885585281750234e-07, 9.361884576091177e-07, -2.4444439244119853e-07, 1.4482775126402033e-07, -9.137500428125092e-07, 1.3697297832324277e-06, -9.312386999269332e-07, 7.379580766814909e-07, 2.595891585306673e-07, -2.0756724758030652e-07, -2.0031232274599008e-06, 1.0569650001846092e-06, -6.8855389944889135e-06, 2.3350434358412538e-05, -2.9555170242167407e-05, 7.279001464331643e-06, -2.522810291658908e-05, 1.884664512328052e-06, -5.695412299582154e-06, 5.4194106693693624e-05, -8.618799209737869e-05, 2.570966023717858e-05, 4.09429233320882e-06, -1.7504649214006197e-05, 4.285912086543429e-05, -4.183406971801373e-05, 6.367651947576913e-06, -1.702315266645968e-06, 6.208683419713467e-06, -4.647262640855588e-06, 1.2587988991086427e-05, -7.794968448313592e-06, 4.1187478579043356e-07, -3.620030547749912e-07, 3.7731285678387544e-07, -6.3930516641782494e-06, 9.511275101553343e-06, -5.922388375249071e-06, 1.0527124038919978e-06, 9.845699427617586e-07, -3.403525198502486e-07, -1.8674901330302382e-06, 4.292359827198916e-06, -1.1123053645235931e-05, 7.388174239597844e-06, -3.5140102939656355e-06, -3.3010770057743558e-06, 5.217827714780855e-07, 1.2753270403270686e-06, -2.430413397525818e-06, 8.15490833287915e-07, 1.0034849161615918e-06, -2.1823266198211327e-07, -6.65568218770542e-06, 4.4413649832422684e-06, -5.04122079082785e-06, 1.9929287808676944e-06, -1.4324679708410539e-06, 7.091412922505449e-07, -1.2427552446195369e-06, -9.322081472414181e-07, 4.239583628919981e-07, 4.212397516718241e-06, -9.936155520177868e-06, 3.2341920088440625e-06, 4.872074888820557e-07, -1.8111385043278789e-06, -8.026030700981372e-07, 4.039311595189846e-06, -4.103987332135818e-06, 1.918401967322054e-06, -1.7758054390324375e-06, 3.717973652087788e-07, -6.314093341080147e-07, -2.506927452341535e-06, 1.0554241954661958e-06, 1.2464801270166057e-06, 3.6120753954705506e-08]
    geometry_hash: "7a1f2bb5ccc43e81"
    max_error: 0.00040234981049050086
    rms_error: 3.428019499528613e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "gem_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.06396954717881054, -0.00027285002815633614, 0.0026109918005378374, 0.018632301494116734, 0.002761667341122844, 0.01561820129179928, -0.004579950400207874, -0.0013195124998652318, 0.0006050573300024643, -0.0011792151311686007, -6.801642061244173e-05, -0.0008482503605791715, -0.006685150762543012, -3.2375357295932675e-05, 0.0008765857896226104, 0.0010679554401852454, -2.3911206382340137e-05, 8.514576502693821e-05, -0.0006652662702296192, -0.00029586699355919926, -0.0001506212757769548, -0.0011808562666291659, 0.000355242056915605, -0.0003201271072401622, 0.0007324157766425694, 0.000737063558489067, -0.00014017151068943683, -7.041748532990266e-05, -0.002610803981820218, -3.769314948159739e-05, 8.694262399907102e-06, -6.947106837475364e-06, 0.0002613475669155267, 4.813484979445171e-05, 2.5193004593835733e-05, 1.063470951313745e-05, 9.813820870762089e-05, 0.00032955701679766977, 5.670983299177625e-05, 0.0008253072433947461, -0.0002405643530695562, 1.1006739319069279e-05, -0.00015754536662299293, -3.256015562283047e-05, 6.3678266069611135e-06, 2.46633950939617e-06, -5.019873226738042e-05, 7.0113372200465e-05, 0.0002511784806462458, -1.1068688433007129e-05, 1.808442875869371e-07, 5.872903844856797e-06, -3.0563265869321576e-06, -4.3878212026359525e-05, 1.1133950413944006e-05, -2.5461137796450115e-06, 8.176477087779308e-06, 8.497510144914351e-05, -2.282283103427094e-05, 6.977734217622122e-05, -0.0001893181770773041, -0.00016350588170546622, 1.862953462720174e-05, -6.041694106188442e-05, 2.0720716919426282e-05, 8.606832191606716e-05, 2.0849748049563913e-06, 1.2780685667392218e-05, 0.00016590534860118483, -8.801047724266495e-05, -1.666091088603175e-05, -2.4227507143484017e-06, -1.2078905382985244e-06, -1.1961420876622512e-05, 5.565339922249239e-06, -7.5582237008194755e-06, 4.513882690388222e-06, -3.5831720119969094e-07, 2.6589423393306686e-06, -6.763933884104319e-07, 2.715194134771185e-06, 4.83051472887229e-07, -3.3835313404138307e-06, 1.361155493497173e-06]
    geometry_hash: "56a51a69a1fe1fb7"
    max_error: 0.0004500359504306939
    rms_error: 6.911474514127663e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "peri_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.13522326340430835, 0.00822919338866202, 0.013402291876694875, 0.008773425509396545, 0.000867740828376611, 0.005418484848244945, -0.022384378502341692, -0.001453910381483192, 0.003185847207483637, -0.0010530721794668905, -0.00047106448737917856, -0.004613097077580551, -0.000932329589162627, -0.00019626910101503957, 0.003942070458226216, 0.0001834549149922223, -0.00014186318044797817, -0.00031320668375257616, -0.0021528643396430402, -0.00013912672545302892, 4.7568322369957256e-05, -2.480949467628671e-05, 0.0013286786003165968, 0.000267348503827081, -0.0001549342867457893, -0.001102310684777812, -5.1613403602449844e-05, -0.0005990564314728603, -0.0005885843129379725, 0.00039630216532794113, 1.4113446279973853e-05, -1.4419305937362866e-05, 0.00023392252872118208, 1.162049607350562e-05, 2.836436792428727e-05, 1.4691443634220172e-06, 7.642962645838267e-05, -9.046166306734071e-05, 5.4722881481131755e-05, -0.0008406914538391261, -5.2333694782061536e-05, 3.422233165898005e-05, -3.279060255246851e-05, 0.0011662023870338619, 0.00010226391588634717, 3.878140464155726e-06, 2.4804845900442362e-05, -9.155696310509687e-06, -0.00027313096879373193, -2.2839591369683233e-05, -1.0468921270445326e-06, 4.796436032954721e-07, 1.1406869470983794e-05, 1.1506187701985183e-05, -3.922714090959565e-06, -7.087158497322333e-07, -5.670101813166105e-06, -1.5071549601480658e-05, -1.3725082131950092e-05, -2.670715829657366e-05, 2.070597977950698e-05, 0.00013860143722976205, -9.621248673490104e-06, 0.00016014372890908773, 5.269721496830384e-05, -0.00011830801057576197, -3.219467601172739e-06, 1.0899969359743845e-05, -0.0001787988601371038, -8.515532195788077e-05, 2.2802947195183157e-05, 2.60325946367606e-06, -6.454437856444012e-07, 1.3737672989718326e-05, 6.677365692429693e-05, 1.9431820324941223e-05, 3.7796846845414187e-06, 1.9732473401950494e-07, -3.3019654626098177e-06, -7.744984592348054e-08, -7.014072191416781e-06, -4.0706793004920945e-06, -9.262522085754817e-08, -5.449350031231109e-07]
    geometry_hash: "2a4825f613940d91"
    max_error: 0.00037247499955168906
    rms_error: 6.864936372414558e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "rect_fem_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 6
    coefficients: [0.4208987908345351, -0.04229072022452851, 0.009072526242985723, 0.0009030340646066124, -0.04387750624237891, -0.0018139911063552554, -0.004688041934982661, -0.0005642189530530808, -0.0002286399162946399, -0.00031410882386437495, -0.0001533884727089044, -2.828733375750648e-05, 0.0006687562712399472, 0.0004132441279481907, -0.005106687478059091, 0.001978997457875809, -0.0004496991391299722, -1.0394780516708784e-05, 0.00044837107759531774, 0.00554757085757809, 0.002579320244781575, 6.869224251418298e-05, 0.00020202185035437528, -0.00019765677706502815, -2.2050219367027805e-05, -0.00017429848728069187, -0.00012240592897674922, 1.2205188596439061e-05, -1.3109566423805738e-05, -5.4663118655484054e-05, -2.1211792364968886e-05, -2.429728718220317e-05, 0.0002601644515054054, 8.521802461025417e-05, 0.0009097151516616895, 0.00011956279309139185, 0.00020043853605830456, 2.702213191181876e-05, 2.9536679891366642e-05, 0.0005357148742888708, 0.00024431059755596963, -1.5199708514619932e-05, -0.00021212326530027956, -2.3369061336883197e-05, 8.03220657300242e-05, 3.766433381094882e-05, 2.8103427169287842e-05, -1.3847339177897665e-05, 1.4702359769455867e-05, 0.0010073033874367907, 3.4308626058979944e-05, 1.4025586825886146e-05, 8.423674971807655e-05, -5.174667263715666e-05, 2.367518448510498e-05, -5.705724189454039e-06, -3.94951865987118e-06, 1.6151527110420881e-06, -2.4009118195067704e-06, -4.581393887731688e-05, 1.2632504384525203e-05, 5.247067700857391e-06, -4.6304911224676365e-06, -8.840121955933711e-06, 1.7717104400839668e-07, -1.0682695081604013e-05, -1.2888446866012681e-05, 6.661753913343857e-05, -2.4298723901041894e-05, 0.0006636723626625106, -1.7973998580903038e-05, 2.4313325417978987e-05, 2.5206093270858808e-06, -5.360397837082684e-06, -0.0002333594773841014, -0.00010945252793172826, -2.614692217623404e-06, -2.0892463076926396e-05, 7.60090177697952e-06, 2.5679587083019617e-06, 1.4957038857304889e-05, 1.1611768725503593e-05, 1.3831191693265072e-05, 8.94175485036839e-06, 0.00010205403730028493, -9.926233259086247e-06, -9.525890071494072e-07, -8.259766699244037e-05, -1.0975879787596188e-06, -2.4640643056443474e-05, -6.179243834739887e-05, -5.688804067011992e-05, -3.589375936857193e-06, -9.858021247089316e-06, 1.328710755051112e-05, -6.2227788767233416e-06, -7.175749561070322e-05, 3.024429907438861e-06, 0.0002563722152991097, -5.555098839802811e-06, -4.245710941018411e-06, 7.917049768542993e-06, 2.2490785270147112e-05, 1.375661730498919e-05, -2.7353251933224883e-05, 5.002661433806852e-07, -7.734592955534433e-07, 2.0514852161640193e-07, 2.3139376620538065e-06, -1.3896534506060825e-06, 1.0607076191007705e-06, 2.0975179378307733e-06, -1.506068662308217e-06, -1.3169210604254441e-05, -3.6602014586116185e-06, -1.951467694952943e-06, 4.630295343150436e-07, -2.5198867868295603e-06, 4.160020710130401e-06, 1.762085755752231e-06, 3.3734270275685616e-07, -3.132062366770207e-06, -4.389220333541191e-06, -1.6042062182350896e-05, 4.244248490802039e-05, 2.2532348922501393e-05, -3.951287492968417e-06, -1.0564570384258327e-06, -4.6171427303124563e-07, -1.370367856668255e-06, -3.329911439266196e-05, 7.450400315155533e-07, -9.99782806550741e-07, 1.9587357062199665e-06, 1.895004660484367e-06, 4.455394977431252e-07, 1.3874257436537791e-06, -1.5433083862232061e-06, -1.1906449020634207e-06, 2.7975201589493172e-06, -3.649257487429587e-05, -8.295601654123632e-07, -3.742174686738673e-06, -1.1236139591079327e-05, 2.0318289301150846e-06, 1.0429761242254298e-06, -1.4967145935980068e-05, -1.7504927158699625e-05, 4.827792415245519e-07, -8.754127191232582e-06, 2.439333637151659e-06, 1.1048492244307212e-05, -8.920777282456702e-06, -6.000160298697399e-06, 2.8234580873866393e-05, 2.334645049300523e-06, 3.6384123107394824e-06, 2.5376025099224737e-06, -1.9625606371763588e-05, 2.6455355901375297e-07, 5.509892082405912e-05, -2.1275449693036175e-07, 9.179801711727807e-06, -2.1513316833271325e-06, -4.242732786314098e-06, -2.2098229343865548e-05, -5.71318964776142e-06, 6.8254113351831675e-06, 1.0501035080778444e-06, 6.982302813366703e-06, 4.1483140870192534e-07, -3.849587652346878e-06, -1.593946299259888e-05, 1.2654610241135008e-05, -6.543063198234448e-05, -4.144632036604518e-06, -3.7088155382492524e-06, -7.2790794318445595e-06, 3.0498059543400793e-06, -4.189659988807251e-06, -1.8092806459242e-05, -1.909279487451121e-05, -4.3974405981066755e-07, -9.5209302955279e-07, 6.741533796768978e-07, -6.908776041126871e-07, -7.098131442645074e-07, -1.5412014915334093e-07, -9.755833550186367e-07, -4.811246283484575e-07, 4.859522357472741e-07, -5.792961831147727e-07, -5.4114894185707225e-06, 1.701626040109164e-06, -3.6968925704022115e-06, 8.707521513962501e-07, -3.708086314826609e-06, -7.631215108082448e-06, 1.651478208944612e-06, -1.756960329473683e-06, -2.631571316682753e-06, -5.76219936557987e-06, -3.872686601287831e-06, -7.984853691624388e-07, 5.6557483599353875e-06, 4.313388258957427e-08, 1.2449949658037906e-06, 2.394079045720088e-05, 3.667621482579437e-05, -6.671547820242249e-05]
    geometry_hash: "7652d9e56897b7f7"
    max_error: 0.0003779262842315556
    rms_error: 7.600786258156506e-05
    switch_max_error: 0.0002498909658398829
    test_samples: 2113
  - muscle: "vas_int_l"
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
  - muscle: "med_gas_l"
    coordinates: ["knee_angle_l", "ankle_angle_l", "subtalar_angle_l"]
    center: [-0.9599310849999999, 0, 0]
    half_width: [1.1344640149999998, 1.57079633, 1.57079633]
    degree: 6
    coefficients: [0.4326454683455289, 0.019327702899320787, 0.0445883989185905, 0.0018801716687906688, 0.0009365784350394753, 0.00010258307468028202, 1.0547132014236e-05, -0.00889871225091299, -0.004824039529933768, 0.005372934840558559, -0.0011740141738711587, -0.00010679803049457062, -2.17634038775719e-06, 9.243097455196318e-05, -3.095996096778063e-05, 3.1681288727026836e-06, -0.004955605268805278, 0.004558360144763899, -0.008115908334557663, -0.0002577968986726641, -0.0007716857647171843, -4.153283390160387e-05, -4.903398971917235e-05, -9.72617675744068e-05, 5.778990207792868e-05, -1.731801528996949e-05, -2.450197433031718e-05, -1.4047803386928004e-05, 5.1092542743186675e-05, -1.3531895719188177e-06, 0.0006508536239916225, 0.00028997888753100093, -0.00421604298453684, 0.000650021921713265, -0.00034016572182920786, -0.00047275030702449705, -5.2147491784422756e-05, -3.280210331736803e-05, -6.250466197495076e-05, 4.090302871261524e-05, -1.362026080296887e-05, 1.71335494777995e-05, 5.205579745885953e-06, -5.287398562271269e-05, 8.869181221429154e-07, -6.0401386612883355e-06, 1.0721836012916515e-05, -3.193663884653156e-05, -1.056596664407236e-06, 1.7257380189877098e-06, 9.292469683177974e-05, -0.00022817003863051107, 0.0011478661789199737, -0.0005993948378311888, 0.00048760624459519617, 1.4077800279436919e-05, -0.0002480874031282601, -3.715030430172559e-05, 4.987608213612618e-06, -6.14277640779728e-05, 3.6338203601583736e-05, -1.1903546056882492e-05, 1.1689218581801555e-05, -4.0291542812577834e-06, -3.0146865140815977e-05, 6.26967036219774e-06, 2.8357148080477288e-06, -6.943840074467827e-06, 2.4045254534474218e-05, -1.2788886722767477e-05, 2.037507177546319e-06, 2.6468574155882926e-06, -3.063037058278709e-06, -7.424535319689384e-06, 3.1365327341798966e-06, -5.810258397715075e-08, 7.77227245295104e-07, -2.2517943423421986e-05, 2.6676454763133062e-05, 9.993801253596207e-05, -3.113049732414786e-05, 0.0002510124387286898, -3.3756582162506116e-05, 1.1316592099549222e-05]
    geometry_hash: "2242ec4c7eb0b29f"
    max_error: 0.00023840734497060367
    rms_error: 7.072028160784306e-05
    switch_max_error: 0.0058080069225275865
    test_samples: 1658
  - muscle: "soleus_l"
    coordinates: ["ankle_angle_l", "subtalar_angle_l"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 5
    coefficients: [0.2899422468491951, 0.04374690564831721, -0.0001403820014282899, -0.010285794876170361, -0.004198632032184469, 0.005284407409810595, -0.00454127215089034, 0.004636758624722833, -0.008900670286721432, -5.217192602485669e-06, 0.0007482517206145145, 7.755303486545169e-05, -0.003739945976232774, 0.0005743379068727975, -0.0003626383476656755, 4.312715141277282e-05, -0.00018714510680476073, 0.0012382109542760846, -0.0006400106424215653, 0.0005602022322150009, 4.8558189513552016e-06]
    geometry_hash: "230fb5ab2cc975ba"
    max_error: 0.000451540321683902
    rms_error: 0.0001294672487138407
    switch_max_error: 0
    test_samples: 3004
  - muscle: "tib_post_l"
    coordinates: ["ankle_angle_l", "subtalar_angle_l"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 9
    coefficients: [0.34967857843465666, 0.009345685049409002, -0.010200040245401602, -0.000619873738928285, 0.0005383067908557892, 0.007033393104979911, -0.0011502294084698393, 0.008049020954230048, -0.004703044300125403, 0.002292555449121665, -3.97538034954162e-05, -0.000900487824741663, 0.001350041473159585, -0.0007201914931210952, -0.0005528212594258463, 9.37843955886292e-05, -0.00039498758431876955, 0.0003376697680156994, -0.0016171294209333961, 0.0007901942190167024, -0.0003557343808690661, -2.6169015436305886e-06, 0.00016133446265761308, -0.00028788821141583284, 0.0006302799532772299, -0.0007502511615841827, 0.000310192358727095, 1.0665757387610999e-05, -1.2919491687751337e-05, -5.860506484855951e-06, 5.672217993970773e-05, -9.630752441659176e-05, 0.00018842280845335493, 0.00010041214511447637, -0.0001277104758546378, 5.989436294536115e-05, 7.1002776558272305e-06, -2.4202191917579556e-05, 2.805722237367499e-05, -7.051899251150288e-05, 0.00010959629453760436, -0.00017829804306924247, 0.0002416281122171659, -9.84572121596151e-05, 5.335104485038396e-06, -1.0984457976210564e-06, 6.261543515754614e-06, -1.931966040825947e-05, 4.9941147922693403e-05, -9.866414022306226e-05, 0.0001287868951029003, -0.0001445997678943039, 5.1559110927643866e-05, 1.987518111770452e-05, -1.099683834869353e-05]
    geometry_hash: "57b75b49a4b14e5f"
    max_error: 0.00029374378765661957
    rms_error: 8.218824964258371e-05
    switch_max_error: 0
    test_samples: 3004
  - muscle: "tib_ant_l"
    coordinates: ["ankle_angle_l", "subtalar_angle_l"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 10
    coefficients: [0.3067443709458857, -0.023475834565368333, -0.018564912330260093, 0.007594048376557289, 0.007932851351193359, 0.0015598363610746214, 0.004040932908085632, -0.002548956871031077, 0.02112500629608345, 0.0022884852277874996, 0.0001815907166330939, -0.0016179863200425008, 0.0040587428802173154, 0.0018838973848481955, -0.0008717669708519116, -0.000129311536441625, 0.0001301786967819768, -0.00330727524044177, 0.0007842228114326737, -0.001897315151199415, -0.0004353392897793469, -8.236104194139488e-05, 0.00022566450788017285, -0.0014854293086060109, -0.00024151103451499262, -0.0008039440836814455, -0.000751685988858214, 0.0001482447390357973, -4.3560456624361853e-05, 3.843696276822171e-05, -0.00014510045892417707, -0.00012704910853477604, 4.533113600953675e-05, -0.0003316737579578136, 0.00023585770857397168, 0.00015401006300620724, -2.5111943105729092e-05, -2.2569726591850522e-05, 0.00014689796495442672, -4.9773165111697114e-05, 0.0004230109109171313, 1.164194054780251e-05, 0.00013928092362033016, 0.00024104837097457647, -1.015170985006826e-05, -4.357396552348409e-06, -8.090019227679543e-06, 0.00010992726573591909, -2.5558172837718314e-05, 0.0002618060578998006, 0.0001546876067913511, 1.943965460770135e-05, 0.00013331529534142455, -2.25288900830951e-05, -5.3405362052426276e-05, 2.482901714169628e-07, 2.712562663859388e-06, 3.243069679825423e-05, 5.891877684113265e-06, 1.6636820963460344e-05, 9.938553998566234e-05, -6.444675409929783e-05, 1.0191146420037461e-05, -1.9871738778570465e-05, -9.500666446362764e-05, -7.939720156087688e-06]
    geometry_hash: "8ba06ad1d24d11d6"
    max_error: 0.00038046535512326063
    rms_error: 8.911519086099377e-05
    switch_max_error: 0
    test_samples: 3004
  - muscle: "ercspn_r"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 4
    coefficients: [0.15690094836618987, -0.021719819818294725, -0.02691167299671851, -0.008112433354716809, -0.0050800777153831335, -0.0020767596909460487, 0.0036025358773053005, -0.004525266761698625, -0.008863773728477901, 0.0017408584459134117, 0.0003551111213878157, -6.151858217470725e-05, -0.00028993148813434593, 0.0009133754275775192, 0.002468484872573181, 0.0025143494959789614, 0.0003357136912082039, 0.0006861284617486671, 0.0008116519765982128, 0.00026977666332903417, 5.306480841448612e-05, -2.9756269773688537e-05, -8.579028610071529e-05, 0.0008671204193487859, 0.0015699020754272007, 4.3584907592101064e-05, 6.653546622918105e-05, 0.0004172100957874775, 0.0004855617372968537, -3.269674278022419e-05, 4.26255295212132e-05, 0.00015108871160029628, -6.596560018909772e-05, 0.0003101773141840771, -2.6231601648502276e-05]
    geometry_hash: "eb203df94e91c669"
    max_error: 0.00039068601471571596
    rms_error: 8.53030914169361e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "ercspn_l"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 4
    coefficients: [0.15690023755724442, -0.02171836151705012, 0.026911130401371365, 0.008111705290976495, -0.005077933293306501, 0.002077117580759031, -0.003600911242889404, -0.004522860202586229, -0.008864868835183665, 0.00173846818377878, 0.00035663177208615775, 6.0508618814118685e-05, 0.00028771238631481827, 0.0009147360263460832, 0.0024707243491545704, 0.002516153710304053, -0.0003368006862747181, -0.0006885869601014504, -0.0008126940974846131, -0.0002701996188506785, 5.179577729773269e-05, 3.068134882035532e-05, 8.862882790014519e-05, 0.0008681688926426912, 0.0015702426700379126, 4.3396245895185394e-05, -6.579555878240535e-05, -0.00041835943873551497, -0.0004853435107247823, 3.422745750954779e-05, 4.172044719872586e-05, 0.00015050189085695205, -6.534526040821999e-05, 0.00030814760997384123, -2.5707951775749864e-05]
    geometry_hash: "eb4ac0c7eed62bbb"
    max_error: 0.0003609629168394024
    rms_error: 8.62767510428066e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "intobl_r"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 6
    coefficients: [0.17936525961953953, 0.034342399305839544, -0.07691466081019468, 0.026817334204559402, 0.00417928063678587, 0.011261875249975515, -0.005079630182506048, -0.004714886394579461, 0.007979870956625838, 0.0031600372980469206, -0.0017036201496972913, 0.0008318663129302132, 0.0004857034971744092, -0.0033529948673542294, 0.004887527839783535, 0.000459669923712659, 0.0012705262496976177, -0.002909256086603909, 0.000833784214941549, -0.0010479129697449178, 0.00011162674196457396, -0.0009042409492079049, 0.000277527372735948, 0.00025295324094173275, 0.0001531280388022046, -0.0009143082773490634, -0.0009088280800314117, 0.0019354372871232702, 2.3663399777345136e-05, 0.0002188547742735939, 0.00028032836645725955, -0.0008142095226222, 0.00030958941256215754, -0.0005374301697097673, 4.241883486573015e-05, 1.776238331874786e-05, 0.00019205749469559643, -9.707304892210711e-05, -4.0228769375889815e-05, -8.140965495437076e-05, 0.00011853861460070798, 0.0002165697253043712, -0.00028267649855321774, -0.0004635227103738971, 8.766678589455154e-05, -0.0003082680897198353, 0.000824201638265415, -0.0002811201928107276, -5.3162866888010835e-05, -6.0023639232396e-05, 8.118527825442103e-05, -0.0002797332149250691, 0.00019104461507318086, -2.4926427863982425e-05, 7.839401801713314e-05, 1.1687080782544367e-05, -9.136263469484548e-06, -1.7895184747844322e-06, 1.4115328592835964e-05, 4.7602794969718834e-05, -7.9774257136281e-05, 1.949001764095982e-05, -2.525902197844157e-05, -7.309980880937286e-06, 0.0001497669313385432, -5.2108460608426356e-05, 9.621831203672513e-05, -0.00021324286887234605, -8.236758087628389e-05, 9.916148309512707e-05, 2.080304972529337e-05, -0.00010603840470007628, 0.0003521366033016047, -0.00019552966861473587, 4.034285817207536e-06, -4.730152897420423e-05, 6.8006838394859355e-06, 2.18726734875214e-05, -9.474626224390818e-05, 7.790994284535785e-05, -1.5624913207411337e-05, 1.3131633579393721e-05, 5.139391172143855e-06, -3.75984418780362e-06]
    geometry_hash: "e199958475e95f51"
    max_error: 0.0004281182212505716
    rms_error: 6.880614670705489e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "intobl_l"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 6
    coefficients: [0.17936409752337543, 0.03434220876534197, 0.07691515028927659, -0.026817168927726787, 0.00417965390278455, -0.011263313933995368, 0.0050800667145582505, -0.004714992751523591, 0.007980120820707981, 0.00315999855465738, -0.001704607957492913, -0.0008337329531835844, -0.0004845955829625294, -0.003352109320413987, 0.004887716387089576, 0.00045788096345943303, -0.0012696347671656376, 0.0029095804231511783, -0.0008363473594270514, 0.0010473132297131287, 0.00011018764680902588, 0.0009047187147788002, -0.0002780979637281056, 0.0002525812213700423, 0.00015111840659767068, -0.0009140022264607069, 0.000907347381202859, -0.0019356708012563404, -2.3065147881847905e-05, -0.0002156663838747914, 0.00027892706551769554, -0.0008145460245039546, 0.0003127828959193981, -0.0005371310930662065, 4.009587445226168e-05, 1.7857467600763396e-05, -0.0001936458180390735, 9.769550466664619e-05, -4.309644373214675e-05, -7.967622612608502e-05, 0.00011861251096504042, -0.00021839807125127055, 0.00028426754264621246, 0.000463173431642364, -8.820750049862307e-05, -0.00030846619509285406, 0.0008258385628989184, -0.00028164504833571696, -5.389026654408654e-05, -6.243033520097701e-05, -8.225822505656153e-05, 0.0002806243500042715, -0.0001928434275429835, 2.686149731898243e-05, -8.043686568111024e-05, -1.1696821266937123e-05, -1.0750103688573189e-05, -8.955105279237492e-07, -1.2202860226311994e-05, 4.835929539162814e-05, -7.815792894321362e-05, 1.5787044010889632e-05, 2.5702092537997392e-05, 4.276103927596852e-06, -0.00014886888587434754, 5.5483155876007974e-05, 9.718748252150878e-05, -0.0002142133518884381, -8.174723213030418e-05, 0.0001015678473521218, 2.4436970287316033e-05, 0.00010585785702716592, -0.0003498798587877547, 0.0001960206368942084, -3.510366535715434e-06, 4.7294456827458604e-05, -6.874466637193536e-06, 2.308968874446644e-05, -9.497448075614085e-05, 7.781716656820932e-05, -1.4675243853839052e-05, 1.4517230646486851e-05, 4.52954921944701e-06, -3.947352080197118e-06]
    geometry_hash: "c0f6cde2d696a6c3"
    max_error: 0.00038088636603515746
    rms_error: 6.941959734758513e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "extobl_r"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 7
    coefficients: [0.23151528564025384, 0.06215403927829535, -0.02489378145875757, -0.037890879652953485, -0.00662157974871066, -0.024081447577875198, 0.03900189820777732, -0.005307298165128637, 0.008806871239123562, 0.0029784410178109737, -0.0010537763901982045, 0.007290509878550549, 0.0016513272827631178, -0.007129690541535421, 0.012764002282930667, -0.000759722005792299, 0.00022611125768291196, 0.00013007086923326342, 0.004100467200903928, 0.001314796547628428, 0.00013488211898468404, -0.000400656266317749, -0.000851908736606139, 0.002202371205863537, -0.0008941127705315079, -0.001441995465364864, 0.00018165287404948047, 0.00032024138071599104, 0.004892882442835115, -0.0015078979314660586, 1.967430750190304e-05, -8.709248257382187e-05, 0.00020080950119916933, -0.00016692359117272178, 0.00011373890126172665, -1.481490496357443e-05, 6.477397451080485e-05, 0.00012003553641343708, -9.594122719739089e-05, -0.0007693548583452785, 9.811878331856026e-05, -0.0001548516994957303, 0.0011339221887470992, -0.0023818611440707153, -9.54319414547347e-05, 4.420057218896897e-05, -9.738320702357965e-05, 0.0002477815739499004, -0.00023057850527391475, -0.00024991455128135456, 1.394435819801467e-06, -1.0874765962568074e-05, -5.322990416730055e-06, -5.4454398822659255e-05, -8.33021113893486e-05, 8.392289748492167e-06, 2.406828006625478e-06, -8.095416635473181e-06, -2.736625046904844e-05, 4.328167486788982e-06, 0.00013322547227884307, 4.549531318358505e-05, 9.9336450832075e-05, -0.0004946814351902983, 0.00014623762026717404, 0.00011586703465562045, -3.441358064757303e-05, 0.00013346667385810625, -6.998068542599837e-05, -0.00044622621163032625, 0.00011507520477049439, -1.4399394902168384e-06, 1.2132353636590506e-05, -4.634054379316206e-05, -7.256862685042184e-05, -7.19976426448952e-05, -2.1627284372197385e-05, 1.1854743926467423e-06, 9.854578361416735e-07, -1.8414542131014107e-06, 4.81782699332356e-07, -2.1404279768321378e-05, -1.594009112294818e-06, -2.536558197342794e-06, -5.141920372630497e-07, -1.14252932177136e-06, 6.324584352437721e-06, 2.733056424511044e-06, -2.0153505616640107e-05, -1.5213719999736877e-05, -3.34220341934899e-05, 8.218513079524379e-05, 5.5127857633079737e-05, -9.386452439155959e-06, 1.9541240398788544e-05, -1.4883605550083966e-05, -0.00017396363409082438, 0.00024105755051350407, 7.792882743913125e-06, 7.800028737298122e-07, 1.6658751284603052e-07, 3.9494103133801966e-05, -8.229057363280577e-05, 3.0929750887621844e-05, 3.264828936744421e-05, -3.4899076429160363e-06, -1.1412431872104695e-06, 1.7914965034813422e-06, -1.626533121474642e-05, -7.547075496317821e-06, -1.6642234437939133e-06, 2.8941235010357503e-06, 1.718104758470095e-06, 2.1403057832163356e-06, -1.2629423703300176e-06, -3.416555383234761e-06, -4.2375567057801734e-07, -6.260849485965578e-07, 2.281498639316987e-06, -1.4154023194193333e-06]
    geometry_hash: "68be244cad3720e0"
    max_error: 0.0002589525724986663
    rms_error: 4.6375059576770955e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "extobl_l"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 7
    coefficients: [0.2315154520328175, 0.06215409882590637, 0.024894316467158912, 0.03789076742519946, -0.006621628003276623, 0.024080943414939056, -0.03900278999766906, -0.005307135741843622, 0.008806315574472357, 0.002978463640579293, -0.0010534634209394113, -0.007288535870398756, -0.0016514949287258843, -0.007128630149729051, 0.01276434255781232, -0.0007599696614076789, -0.00022601028836579992, -0.00013128149995920985, -0.004099827431358858, -0.0013147433286474725, 0.00013530557346984998, 0.0003999902349756816, 0.0008521114125944727, 0.0022009953696556337, -0.0008947809863849162, -0.0014413982953156493, -0.00018278266371601947, -0.0003208558774375886, -0.004892156761795088, 0.0015079861877466511, 1.8589887158413268e-05, -8.521235185901624e-05, 0.00020205887716343558, -0.0001667501598145746, 0.0001127439204525161, -1.6476623038913114e-05, -6.37272030346827e-05, -0.00012168557150577642, -9.332292473995038e-05, -0.0007697456821576957, 9.76946346140883e-05, 0.00015740578830820203, -0.0011366201347342143, 0.0023812253403187548, 9.739818448330883e-05, 4.476775928608969e-05, -9.785781988551111e-05, 0.0002471159563430518, -0.00023127584983804165, -0.0002489275147629785, -7.616289986509535e-07, 1.1257990607657846e-05, 3.6980746171942356e-06, 5.5553473369319574e-05, 8.341845860961311e-05, -6.3936767818535625e-06, 2.597017168683416e-06, 7.253122601957543e-06, 2.789942417979502e-05, 3.231815681999394e-06, 0.0001316096906594123, 4.690099974289231e-05, -9.946851159006543e-05, 0.0004914765263391932, -0.0001449896752800253, -0.00011617608724135626, -3.4446835272090875e-05, 0.00013246907399819429, -6.864182010919356e-05, -0.00044349870491326346, 0.00011514686976315639, 4.7529773628425877e-07, -1.4157477675457859e-05, 4.7213117146901375e-05, 7.359643556802837e-05, 7.1035447207877e-05, 1.881747203241186e-05, 5.974474200261922e-07, -9.106251357710795e-07, -6.502792168874216e-07, 3.3679929360262745e-06, -2.320693572402878e-05, -4.096071176318987e-06, -2.5120743799510778e-06, -9.465448656239767e-07, 3.213389175563926e-06, -6.068219654701506e-06, 3.9134939629261134e-06, -1.8545681213889045e-05, -1.7362344494741548e-05, 3.456132787487443e-05, -8.178961630601459e-05, -5.385967479133418e-05, 9.318281813675905e-06, 1.9142637731122834e-05, -1.5003355265403096e-05, -0.00017197136448335936, 0.00023779813511982906, 6.844180045926803e-06, 2.927318117009729e-07, -9.942765804854415e-07, -3.544861488936438e-05, 7.687317741707461e-05, -3.2790586782498035e-05, -3.0550718184050584e-05, -2.9452924276004216e-06, -6.603841672344942e-07, 3.897843353256237e-06, -1.860649821796564e-05, -7.63273356139254e-06, 1.1616631798445996e-06, 2.0826094541978453e-06, 3.461226623976095e-06, -5.094687812589859e-07, 1.697544580370635e-06, 4.6918833273929477e-07, 1.3768983259008379e-08, 3.016516293853977e-06, -3.004642858175419e-06, 1.8535883182004206e-06]
    geometry_hash: "d24f3fc72daff902"
    max_error: 0.00021789565898400198
    rms_error: 4.4815752193902505e-05
    switch_max_error: 0
    test_samples: 3008

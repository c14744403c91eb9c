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
#   lumbar_rotation=-45,45 --fit-target 0.8 --passive-moments anderson1999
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
#   hip_adduction_r, hip_rotation_r, knee_angle_r, ankle_angle_r, subtalar_angle_r, mtp_angle_r,
#   hip_flexion_l, hip_adduction_l, hip_rotation_l, knee_angle_l, ankle_angle_l, subtalar_angle_l,
#   mtp_angle_l, lumbar_extension, lumbar_bending, lumbar_rotation.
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
notes: ["Converted from the OpenSim model gait2354_simbody.osim (opensim-org/opensim-models, CC BY 3.0) with: dynopt import-osim gait2354_simbody.osim -o fullbody_23dof_54mus.yaml --contacts-from DynamicJumperModel.osim --fit-range-deg hip_flexion_?=-30,90 --fit-range-deg hip_adduction_?=-50,30 --fit-range-deg hip_rotation_?=-45,45 --fit-range-deg lumbar_extension=-75,25 --fit-range-deg lumbar_bending=-45,45 --fit-range-deg lumbar_rotation=-45,45 --fit-target 0.8 --passive-moments anderson1999", "Changes from the original: dynopt YAML format; CustomJoint axes as translations-then-rotations primitives; SimmSpline functions as natural cubic splines through the same knots; slow-twitch fractions and specific tension added; polynomial path surrogates fitted; Thelen/Millard curve shapes not kept (dynopt uses De Groote 2016 curves).", "Contact spheres and Hunt-Crossley parameters from DynamicJumperModel.osim (converted to exponent 1.5, see osim_import.hpp).", "Passive joint moments (coordinate_limits, two entries per coordinate: upper and lower exponential limit springs): Anderson F.C. (1999) A dynamic optimization solution for a complete cycle of normal gait, PhD thesis, University of Texas at Austin, table G.2 and eq. 4.4, M = k1 exp(k2 (q - th2)) + k3 exp(k4 (q - th1)), as tabulated in OpenSim conventions by Falisse A. et al. (2019) J R Soc Interface 16:20190402, with their damping 0.1 N m s/rad; metatarsophalangeal joints also a linear spring of 25 N m/rad about 0 with 2 N m s/rad damping (Falisse A., Afschrift M., De Groote F. (2022) PLoS ONE 17:e0256311). Coordinates: hip_flexion_r, hip_adduction_r, hip_rotation_r, knee_angle_r, ankle_angle_r, subtalar_angle_r, mtp_angle_r, hip_flexion_l, hip_adduction_l, hip_rotation_l, knee_angle_l, ankle_angle_l, subtalar_angle_l, mtp_angle_l, lumbar_extension, lumbar_bending, lumbar_rotation.", "Slow-twitch fibre fractions (dimensionless): glut_med1 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_med2 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_med3 0.55 (Johnson et al. 1973 via Uchida et al. 2016); bifemlh 0.4867 (estimate: mean of semimem 0.4925, semiten 0.425, bifemlh 0.5425 (Uchida et al. 2016) for the lumped hamstrings); bifemsh 0.529 (Johnson et al. 1973 via Uchida et al. 2016); sar 0.5 (estimate: no fibre-type data, 0.5); add_mag2 0.5173 (estimate: mean of add_mag 0.552, add_long 0.5, add_brev 0.5 (Uchida et al. 2016) for the lumped adductors); tfl 0.5 (estimate: no fibre-type data, 0.5); pect 0.5 (estimate: no fibre-type data, 0.5); grac 0.5 (estimate: no fibre-type data, 0.5); glut_max1 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_max2 0.55 (Johnson et al. 1973 via Uchida et al. 2016); glut_max3 0.55 (Johnson et al. 1973 via Uchida et al. 2016); iliacus 0.5 (estimate: no fibre-type data, 0.5); psoas 0.5 (estimate: no fibre-type data, 0.5); quad_fem 0.5 (estimate: no fibre-type data, 0.5); gem 0.5 (estimate: no fibre-type data, 0.5); peri 0.5 (estimate: no fibre-type data, 0.5); rect_fem 0.3865 (Johnson et al. 1973 via Uchida et al. 2016); vas_int 0.5003 (estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 (Uchida et al. 2016) for the lumped vasti); med_gas 0.5365 (estimate: mean of med_gas 0.566, lat_gas 0.507 (Uchida et al. 2016) for both gastrocnemii); soleus 0.803 (Johnson et al. 1973 via Uchida et al. 2016); tib_post 0.6 (Uchida et al. 2016 (deep plantar flexors)); tib_ant 0.7375 (estimate: mean of tib_ant 0.70, ext_dig, ext_hal, per_tert 0.75 (Uchida et al. 2016) for the lumped dorsiflexors); ercspn 0.6 (Johnson et al. 1973 via Uchida et al. 2016); intobl 0.56 (Johnson et al. 1973 via Uchida et al. 2016); extobl 0.58 (Johnson et al. 1973 via Uchida et al. 2016). Johnson M.A., Polgar J., Weightman D., Appleton D. (1973) J Neurol Sci 18:111-129; Uchida T.K., Hicks J.L., Dembia C.L., Delp S.L. (2016) PLoS ONE 11:e0150378. Specific tension 0.25 MPa for all muscles (Umberger et al. 2003)."]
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
  - coordinate: "hip_adduction_r"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.5
    limit_stiffness: 0.03
    limit_scale: 0.06693440428380187
  - coordinate: "hip_adduction_r"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.5
    limit_upper: 1000
    limit_stiffness: 0.03
    limit_scale: 0.06693440428380187
  - coordinate: "hip_rotation_r"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.92
    limit_stiffness: 0.03
    limit_scale: 0.06693440428380187
  - coordinate: "hip_rotation_r"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.92
    limit_upper: 1000
    limit_stiffness: 0.03
    limit_scale: 0.06693440428380187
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
  - coordinate: "subtalar_angle_r"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.65
    limit_stiffness: 60.21
    limit_scale: 0.061274509803921566
  - coordinate: "subtalar_angle_r"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.65
    limit_upper: 1000
    limit_stiffness: 60.21
    limit_scale: 0.061274509803921566
  - coordinate: "mtp_angle_r"
    stiffness: 25
    damping: 2
    rest: 0
    limit_lower: -1000
    limit_upper: 1.1344640137963142
    limit_stiffness: 0.9
    limit_scale: 0.06724949562878278
  - coordinate: "mtp_angle_r"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: 0
    limit_upper: 1000
    limit_stiffness: 0.18
    limit_scale: 0.014269406392694065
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
  - coordinate: "hip_adduction_l"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.5
    limit_stiffness: 0.03
    limit_scale: 0.06693440428380187
  - coordinate: "hip_adduction_l"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.5
    limit_upper: 1000
    limit_stiffness: 0.03
    limit_scale: 0.06693440428380187
  - coordinate: "hip_rotation_l"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.92
    limit_stiffness: 0.03
    limit_scale: 0.06693440428380187
  - coordinate: "hip_rotation_l"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.92
    limit_upper: 1000
    limit_stiffness: 0.03
    limit_scale: 0.06693440428380187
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
  - coordinate: "subtalar_angle_l"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.65
    limit_stiffness: 60.21
    limit_scale: 0.061274509803921566
  - coordinate: "subtalar_angle_l"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.65
    limit_upper: 1000
    limit_stiffness: 60.21
    limit_scale: 0.061274509803921566
  - coordinate: "mtp_angle_l"
    stiffness: 25
    damping: 2
    rest: 0
    limit_lower: -1000
    limit_upper: 1.1344640137963142
    limit_stiffness: 0.9
    limit_scale: 0.06724949562878278
  - coordinate: "mtp_angle_l"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: 0
    limit_upper: 1000
    limit_stiffness: 0.18
    limit_scale: 0.014269406392694065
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
  - coordinate: "lumbar_bending"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.3490658503988659
    limit_stiffness: 0.25
    limit_scale: 0.049115913555992145
  - coordinate: "lumbar_bending"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.3490658503988659
    limit_upper: 1000
    limit_stiffness: 0.25
    limit_scale: 0.049115913555992145
  - coordinate: "lumbar_rotation"
    stiffness: 0
    damping: 0.1
    rest: 0
    limit_lower: -1000
    limit_upper: 0.3490658503988659
    limit_stiffness: 0.25
    limit_scale: 0.049115913555992145
  - coordinate: "lumbar_rotation"
    stiffness: 0
    damping: 0
    rest: 0
    limit_lower: -0.3490658503988659
    limit_upper: 1000
    limit_stiffness: 0.25
    limit_scale: 0.049115913555992145
metabolics:
  model: "bhargava2004"
  basal_rate: 1.2
  muscle_density: 1059.7
path_fitting:
  tolerance: 0.001
  target_fraction: 0.8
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
    geometry_hash: "6feb2c75c8b98471"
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
    geometry_hash: "76b4fb8172e42825"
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
    geometry_hash: "bad63cdfc761ee95"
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
    geometry_hash: "3389f7f4243e8811"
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
    geometry_hash: "c1aebdd944fa322d"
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
    geometry_hash: "b88ac8b8fea1e8e2"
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
    geometry_hash: "d3b88edf8ddaef11"
    max_error: 0.0004970438788119425
    rms_error: 0.00012929187677582975
    switch_max_error: 0
    test_samples: 3008
  - muscle: "tfl_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 5
    coefficients: [0.5044806499551258, -0.047039348146957406, 0.02657169647886931, -0.013881868743730996, -0.00816979490169917, -0.0077457964647592885, -0.01387496812873844, -0.021542921603050297, -5.571643684977071e-07, -0.0011009015323320158, -0.0002349179645217492, 8.092124936771455e-06, 0.003728956217576599, 3.6028367624304755e-06, -0.00207578937880209, 0.001024925300729799, -0.004659724678595322, 0.0014938995992373346, -3.891772729907427e-06, 0.006281268678944667, 0.009206027614804872, 8.905054508270422e-06, 0.0007676335135213219, 2.5150645656734665e-06, 9.705457729430596e-06, -0.00038795107467652244, -0.00021713874968756574, -1.0895121611679584e-05, -0.001123834935097388, -8.530942393659773e-06, 4.417486467666023e-07, 0.0006148605353061348, 5.343339074166356e-06, 5.399416929985928e-06, 1.14388359658788e-06, 0.00016748757117242746, -0.000176014678084534, 0.0006685318898042017, 3.681531394719031e-06, 0.0021978334596425408, 0.0009839163162794567, -5.603575746830323e-06, -0.0007606092993568247, -5.415523698473071e-06, 2.0380245004191332e-06, -0.0002284715753925247, 7.728520560559001e-05, -1.80265049331646e-05, 0.0032951878741760577, -1.899257102608953e-05, -7.77621626913892e-06, 0.0009666894195770069, 7.621892018056348e-07, 6.0599897805546145e-06, 7.752724987040156e-07, -1.1506672941797956e-05, -0.00011386073284197041, 1.173433381385605e-05, -0.00023981625586814108, 2.438733454608447e-06, -5.305063420199527e-06, 4.7896713827466534e-05, 9.853515946565447e-06, -7.130627434073267e-07, -2.1936543677351737e-07, -9.693244073159761e-06, 3.603145890843363e-06, -6.636790454182929e-06, 3.0442578758238867e-07, 3.306146868268125e-05, 2.256999548385776e-05, -4.0014922659156305e-05, 0.0001144810223884285, -1.0792209615837298e-05, 0.00022041926402475631, -0.00032716470766756486, -2.302540793543295e-06, -3.86607573052668e-05, 2.904833102168307e-06, -8.410592673168395e-06, -4.279424165077306e-05, 0.0008625019706461506, -1.6799666504387583e-05, 0.0016222400859680379, -1.831090748278694e-05, -5.401236964169305e-07, -4.106817792421863e-05, -1.1661448084915073e-05, 3.930807026186966e-06, 8.599295103813887e-06, -6.70135983787812e-05, -0.00030239668319896417, 2.6758811966401305e-05, -0.000442386040311539, 1.809110416838096e-05, -1.2328725788362051e-05, -0.00022073230574661912, -8.236574949130884e-06, -5.074650353037046e-06, -4.02305824906807e-06, 8.292689352571597e-05, -1.1172102047077432e-05, 5.43457733424094e-06, 3.031093937126983e-06, 3.869786302525843e-06, 9.625455818647863e-06, 1.9737152546960526e-06, 2.4711427642079907e-06, -3.493227694851581e-05, -7.824293337669723e-07, -3.2625822123439663e-06, -7.10694420709135e-05, 1.72356841119181e-05, 5.603074322971282e-06, 4.104936978283865e-06, -1.8524508645772656e-06, 6.563522548937167e-06, 1.1473175691350547e-05, -1.439805684031434e-06, -7.349244634517001e-06, -1.040433950774466e-05, 1.0226015831233334e-05, -6.463519375642766e-06, -1.7764482878442924e-06, 7.046437161428861e-06, -5.889791291062577e-06]
    geometry_hash: "6081042527622c3a"
    max_error: 0.0008411554781563857
    rms_error: 0.00020275245132621934
    switch_max_error: 0
    test_samples: 3016
  - muscle: "pect_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 4
    coefficients: [0.09908951013092338, -0.014493271723717937, -0.024426035184969188, 0.0009229857511999914, 0.0031414021955573656, -0.007335076442685991, 0.004328068486445095, -0.0015392339382644111, -0.00029003201018651755, -0.001625383409500722, 0.0010102006650673132, 0.001660362572784942, 0.0011466401533069832, 0.00044462680556097307, 0.0001595589547050046, 5.094361886839521e-05, 0.0003307643008987941, -0.0004736495778561801, -0.00010982400314814393, -1.5950968889796662e-05, -2.4573223988290633e-05, 0.0006770446514722529, -0.00018352291916717107, -0.00030068719284242606, 0.0007967952951316133, 0.00014552276971924167, 0.0001235175175020059, -9.919000766796524e-06, 0.0002942346708358312, -7.833582346517586e-05, 3.847297274458064e-05, -5.704474334412726e-05, 0.00015574767805271158, 5.8167168879879094e-06, 1.5678574455307428e-05]
    geometry_hash: "a2d5acaa155d36a5"
    max_error: 0.00039985570776834845
    rms_error: 7.505809256428172e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "grac_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 5
    coefficients: [0.44288731090841554, 0.020863863176346677, -0.040134367867362436, 0.002456832102477501, 0.0370179407766837, 0.010526006855204367, 0.0036794155934906096, -0.0030148550993509804, 0.0009274940727743283, 0.0024234318288961984, -0.0008657544209082058, -5.0278957917699625e-06, 0.001010986762637624, -0.0010372220728497195, -0.0017450170876931158, -0.0013214033361007202, 0.0016784660296556178, 0.00039417142784614254, -0.0002152370046110469, -0.0031214477042121914, 0.0009523635106350785, 2.5913386892328617e-05, 0.0004987249723944213, 0.0002730670096253182, 0.0008246167565490742, 0.0009805564714659707, -0.0005942614161931491, 3.326857225124581e-05, -0.00010398328260549398, 0.00020725900104302342, -4.939699882000582e-05, -6.879645589810404e-05, -0.00012479436867344253, -0.0009120447951817103, -0.0022273992347697294, -0.00029258074507335904, -0.0002961121604355587, 0.00017911861503171943, -3.024385334178622e-05, -0.001252437577698216, 0.0005574877187917393, -6.934659642376165e-05, -0.00016730693114867112, 2.3251569805444854e-05, -0.00014644794231049162, -0.0002468359510747899, 0.00016191455540995006, -5.2952906341565025e-06, 0.00027260949883302766, -0.0002965120564090803, 8.825711120871942e-05, 8.529692743358221e-05, -0.00016536807465716103, 4.320691044175376e-05, -4.618382914843321e-05, 8.170774149622341e-06, -1.0747010240678372e-05, -8.411352961040818e-06, -0.00010338023467546521, 0.00017325054167602292, 4.5161636690748196e-06, 2.5234774895458143e-05, -1.373183599362689e-05, 0.00017420860229551546, 1.0034548419972828e-05, -1.1747644318607904e-05, 3.208372898763531e-05, -5.617215033929691e-05, 4.512243634834163e-05, 3.346153891041442e-05, 4.0696607463361214e-05, -5.714695021722792e-05, -2.5581304230019213e-05, 1.5353156227693136e-05, 0.000221331555389547, -6.3905881679132e-05, 9.798287803971849e-06, -2.7301043249104834e-05, -2.1188454786534608e-05, -5.045862714834125e-05, -0.00010418769061104091, 5.706249023478672e-05, 5.349899352623037e-06, 7.229063505106847e-05, -0.00015725211252767696, -1.5129971904074595e-05, -1.0590256621191972e-05, 4.9889039110456033e-05, 6.222458834912325e-05, 4.5565803958855304e-06, 2.3969288329009452e-05, -7.961538546717835e-06, 1.2764840628310088e-05, 2.7336988226470355e-05, -4.501871536787055e-05, -4.350371077077202e-06, -3.5373110205646924e-05, -2.3973284470608564e-05, -0.0002795733959140179, -2.45499197647273e-06, -4.477058478748368e-06, -3.824345723894901e-06, -0.00013656540468820775, 1.2278509796816215e-05, 5.027209396216526e-05, -9.935043669011043e-06, 6.773305748097396e-06, -4.848153096670739e-06, -4.447262511461708e-06, 3.468373422091145e-06, 2.650230737447532e-06, 1.9609915380105318e-05, 7.289257238047502e-06, 0.00013160674728245308, -4.114978060496288e-06, -7.971773400839328e-07, -5.909508060296259e-06, -9.139566528694943e-06, -6.470191348281431e-06, -5.83395526574773e-06, -1.940401963161217e-06, 2.340889985632172e-06, 3.156341575907728e-05, -2.4247078230686643e-06, -4.846656908834691e-05, -0.00021216287421413926]
    geometry_hash: "816f2c723829d2fd"
    max_error: 0.0003502356475746371
    rms_error: 0.00012311546893344042
    switch_max_error: 0.0034087432352659652
    test_samples: 1747
  - muscle: "glut_max1_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.21154520055126355, 0.031054514841018722, 0.015038892804191961, 0.0010495416390238475, -0.003981291104174439, 0.000730795782839492, -0.02235036290830134, -0.001807176079679999, 0.012118694070752611, 0.001710836505132542, -0.000797754641777565, -0.004542224828808847, 0.0032279029358697957, 1.72057633496683e-05, 0.002839456292710085, -0.005188579338038384, -0.00017125782699421024, -0.0001571753459029172, -0.0025050546763940394, -0.00029331684600092487, 8.774745316850238e-05, 0.0003596870355855957, 0.00026163361610026374, 0.0007828573970340523, -0.0044374596958315525, -0.00021037509333206105, -2.762973650907357e-05, -0.00042990686329809694, 0.0016923282259905035, 0.0009460203863116978, 1.739246045706355e-05, -0.0001373768079290477, -5.797793966651191e-05, -0.00025314868380649485, -2.1552060549449602e-05, -8.404149436454902e-06, 1.515266720688201e-05, -9.440957636080553e-05, -9.339551432334389e-05, 4.353795689050389e-05, 0.0003866797880911408, -4.520239315093472e-06, 0.0004362627816382602, 0.000593378029652891, -0.0004895098830045138, 2.1791458834041335e-06, -1.1723847956770256e-05, -0.00021649511381804283, -0.00018306428975615037, 6.03597667656782e-05, -8.325376751456982e-07, 1.0915372527683605e-05, 3.270673781193826e-05, 4.9365327688002315e-05, 8.604149927759789e-05, 1.746701622159982e-05, 3.538027284997437e-06, -2.3505161729920268e-06, 1.952922058336668e-05, -1.8902838451889413e-05, 0.0001189484626814653, -7.31505135519033e-05, 6.0742551324406095e-06, 4.880002188423269e-05, -0.0004760518752549092, 9.71928075696892e-05, -2.3047728240344645e-06, -1.92240853904501e-05, 1.586000629921681e-05, 0.00036744385928560736, 2.7496780940091124e-05, -1.4530196076870384e-06, 3.927725552944184e-06, 1.5972334452477044e-05, -6.33589097898204e-06, -0.00013923082178741615, -3.0538534203050744e-05, 5.027781991085248e-08, -1.373529446394947e-06, -2.485244960123931e-06, 7.849876649831939e-06, -9.872752439563169e-06, -1.5343482168329052e-05, -2.2752917913920712e-06]
    geometry_hash: "589db1c2d5b25292"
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
    geometry_hash: "335e36b5e2950ab2"
    max_error: 0.00041689020928634135
    rms_error: 8.229492428270519e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_max3_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.2744902346639465, 0.05627158090573222, -0.024072571314288662, 0.011820093947599811, -0.0032311036169033742, 0.021865146150591968, -0.007012395002381385, -0.001983284233582626, 0.002885967266884501, 0.0014830078712090395, -0.0017987198994938933, -0.004952722371894886, -1.86342515211113e-05, -0.004361550704252061, 0.0043200194646633, -0.000449011417445703, 0.0006280884923536034, -0.0009329266416688825, 0.0004418191567758241, -0.00042748068400333747, 0.0002558388210893775, 0.00037687924909246865, 0.00018874435566178292, 0.00010363488414439845, -2.028500345611856e-05, -0.0005569933903447297, -0.0008894415725634744, 0.0013030297675674586, -0.0014807733389397904, 0.0003225923479013397, 0.00013252247991143496, -0.0002872079750637609, 0.0003334930421118053, -0.00020291916145430324, 3.4289936065932322e-06, -4.1668307187938e-05, 2.9194517032226052e-05, -4.8053232849476526e-05, 0.00046815886858733805, -0.0004182741231596982, 9.792117043114322e-05, 0.00037350219313436386, -0.0005612389650561447, 0.0003869096763438196, -2.3329988140759084e-05, -0.00020253774954065337, 0.000436077396976101, -0.0004950455529049027, 7.346204710024173e-05, -2.4687898076002368e-05, 2.623944672835705e-05, -8.345278380023567e-05, 8.748436337268552e-05, -2.524222760359613e-05, 9.23073724953281e-06, 7.88873914997115e-06, 8.897518183108713e-06, -4.3830586540022625e-05, 1.4567157577571203e-05, -0.00015485216592207423, 8.411387787899531e-05, -1.0081162268951298e-05, -7.97163792946167e-05, 8.99730153018948e-05, -5.887199431548842e-06, -4.489291110061317e-06, 0.0001360966147082287, -0.00028873961954997414, 0.00026326102849260323, -9.904838609751747e-05, 2.1152787512303754e-05, -4.877189315639403e-05, 0.00014988241995209044, -0.00014869528316372542, 5.8811292186297994e-05, 2.4561886906664076e-06, -9.646714388915334e-06, 4.086018627596484e-06, -1.8797314056744335e-05, 1.9138302181473544e-05, -7.296329110586307e-06, -3.693019459748867e-06, 5.373120684744467e-06, -1.2784687244290785e-06]
    geometry_hash: "3b99a0094ee2ba91"
    max_error: 0.0007837665341658973
    rms_error: 0.0001026253482803691
    switch_max_error: 0
    test_samples: 3008
  - muscle: "iliacus_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 12
    coefficients: [0.18915514082798765, -0.03754289949975792, -0.006962077840489681, -0.0027895106771671854, -0.000700044303386515, -0.007296452642275835, 1.3198939188446667e-05, 0.0033617220275527007, 2.9083509071041973e-05, 4.7191421891543344e-05, 0.0016021694229011337, -0.0004064905682997848, 0.00044451621717539366, 0.004069330633197965, 8.43743379711852e-05, -7.45430118545926e-05, 0.0007376351673810698, 0.00030560163691175914, 0.0003230455141904927, 7.694353909163296e-05, 0.000737256055494348, -0.000874194360081898, 0.00011096353970327557, 0.00011223509838938629, 8.911474237018833e-06, 5.067305869427864e-06, 0.0010508874555797821, 0.0003850704225694587, 0.0003865419042566149, 2.5642545635064154e-06, -6.0335357577884434e-05, 9.990675981948949e-05, 6.982366401854537e-05, 1.2153563133219545e-05, 7.035418795710824e-07, -0.0001743908974320573, -0.0006680731578329153, 0.00013254961812870876, 0.0005264546198385287, 6.821475384064748e-05, -4.032865022777511e-06, 0.0004541999176688093, 6.686438584852727e-05, 1.8411726066189553e-05, -1.2398310199240635e-05, -6.166449204146418e-05, 0.00015118419679084017, 0.00010375465813724165, 9.841716956608643e-06, 9.357674526990268e-07, -9.227318568820777e-05, -2.1953953428595115e-05, -1.7525756324556565e-05, -8.359881840482161e-06, -2.4355506341426953e-06, 4.321942443628512e-06, -0.0004070493307931921, 0.0003345339760880636, 6.301670295505321e-05, 0.00041115310962169143, 2.8620308876396872e-05, -1.0782038181888167e-05, 0.0002717669612035035, 4.769397359555209e-05, 5.761210702463222e-05, -6.340658670354117e-06, 1.709331401413081e-05, 7.912674281062925e-05, 3.760208175548486e-05, 2.6219290422479656e-07, -2.2007465927171197e-06, -0.0001580212571228652, -3.692697422694887e-05, -2.9573426533205002e-05, -4.393144613735049e-06, -6.633240062366526e-06, 1.6203335351874617e-06, -2.6084278467096044e-05, -2.9412784664875917e-05, -2.1212818784901838e-05, -2.2980710251706127e-06, -3.281707227791261e-06, -2.6623683848770067e-06, -2.6618206060957147e-07, 4.148365360717889e-05, 0.0005341856793789457, -2.8842104609266673e-05, -0.00020154817554092358, 1.5759147059646842e-05, 4.458627501661169e-06, 0.00017987943434530427, 5.4215917353839195e-05, 4.377816990376484e-05, -4.550631088762779e-06, 1.2878013263934465e-05, 3.688371519736788e-05, 1.555799442992515e-05, 2.1473396430900647e-06, 1.0407156321022096e-06, -9.938514517925845e-05, -1.4850947596100777e-05, -4.0116470899647035e-06, 8.680591189552387e-06, 6.417794495757665e-07, -1.3905387326466787e-06, -4.8242374994560126e-05, -5.1481393295097496e-05, -3.554451397554428e-05, -1.1901317260503057e-05, -3.33252905054667e-06, -2.3869872878098998e-06, 9.162444063417968e-07, 7.666296544935623e-06, -8.577494493084515e-06, -4.791169793377343e-06, -6.1290702302020115e-06, -2.101642320265072e-06, 7.201997526830946e-06, -9.292074475899875e-07, 2.468469495458849e-06, 0.00029531979658883694, -2.7315753394588708e-05, -2.8986928994891247e-05, -0.0003216609290132362, 1.7467401338820393e-05, 8.693735056618318e-06, 8.249094769542706e-06, -2.2941089720512882e-05, -1.5707960301133884e-05, 5.778744747099957e-07, 4.017891652895838e-06, 1.5934280074639066e-05, 1.8010120322747028e-05, -5.251970749757093e-07, -2.014612080275331e-06, -6.032878293092165e-05, -1.3072150522196769e-06, -2.019738271215811e-06, -4.070343508859148e-06, 2.258089262326176e-06, 3.1487190868392708e-06, -4.232125450869264e-05, -3.893676884082847e-05, -2.502194372638119e-05, -8.231176266014603e-06, -3.653724233104556e-06, -2.702011203103324e-06, 4.1407132827552134e-06, 1.4349766538112316e-05, -1.7898467679391234e-05, -5.5623797958637305e-06, -1.8492882207015627e-06, 9.315229622312423e-07, 1.4190943209374192e-06, -2.6214621785754234e-06, 4.466922770736775e-07, 1.0539233714490176e-05, 8.916629682642471e-06, -3.712903367752707e-06, -3.1855385446066466e-06, -4.692558909323273e-06, -5.967214780103899e-06, 2.4350646078634275e-06, -3.5876631325309246e-06, -1.99755328960886e-06, 6.17208098701184e-05, -0.0003292383765701145, 1.5940380565151847e-05, 2.494068756953788e-05, 1.2510132735948423e-05, -2.63674319895983e-06, -7.497240950081261e-05, -5.428184437758071e-05, -2.379634714473057e-05, 3.4445213565857887e-06, 1.462415321098981e-05, 7.658380479942295e-06, -1.1084302986821365e-05, -2.31762552069831e-06, -1.3073283049217418e-06, -3.558592219459474e-05, 2.938038735167868e-06, -3.0234822812528448e-06, -5.16370883999708e-06, 1.7944671173019075e-06, 4.491759186640908e-06, -3.0505014120092472e-05, -2.4909257230873884e-05, -1.0339715144537507e-05, 5.2866194120243116e-06, -5.411927264505343e-06, -3.679966425852137e-06, 1.5770576469885453e-07, 9.199342723056223e-06, -1.571307923371975e-05, -1.090434082608151e-05, -2.612205866830109e-06, 1.3501453526355519e-06, -4.841466950474452e-06, -7.094832647344336e-06, 1.0629436933150494e-07, 1.5970972361310893e-05, 1.4499415429623639e-05, 1.8467136186735588e-06, -8.30845575826166e-06, 3.7336776305351447e-06, 7.882344959449895e-08, 8.505196947258827e-06, -3.786770582336986e-06, -2.561353645997587e-06, 4.597909352184283e-06, 3.6072854761393433e-06, 1.240835805718367e-05, 4.509766823759914e-06, 9.024012486915828e-07, 8.43554620043385e-06, -8.155920259173732e-06, -4.441337066888619e-06, 1.7392301303044554e-06, -8.548438585787569e-07, -0.0001728124084287493, -6.879574631092711e-05, 2.1684972580596382e-05, 0.00020144195882516747, 4.6685793926136045e-06, -8.318753821179639e-06, -1.7431904335344443e-05, -6.330071960666515e-06, 3.08627719054869e-06, -1.088993217306161e-06, 1.2944653500065477e-05, -5.130690447743518e-06, -1.2969926125136862e-05, -3.666576137119428e-06, -1.4379380068220088e-07, -1.0739628167025434e-05, -1.2103622327461263e-05, 4.186470450904596e-06, 4.867162508352741e-06, -2.5050356700359533e-06, -3.427942310918523e-06, -1.6632125474999002e-05, -1.4402515448725623e-05, -1.8071416776523006e-05, -7.82708985969437e-06, -1.0534576293786994e-06, -2.786423401331195e-06, -5.138394985350545e-06, 6.7309314647104895e-06, -4.523214358708427e-06, -3.72449454862368e-06, -9.227866272232336e-06, 1.492681850554822e-06, 1.0172902315288317e-07, 8.54648898509055e-06, -4.5955668071606306e-06, 7.965306616588804e-06, 4.027183681694596e-06, 8.677454521766838e-06, 3.850534871271185e-06, -3.163223607690293e-06, 4.261099894302133e-06, -7.996061801135603e-07, 1.029639257222269e-06, -2.0322428610236308e-07, 3.389692531514279e-06, 6.5825389409130036e-06, 6.588879209950738e-06, 7.004575025878775e-06, 1.7941181984721945e-06, 7.953689663127357e-06, -3.5572623343167282e-06, 3.122879745365809e-06, 3.6836206625380544e-06, 3.5395380607422116e-07, 2.543209174797607e-07, 4.679562131693878e-06, -9.001700050345769e-06, -7.479517369179107e-06, 2.9836988942947e-07, -5.046284256037627e-06, 1.8089356305476716e-06, -3.010642199947114e-06, 1.0783466179516425e-06, 4.167097826513529e-06, -7.511989279549385e-07, -8.675036048151512e-05, 0.00019569677966003454, -3.193071730042769e-06, 3.9597704076340626e-05, -1.244812390596441e-06, -6.069156163194771e-07, 4.280373063751563e-05, 2.287126341630624e-05, 1.5399849269671186e-05, -1.5634837343863904e-06, -3.6655741502383535e-06, -7.481159975003467e-06, -2.443456601858562e-06, 6.147497740820703e-07, 4.274606835756926e-06, 8.904533163854522e-06, -7.270688304237891e-06, -2.9861248485524706e-07, 5.5337700360676555e-06, -2.773594344199637e-06, -9.077744189091193e-07, -1.5944831210378364e-05, 5.714452622111966e-06, -1.123887980369424e-05, -4.943095472471173e-06, 9.038634986004803e-07, 6.631719454220905e-06, 7.686433281171848e-07, 6.72665841628372e-06, -8.082176408855902e-06, 4.720442022291924e-06, -2.947368264815569e-06, 3.118674390566818e-06, 8.363963547125877e-06, 3.825745763985588e-06, 2.8826598497601548e-06, 1.1182930425486941e-05, 5.286809187608856e-06, 4.7549562470062075e-06, 7.313056194421807e-06, -1.1056569148708103e-06, -1.2501984745224244e-06, -4.745494623757521e-06, 7.637024982670519e-06, -1.3875009680753114e-06, 4.007857815306917e-06, 5.298069221414525e-06, -6.350802862422543e-06, -6.764110964361947e-06, 2.720710246266703e-06, -9.266835968482603e-06, 1.1851569086613658e-05, 2.591067324225088e-06, 6.871353185442663e-06, 2.646290219942614e-06, -7.0102907445619165e-06, -1.4449693860955092e-06, -3.241778613206414e-07, -8.062073749522943e-06, -8.287136161475709e-06, 3.707138001346618e-06, 2.57292188022634e-06, -7.1066153191152906e-06, 3.393396695410224e-06, 3.4782771589029593e-06, -5.240020989236104e-07, -1.7683618820616236e-06, -2.870583584791003e-06, 9.343641584092027e-06, 5.701462765739734e-06, 3.138030848472284e-06, 4.9792551224705e-06, -3.64846266049735e-06, 1.7332867632538462e-06, 2.4345334772850723e-06, -2.666206188371713e-06, 1.984148605656069e-06, -3.2134703295624473e-06, 8.274392946873945e-05, 0.00010226708458358443, -1.5667003988656066e-05, -0.00012003617563099196, 1.9359311730653912e-06, 7.342090401149331e-07, 1.6537005713677728e-05, 5.879319622823467e-06, 5.989661901007037e-07, -1.5215021843724572e-06, -1.0896434095448119e-05, 7.201256349626682e-06, 4.744795164948358e-07, -4.5886209654378096e-07, -2.86964530126528e-06, 5.929902549433255e-06, -1.4954112729824245e-06, -3.837104488034568e-06, -8.858428735668198e-06, 2.734673520385065e-06, 9.313040546610512e-06, -9.190358513935763e-06, 6.952904740978147e-06, 9.233633302286829e-06, -2.499020109178087e-06, 7.402512122154262e-06, 1.3077962439165403e-06, 5.495186929128483e-06, 2.4615244827686465e-06, -1.4186402994271989e-05, 4.936921828782497e-06, 1.1819592782158478e-05, -7.1815174936088875e-06, 1.1413165441870162e-07, -1.6873781450489184e-06, 2.077378177632782e-06, 1.0328918899731371e-05, 6.464665785447913e-06, -3.938780220895886e-06, -2.151496627924323e-06, 5.326755555368893e-06, -6.7614482041092555e-06, 9.212751479121897e-07, -3.0740232799504984e-06, 1.820726433633635e-06, 6.468927466464813e-06, 3.032117951879759e-06, 9.235210949052682e-07, -1.585132426857249e-05, 4.856137546405146e-07, -2.434073360593367e-06, 1.9884425485771027e-06, -4.327485491637761e-06, 1.2520833559420065e-05, 6.526009399231638e-06, -7.487133197569657e-06, 2.973021824936363e-06, 1.6088474955597013e-05, 7.688894424464726e-06, -1.0219686812557668e-05, 3.180202756889914e-06, -3.6011389765947616e-06, 5.254529349043619e-06, -2.0398056321511674e-05, 1.2867560762857805e-07, 2.8924906312796944e-06, -3.071408726340021e-06, -7.85616021341123e-06, -7.045408466955339e-06, 8.722769754652435e-06, 1.0689545819112338e-06, 7.777609031767145e-07, 4.727274478593056e-06, -1.19559279972548e-07, 6.546029965057691e-07, -5.576603325482434e-06, 9.044161985887891e-07, -2.7375696151326465e-06, 2.1279858647446646e-07, 1.107920051987353e-06, -9.325949381838017e-06, -9.40025634108981e-06, -4.000511544565324e-06, 4.028611895482254e-06, 3.6924707524208826e-06, -5.43837930565996e-06, 4.2558301325383526e-06, 9.38668400809975e-06, 1.8262235540107866e-06, 3.5852955175088287e-06, -1.972801668651986e-06]
    geometry_hash: "78febce1f5b158fc"
    max_error: 0.0005496967281232445
    rms_error: 9.880457111978108e-05
    switch_max_error: 0.010222073568505963
    test_samples: 2055
  - muscle: "psoas_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 10
    coefficients: [0.24383826987737864, -0.03624236364920499, -0.008616581324785605, -0.00202481781462505, -0.0005467286536728833, -0.010008576370599478, -8.078868296157885e-05, 0.003081294529957847, 4.258893392292168e-05, 6.012552135940175e-05, 0.0014467352596317991, -0.0015304149126610057, 0.0003243622385255061, 0.0035820866992415648, 5.1916629953695195e-05, -9.105407279851125e-05, 0.0009384496239166382, 0.00025790714313914304, 0.00023772613372618787, 5.509664943767996e-05, 0.0006164948333734408, -0.0004248530324557639, 0.00010125177654368447, -0.0001705309243079085, -5.243909224607657e-05, -1.4518541273431721e-05, 0.0013918727245215913, 0.000329289054598277, 0.00028799603250210534, 1.4889776721142054e-06, 7.864173390958589e-05, 0.00011197023066683198, 7.26742825921066e-05, 4.902766754871635e-06, -7.920952697580679e-07, -0.00011956061507666949, -0.0002226280697636385, 9.726942305926891e-05, 0.00041102091376454944, 8.468819087439337e-05, 6.3071742974537e-06, 0.0006385963542175331, 6.93424086162508e-05, 1.5492599582046644e-05, -9.28945505370857e-06, 0.00019092229034409878, 0.00018474348575217429, 0.00010691037446339512, 1.147629425259155e-05, 9.882304329507422e-07, -7.809446786424556e-05, 8.708230246813693e-06, -4.861070723489401e-06, -8.823696507770643e-06, -1.2464641833102616e-06, 2.0818721254097064e-06, -0.0003131333355576437, 0.0001384687979690723, 3.949981452404637e-05, 0.0004060466082766075, 6.847935002926417e-05, -2.071529534682577e-07, 0.0003210842240490206, 5.4952007046062686e-05, 3.848236600363788e-05, -5.620250237474092e-06, 0.00020308714663577087, 0.00011179950890132217, 5.376562555845758e-05, 3.3308072433403133e-06, 4.114759869559034e-06, -0.0001245978904024237, 2.200303560270454e-05, -2.066732323681875e-06, -7.440354691705393e-06, -4.87694837469708e-06, 1.836235312151782e-06, -5.928057598772065e-05, -2.9221309076906647e-05, -1.6386087279222985e-05, -1.1161941219452644e-06, -1.467509608659823e-06, 3.2973514198446863e-06, -1.231435901252278e-06, 3.688326208229474e-05, 0.00021352970501918597, -1.588465394516728e-05, -0.0001932599820663089, 5.322671770954144e-07, 3.957017208338568e-06, 0.000188600513715049, 4.956306343966351e-05, 2.8153697559624514e-05, -2.8460572520721995e-06, 0.0001209548720183956, 5.277261528342974e-05, 2.1971363866865407e-05, -2.7953650480570674e-06, 2.0535768518548e-06, -7.374644588412935e-05, 2.5299967994117255e-05, -4.04967168621154e-06, -3.898255091532476e-06, -7.453042272085794e-06, -5.467427138484652e-06, -0.00011104573398042122, -5.241424736642303e-05, -3.1117461190696364e-05, -5.729734458761887e-06, -5.7388895852555075e-06, 4.771320819595059e-06, 2.2060582912050734e-06, -1.4013423689700956e-05, -1.91079930721874e-05, -7.332336172841271e-06, -5.376939124860142e-06, 4.293945316703466e-06, 3.75751818750029e-06, 2.9197146007668365e-06, -3.367297792187129e-07, 0.0002341249611644298, 8.239834056629062e-06, -1.5628816060300122e-05, -0.00032233665603336505, -4.3032051115085215e-06, 4.554391756367023e-06, 2.6668405456420347e-05, -5.963066893112579e-06, -1.3992440261966509e-05, 4.048175805541843e-06, 5.217649791690659e-05, 2.4634980802433904e-05, 1.38326513538314e-05, -4.179820858609303e-06, 2.5916246104915874e-06, -3.591863780185568e-05, 2.4710597945909348e-05, 3.7881411131231054e-06, -3.0400514307052664e-06, -4.505859431314236e-06, 6.472519957395698e-06, -9.062167127526569e-05, -3.393700802168274e-05, -2.0280548521316434e-05, -6.594482133743012e-07, -5.6152541682894845e-06, -9.90510846859005e-07, 6.075678647227889e-06, -3.440038635568751e-05, -4.868084142543707e-05, -2.39179473122089e-05, -3.7591828339406346e-06, -1.6388480904860096e-06, -1.1150033134834262e-05, -1.3288254856905484e-06, 5.012533232999707e-06, 1.0138031920110545e-05, -9.552590623557785e-07, -5.43369681482556e-06, -2.138558380441164e-06, 2.4724528902800435e-06, -1.5065635618745723e-06, 6.767121264027119e-07, 1.3451128526253243e-06, -3.9174605008661755e-06, 4.840377261144882e-05, -0.00011421071404668386, 1.821257148750313e-05, 2.4294327856610372e-05, 1.5054644343655971e-05, -1.5109100689295125e-07, -5.9383147599648924e-05, -4.111117303770247e-05, -2.2086887418845126e-05, 1.0964576208005334e-06, 3.5524292950793886e-05, 5.660788903353145e-06, 4.503091911665134e-06, -4.759113612433369e-06, -2.414850474249739e-06, -2.0339552795806647e-05, 5.084433758134444e-06, -5.645626219700531e-06, -4.99735999311273e-06, 2.2409780224248187e-06, 2.9745334413528372e-06, -6.294728256163157e-05, -2.0550252666318655e-05, -9.219341441603967e-06, -2.9039729311421243e-06, 1.8733722101579235e-06, 7.785535104277324e-07, -7.966110557326433e-07, -3.427728541956822e-05, -3.733390159647191e-05, -2.0410615202454435e-05, 4.38683858635133e-06, -1.2273742389806447e-05, -2.2450130339832027e-05, -1.497958299037757e-06, -3.570683951818208e-06, 1.5061410825959545e-05, -8.916820908946336e-06, -8.836462308814611e-06, 5.2385175421493194e-06, 4.279050549822458e-06, -1.8128708354274372e-06, -1.4437832316307256e-06, -5.588845567768794e-06, -2.2247635629811047e-06, 1.047716621090561e-05, 5.421808313576823e-06, 1.0406774934532583e-05, 2.0835696353129964e-06, 2.313817509414484e-06, 1.0262338187237723e-05, -9.586448937530422e-06, -3.5622536304314357e-06, -1.7034419364960794e-06, -3.562540935924456e-08, -0.00013587579581052082, -2.7980769802995813e-05, 1.8010668827176438e-05, 0.00021173625302287044, 1.349263149933976e-05, -4.682290549076269e-06, -2.15507903467146e-05, -5.150897201741865e-06, 1.373650479208533e-06, -2.799671749547219e-06, 2.6142231407619956e-05, -6.603380799214672e-06, -6.857267572904764e-06, -4.189659651952123e-06, -3.5790915906618114e-06, -3.414514277574942e-06, 8.997759427470895e-07, -3.6032652312240504e-06, 4.154687680077076e-06, -2.4083441922362588e-06, -1.3949740696674533e-06, -3.413421346925093e-05, -1.050553390042223e-05, -3.169012901901919e-06, -1.642208821953135e-06, -8.630507861666092e-08, 9.345731929581108e-06, -2.198839880560956e-06, -2.3906348356770047e-05, -1.9841196138143438e-05, -1.869686237235376e-05, -9.420690383446095e-06, 1.3367328868614619e-06, -6.979239629718646e-06, 2.173129351625214e-07, -3.2634653929066883e-07, 4.582214016462176e-06, -1.4407000190340264e-05, 4.95932914250015e-06, 7.453048574313218e-06, 1.0729057818718212e-06, 3.7705218849999405e-06, -3.0388053591263744e-06, 3.4712819583180788e-06, 6.232960976092776e-06, 1.7797336311184565e-05, 8.22419277292036e-06, 1.0076877839339646e-05, 1.998877563661719e-06, 1.3241356721992736e-06, 4.397732461421569e-06, -3.883903580134969e-06, -5.460547871128086e-07, 1.8386121483270656e-06, -1.158082773795783e-06, 4.892691377442065e-06, 1.3592845695744961e-05, -9.065647890031274e-08, -4.021341559001411e-06, 8.07457851952265e-06, 1.290373558708442e-06, 2.0579128221772314e-06, -2.5101670901269566e-06, 3.612008004872191e-06, -2.427774021565935e-06, -2.2712790137213843e-06]
    geometry_hash: "ff468092560a087c"
    max_error: 0.00045849614807863537
    rms_error: 0.00010782962939611385
    switch_max_error: 0.006803695638131935
    test_samples: 2055
  - muscle: "quad_fem_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 8
    coefficients: [0.0837011062382174, 0.011257394392260015, -0.01346040285808115, 0.02481910220524714, 0.008527536149978882, 0.016465270051376425, 0.000545030952308145, -0.0017438634958907046, 0.0013957054430502986, -0.0007170424516267054, -0.0014678885238714235, 0.002458490447854383, -0.008548055859673448, -0.0010718635315617932, 0.008224732727770905, 0.001553636965951326, 0.00018283793505764127, -0.0011887415760082143, 0.00010349930671298204, -0.0005132571433289771, -0.0004997450886720953, -0.001917713043021905, 0.0009697289130729472, -9.836464351838388e-05, -0.0020138513847502548, 0.000362303592769701, -0.00024267281280758132, 0.0014296471300388354, -0.002977291662993845, -0.00020157556977394098, 2.491090709494762e-05, -0.00013968563576557106, 0.0005467375516496965, -4.953314287700294e-05, 5.500656663816772e-05, 0.00024232443027593948, -0.00017216885555548835, 0.000814075314216689, -5.7428503795135695e-05, 0.000559217917625621, -0.000279153551642062, 9.72352409761357e-06, -0.0006086954103348577, 0.0002602342744885047, 0.00013547397462911355, -1.9443688788894885e-05, 0.0001499965435902538, -0.0005407976351979519, 0.00011199677871485287, 6.908235180755084e-06, 2.003494993632682e-06, -1.64830045971661e-05, 7.101571826777554e-05, -4.8915961981977504e-05, 3.068915662239872e-05, -6.464379608273783e-06, 2.8882284822138516e-05, 0.0003059183225220731, -0.0003530071456164425, -3.4605042991434757e-06, 0.0004902283497283435, -0.0002818321452562124, 4.243802409084922e-05, -5.235129553400803e-05, 0.0003024543435266241, 5.987630413045248e-05, -3.551575059555558e-06, -6.108794751447592e-05, 8.277782905174855e-05, -3.277666268344379e-05, -4.970020826073924e-05, -4.8408512549772584e-06, 2.215129917011632e-05, -7.777764334956378e-05, 8.016946836078689e-05, 2.340389232537938e-05, 3.033084103006627e-06, 6.660668737420049e-07, -2.7411238711258308e-06, 7.548155844209215e-06, -9.468137201422922e-06, 2.9104855322613596e-06, -8.69356199583643e-06, -2.380913632339443e-07, -6.211732125925696e-05, 2.8902665109901734e-06, -6.74382707204913e-05, 5.776774779011768e-05, -0.0004204383638729356, 0.0001433628458280771, -2.1718266650046842e-05, 0.00017990442942296593, -0.0002729619306757501, 4.7592380219035734e-05, 1.5057042901328438e-05, -4.222798081586633e-05, 0.0001672728886333744, -0.00012700307209623904, -7.211092875341464e-06, -3.173664001851612e-06, 8.903074515168278e-06, -1.595230710608946e-05, 4.993553743664193e-05, -5.250018909512686e-06, 1.2035753036066284e-05, -7.468362735538538e-06, 1.8086438933044863e-06, -6.019273374262305e-06, 5.384933822490437e-06, -1.3973941432050353e-05, -6.439969376508171e-06, -1.364341953555063e-06, -3.715938074182052e-07, -1.2267715828643426e-06, -1.4048839775760653e-06, 2.184601374281572e-06, -1.8794572268827631e-06, 3.91847858984977e-07, 5.651883302980467e-07, 1.265018522840799e-07, 8.356262512864476e-06, -8.590521618246876e-05, 0.00010823916701635832, 3.2633311779337154e-06, -4.585812548052769e-05, 5.666830867297643e-05, 4.84968194663627e-07, -9.688988027229555e-05, 0.00012446357216494152, -3.67059861701239e-05, -5.1201792788435755e-06, 5.623340270163831e-05, -0.00014205192280314564, 8.511478912665467e-05, 1.951215120784785e-06, 4.8751157081725965e-06, -2.23067712813333e-05, 6.635752810675763e-05, -7.821184014465316e-05, 2.7651914786377684e-05, -2.7520364536233477e-06, 3.5361079614573697e-06, 5.478661375586138e-06, -1.5938850438271697e-05, 2.6176390698739455e-05, -2.5700987337355626e-05, 1.0652262339860726e-05, -4.249005711912165e-06, -3.103344047224372e-06, 8.20212843430108e-06, -9.424088012920118e-07, 1.9656856741431066e-06, 5.27802088497483e-06, -2.0611382505031207e-06, 5.26274557990172e-06, -7.185166709327085e-07, -2.0082293012403257e-06, 2.2498377704614644e-06, 1.6130142054063163e-07, 3.3425332761308956e-06, -5.786566249935823e-06, 3.0345036591286645e-06, 2.033015888778343e-07, 1.9992566771430977e-06, 2.2267032848945166e-07]
    geometry_hash: "da946c2977462425"
    max_error: 0.0008265870942310467
    rms_error: 7.580737586902276e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "gem_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 5
    coefficients: [0.06396964235547768, -0.0002743452024965549, 0.0026113321407995687, 0.018632221841057242, 0.002762507310788817, 0.015617999152105785, -0.004580545395607942, -0.0013208130225618004, 0.0006050409932378308, -0.001177936238847429, -6.922666452491142e-05, -0.0008506775694426161, -0.006686282651022685, -3.1539439115439605e-05, 0.0008751475783534536, 0.001066077446342309, -2.321328737715591e-05, 8.34906632030697e-05, -0.000666139226449214, -0.0002950997186454291, -0.00015010763741098862, -0.0011817060476567536, 0.0003541674285791342, -0.00031917660307677164, 0.0007333420175686772, 0.000738071640704969, -0.00013763855785072418, -6.85182244729968e-05, -0.0026121863050989846, -3.9616230936630795e-05, 7.174403583293343e-06, -7.588555868077991e-06, 0.000262790058207934, 4.794432946546799e-05, 2.6599190460654986e-05, 9.212207431580353e-06, 0.0001007298001444401, 0.00032995829407378517, 5.829035818067028e-05, 0.0008257488446307262, -0.0002407255593566263, 9.533419888466575e-06, -0.0001659185379966038, -3.184640967405516e-05, 6.002929240201455e-06, 2.605999499092691e-06, -4.600150414672685e-05, 7.117831625235765e-05, 0.00025210524082126877, -1.606583156762816e-05, -9.067627240559195e-07, 6.005451655938055e-06, -2.91327802150115e-06, -4.618395592040996e-05, 8.585811587559298e-06, -7.970823710949889e-07]
    geometry_hash: "b328da3153570cd9"
    max_error: 0.0007778436082319581
    rms_error: 0.00013557772502162616
    switch_max_error: 0
    test_samples: 3008
  - muscle: "peri_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 5
    coefficients: [0.1352232940855651, 0.008229870310911403, 0.013401025811092149, 0.008772849562974664, 0.0008665390321099579, 0.005419530304813052, -0.022382779244842596, -0.001452865906107286, 0.003184791297487087, -0.0010542886712189775, -0.00046911025449096537, -0.004611847125004535, -0.0009335027672439187, -0.0001982484283152089, 0.003944594752646121, 0.00018370973858572743, -0.00014314129628842205, -0.00031205521655832926, -0.0021532479460336412, -0.0001393086183920512, 4.799417809812692e-05, -2.3217581156718013e-05, 0.00132918994171146, 0.0002656322054229662, -0.00015709815293146902, -0.0011025011527809158, -5.077564344369447e-05, -0.0005993714657525544, -0.0005869532971770274, 0.00039789200696488907, 1.455781967646246e-05, -1.6052960910200935e-05, 0.00023257247251168333, 1.182540614221838e-05, 2.74366827050449e-05, 1.7858536826283382e-06, 7.30802767023506e-05, -9.327174365892301e-05, 5.470546121536304e-05, -0.0008387151463664346, -5.252789352937746e-05, 3.605401752504766e-05, -2.9462925568006007e-05, 0.0011663347288446235, 0.00010186676991555753, 4.032108937685126e-06, 2.4612787066642418e-05, -1.1896642789363174e-05, -0.0002698883098389659, -1.855008554164341e-05, -1.872950633850943e-06, -6.207365185113211e-07, 1.2203257459643231e-05, 1.4792772936871281e-05, -4.386266472673673e-06, -4.731586669705655e-06]
    geometry_hash: "b8070a9f600d66a6"
    max_error: 0.0007365875400855149
    rms_error: 0.00013152673480799662
    switch_max_error: 0
    test_samples: 3008
  - muscle: "rect_fem_r"
    coordinates: ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 4
    coefficients: [0.42089913277216295, -0.04229004512845316, 0.009072890237607342, 0.0009025779096930184, -0.04387590064724556, -0.0018150364047790574, -0.00468774542150407, -0.0005640819178621832, -0.00022593103018299067, -0.00031444457076595624, -0.0001519617013261435, -3.058168345646322e-05, 0.0006684817992435277, 0.00041546510409335726, -0.005106226167832699, 0.0019798501389757515, -0.00044951358680551435, -1.2244945104101594e-05, 0.00044910583021207784, 0.005551377806347601, 0.002583327004032361, 6.904389162349794e-05, 0.0002025359162642199, -0.00019924958083957856, -1.7585712345970858e-05, -0.0001743901103129987, -0.00012609347196185718, 9.687026267294145e-06, -1.3692756340443011e-05, -6.047351570370748e-05, -2.174928238799283e-05, -2.3848071122645208e-05, 0.00025987410996788224, 8.355069884992148e-05, 0.0009100936121445187, 0.00011856413721179753, 0.00020028673188499327, 2.9007937861737458e-05, 3.093644604708645e-05, 0.0005352551046179687, 0.00024505962515039597, -1.8033589886068992e-05, -0.000210321619989499, -2.5066335735857586e-05, 8.004120701001858e-05, 4.177911741819751e-05, 3.119587055690544e-05, -1.4855637989171645e-05, 1.2036229986103907e-05, 0.001012212006083222, 2.9487236248783138e-05, 1.6112436584616906e-05, 8.064008928628725e-05, -6.121936907491753e-05, 2.3774562218468524e-05, -8.285258959412309e-06, -3.957100199386988e-06, 2.007333909840266e-06, -1.5118624226364114e-06, -4.3873068453159114e-05, 1.2563757051642729e-05, 2.968794807038189e-06, -6.106474225731088e-06, -7.804518701464605e-06, -4.3890377782887397e-07, -9.050530741442e-06, -1.2175481867077183e-05, 6.941774490493227e-05, -2.2482233893312547e-05, 0.0006605392804956124]
    geometry_hash: "2838f080baae494a"
    max_error: 0.0006576495751874356
    rms_error: 0.0001681592348931551
    switch_max_error: 0.00045278352903355135
    test_samples: 2113
  - muscle: "vas_int_r"
    coordinates: ["knee_angle_r"]
    center: [-0.9599310849999999]
    half_width: [1.1344640149999998]
    degree: 3
    coefficients: [0.2196311838296449, -0.04188745586689648, -0.0042643286696329875, 0.0005667813514952937]
    geometry_hash: "17591c7a001336f2"
    max_error: 0.0004863277543875888
    rms_error: 0.0002564903872160594
    switch_max_error: 0.00041283545712628156
    test_samples: 2099
  - muscle: "med_gas_r"
    coordinates: ["knee_angle_r", "ankle_angle_r", "subtalar_angle_r"]
    center: [-0.9599310849999999, 0, 0]
    half_width: [1.1344640149999998, 1.57079633, 1.57079633]
    degree: 5
    coefficients: [0.4326454124359431, 0.019327929489442706, 0.04458771839541118, 0.0018789232906633608, 0.0009379552163606528, 0.00010053478654091214, 1.1053847124219212e-05, -0.00889919817356475, -0.004823978946574496, 0.005372964816608903, -0.001176800934156012, -0.00010702093188187709, -4.498004257411858e-06, 9.189003160421053e-05, -3.299608049330322e-05, 1.1584046027430588e-06, -0.004956927798863011, 0.004554810505260339, -0.008122029802787324, -0.00025777808014270374, -0.0007723278926348282, -4.3000112145815544e-05, -4.9232228906311134e-05, -9.735370938047658e-05, 5.801766383254892e-05, -1.5501564782904387e-05, -2.7318454944985803e-05, -1.4861273470916296e-05, 5.051823972892031e-05, -1.0741938773050614e-06, 0.0006505986771814009, 0.00029105472838412516, -0.0042130773059337635, 0.0006535567164079421, -0.0003402867673895096, -0.0004748571106452408, -5.096491274491725e-05, -2.9006476119066004e-05, -6.535893172096765e-05, 4.330704148502568e-05, -1.9022982244331954e-05, 1.9786348999163116e-05, 1.3091041908454689e-05, -5.9547836228972905e-05, 4.133199945518042e-06, -9.553114666964573e-06, 1.541752853818953e-05, -3.148146153464406e-05, -9.588568452217386e-06, 1.2878600026696574e-06, 9.320957468836923e-05, -0.00022595233380905328, 0.001146703098932964, -0.000599842642036034, 0.0004890742660551292, 1.3023250645694884e-05]
    geometry_hash: "c8e58533bd934768"
    max_error: 0.0007801154460838067
    rms_error: 0.00025117993393428253
    switch_max_error: 0.005840510044578084
    test_samples: 1658
  - muscle: "soleus_r"
    coordinates: ["ankle_angle_r", "subtalar_angle_r"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 5
    coefficients: [0.2899422468491951, 0.04374690564831721, -0.0001403820014282899, -0.010285794876170361, -0.004198632032184469, 0.005284407409810595, -0.00454127215089034, 0.004636758624722833, -0.008900670286721432, -5.217192602485669e-06, 0.0007482517206145145, 7.755303486545169e-05, -0.003739945976232774, 0.0005743379068727975, -0.0003626383476656755, 4.312715141277282e-05, -0.00018714510680476073, 0.0012382109542760846, -0.0006400106424215653, 0.0005602022322150009, 4.8558189513552016e-06]
    geometry_hash: "5ef4079ab99910dc"
    max_error: 0.000451540321683902
    rms_error: 0.0001294672487138407
    switch_max_error: 0
    test_samples: 3004
  - muscle: "tib_post_r"
    coordinates: ["ankle_angle_r", "subtalar_angle_r"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 8
    coefficients: [0.3496788886208673, 0.009338543575982097, -0.010193628522380165, -0.0006193545479546602, 0.0005314843790691976, 0.007037326552027803, -0.0011495842312347522, 0.00805329702725701, -0.004705391489333524, 0.0022926833380565387, -4.608854196438558e-05, -0.000898840548853962, 0.0013586642752462538, -0.0007274051803204972, -0.0005493411992265491, 9.123862469292289e-05, -0.0003918726048247122, 0.0003311653336663601, -0.0016151099458149808, 0.0007940308237251722, -0.00035896831089777566, -6.410377587191864e-06, 0.00017177245177446486, -0.00028710388810537904, 0.0006233718262843998, -0.0007455769063034381, 0.0003021655253960433, 1.3543064221055066e-05, -1.5982894843557747e-05, -6.862682957926549e-06, 5.570882670790452e-05, -9.347224231201803e-05, 0.00019253221609284783, 0.00010022447513296063, -0.0001284670988332316, 6.464532995477675e-05, 4.695452972861973e-07, -1.5913351087340025e-05, 1.2746823040899373e-05, -6.887019651625861e-05, 0.00011101693905431283, -0.0001825705773148611, 0.0002502816101862818, -9.913220309179917e-05, 4.402131840367328e-06]
    geometry_hash: "a01a47c44267ad61"
    max_error: 0.0005211449636527976
    rms_error: 0.00015631964091853515
    switch_max_error: 0
    test_samples: 3004
  - muscle: "tib_ant_r"
    coordinates: ["ankle_angle_r", "subtalar_angle_r"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 9
    coefficients: [0.30674546551076215, -0.023475946515357664, -0.01856711721173484, 0.007594434655625692, 0.00793869177544783, 0.0015587857046423642, 0.00403790807855727, -0.002547251032536568, 0.02113515191082005, 0.002286924133370849, 0.00018410554934684064, -0.0016138652893624874, 0.004054949965483879, 0.0018809432012306612, -0.0008716251717709509, -0.0001317803057857341, 0.00013321459579797342, -0.0033095290846049293, 0.0007835110854903064, -0.001892299030598303, -0.00043870384816635614, -7.93262627610457e-05, 0.00023460944775075465, -0.001485111453253716, -0.00024038053516956193, -0.0007996141160470391, -0.0007542657842122985, 0.00014682524576554876, -4.108190010274167e-05, 4.308842772359648e-05, -0.00016005023702511052, -0.0001271293645504377, 5.224073888242733e-05, -0.00034123909246256394, 0.00023988401574913504, 0.00015452649683991675, -2.703664720340785e-05, -2.2663605458898623e-05, 0.00015744509690623193, -5.530704663299484e-05, 0.0004249448715166041, 1.5391859510317268e-05, 0.00013903406040241022, 0.00024432334644379776, -9.35410853567246e-06, -9.354720539712416e-06, -9.763013839429898e-06, 0.0001017171822662639, -3.102144296175197e-05, 0.0002596026881945691, 0.00015830941014052392, 1.7534936602846378e-05, 0.00013048058457585402, -2.0068159878573666e-05, -5.485976602512238e-05]
    geometry_hash: "31562ce2b99cd403"
    max_error: 0.0005455313546664509
    rms_error: 0.0001197212936405662
    switch_max_error: 0
    test_samples: 3004
  - muscle: "glut_med1_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.11725676856096763, 0.007864187107304672, 0.015625843714920873, -0.02459134979036596, -0.003231628581109763, -0.020026827239517375, -0.018571657489931625, 0.0006309376657089454, 0.005789022483240553, 3.4023727298925426e-05, -0.00027519270071355907, -0.004409574334523822, 0.006703617568326128, 0.0015001010130382478, -0.007588331080567974, -0.004524591596739866, -0.0002973164756459337, 0.0002593152953763921, -0.002167039878320833, 0.0005627473663572211, 2.1536573923687958e-05, 0.0008405754591921981, 0.0002835440974683728, -1.4593957053269608e-05, -0.004365403579380232, 0.0009483920186714521, 0.0003783412330985802, 0.0008529070915081307, 0.0034992177176782387, 2.1046436493274425e-05, 2.2990197114488626e-05, -8.791638800848778e-05, -6.34030653042687e-05, -0.0003520029574204822, 1.0783546668278795e-05, 1.1060371764987187e-05, 9.4924511477664e-05, -0.0001265503371643316, -0.00030502535722996555, 0.0006397647945349861, 0.00031112791157157855, 0.00016700759093290127, 0.0001466421440161249, -0.0007486062133160744, -0.0002290542217315158, -5.447176582754257e-05, 0.00012859874556765718, -0.00014533759376869092, 0.0004873664603812545, 0.00010460831871497127, -2.6263898575223486e-06, 1.51362870235128e-05, 4.6673185443057874e-05, 7.084356358814348e-05, 3.727214950163484e-05, -6.983634063453706e-06, 3.5547338803379624e-06, -1.6121146431001395e-05, 2.3367148152706057e-05, -7.740376139497537e-06, 0.0002223843968885738, -9.099581988828654e-05, 2.8409024553340435e-05, -0.00038140864957932584, -0.000142662155206409, 0.0001549374132149006, -2.1630998265065758e-06, 0.0001439662178235426, 0.00024575978613971275, 0.0001117576113043588, -8.698704339629368e-05, -1.3144910160923324e-07, -2.82723057688899e-05, -5.266219611674849e-05, -0.00013155483441077171, -8.633249441276999e-05, 2.3068723511201275e-05, -1.1360550054278469e-06, 1.0368907298673416e-07, -8.470591250102361e-06, -3.025944596987865e-06, -3.4436423600862786e-06, 1.4824696180821585e-05, 2.5067045090671738e-06]
    geometry_hash: "6d586a46a713510a"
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
    geometry_hash: "4bd353be185f7e22"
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
    geometry_hash: "dd77061a7082ab16"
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
    geometry_hash: "13f75d9b4a0f2231"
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
    geometry_hash: "6e21da9e04e8c0c6"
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
    geometry_hash: "41f6872f162c8f4a"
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
    geometry_hash: "7e003f5249a5e882"
    max_error: 0.0004970438788119425
    rms_error: 0.00012929187677582975
    switch_max_error: 0
    test_samples: 3008
  - muscle: "tfl_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 5
    coefficients: [0.5044806499551258, -0.047039348146957406, 0.02657169647886931, -0.013881868743730996, -0.00816979490169917, -0.0077457964647592885, -0.01387496812873844, -0.021542921603050297, -5.571643684977071e-07, -0.0011009015323320158, -0.0002349179645217492, 8.092124936771455e-06, 0.003728956217576599, 3.6028367624304755e-06, -0.00207578937880209, 0.001024925300729799, -0.004659724678595322, 0.0014938995992373346, -3.891772729907427e-06, 0.006281268678944667, 0.009206027614804872, 8.905054508270422e-06, 0.0007676335135213219, 2.5150645656734665e-06, 9.705457729430596e-06, -0.00038795107467652244, -0.00021713874968756574, -1.0895121611679584e-05, -0.001123834935097388, -8.530942393659773e-06, 4.417486467666023e-07, 0.0006148605353061348, 5.343339074166356e-06, 5.399416929985928e-06, 1.14388359658788e-06, 0.00016748757117242746, -0.000176014678084534, 0.0006685318898042017, 3.681531394719031e-06, 0.0021978334596425408, 0.0009839163162794567, -5.603575746830323e-06, -0.0007606092993568247, -5.415523698473071e-06, 2.0380245004191332e-06, -0.0002284715753925247, 7.728520560559001e-05, -1.80265049331646e-05, 0.0032951878741760577, -1.899257102608953e-05, -7.77621626913892e-06, 0.0009666894195770069, 7.621892018056348e-07, 6.0599897805546145e-06, 7.752724987040156e-07, -1.1506672941797956e-05, -0.00011386073284197041, 1.173433381385605e-05, -0.00023981625586814108, 2.438733454608447e-06, -5.305063420199527e-06, 4.7896713827466534e-05, 9.853515946565447e-06, -7.130627434073267e-07, -2.1936543677351737e-07, -9.693244073159761e-06, 3.603145890843363e-06, -6.636790454182929e-06, 3.0442578758238867e-07, 3.306146868268125e-05, 2.256999548385776e-05, -4.0014922659156305e-05, 0.0001144810223884285, -1.0792209615837298e-05, 0.00022041926402475631, -0.00032716470766756486, -2.302540793543295e-06, -3.86607573052668e-05, 2.904833102168307e-06, -8.410592673168395e-06, -4.279424165077306e-05, 0.0008625019706461506, -1.6799666504387583e-05, 0.0016222400859680379, -1.831090748278694e-05, -5.401236964169305e-07, -4.106817792421863e-05, -1.1661448084915073e-05, 3.930807026186966e-06, 8.599295103813887e-06, -6.70135983787812e-05, -0.00030239668319896417, 2.6758811966401305e-05, -0.000442386040311539, 1.809110416838096e-05, -1.2328725788362051e-05, -0.00022073230574661912, -8.236574949130884e-06, -5.074650353037046e-06, -4.02305824906807e-06, 8.292689352571597e-05, -1.1172102047077432e-05, 5.43457733424094e-06, 3.031093937126983e-06, 3.869786302525843e-06, 9.625455818647863e-06, 1.9737152546960526e-06, 2.4711427642079907e-06, -3.493227694851581e-05, -7.824293337669723e-07, -3.2625822123439663e-06, -7.10694420709135e-05, 1.72356841119181e-05, 5.603074322971282e-06, 4.104936978283865e-06, -1.8524508645772656e-06, 6.563522548937167e-06, 1.1473175691350547e-05, -1.439805684031434e-06, -7.349244634517001e-06, -1.040433950774466e-05, 1.0226015831233334e-05, -6.463519375642766e-06, -1.7764482878442924e-06, 7.046437161428861e-06, -5.889791291062577e-06]
    geometry_hash: "d8d84bfbfa086edd"
    max_error: 0.0008411554781563857
    rms_error: 0.00020275245132621934
    switch_max_error: 0
    test_samples: 3016
  - muscle: "pect_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 4
    coefficients: [0.09908951013092338, -0.014493271723717937, -0.024426035184969188, 0.0009229857511999914, 0.0031414021955573656, -0.007335076442685991, 0.004328068486445095, -0.0015392339382644111, -0.00029003201018651755, -0.001625383409500722, 0.0010102006650673132, 0.001660362572784942, 0.0011466401533069832, 0.00044462680556097307, 0.0001595589547050046, 5.094361886839521e-05, 0.0003307643008987941, -0.0004736495778561801, -0.00010982400314814393, -1.5950968889796662e-05, -2.4573223988290633e-05, 0.0006770446514722529, -0.00018352291916717107, -0.00030068719284242606, 0.0007967952951316133, 0.00014552276971924167, 0.0001235175175020059, -9.919000766796524e-06, 0.0002942346708358312, -7.833582346517586e-05, 3.847297274458064e-05, -5.704474334412726e-05, 0.00015574767805271158, 5.8167168879879094e-06, 1.5678574455307428e-05]
    geometry_hash: "2e82699701e51928"
    max_error: 0.00039985570776834845
    rms_error: 7.505809256428172e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "grac_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 5
    coefficients: [0.44288731090841554, 0.020863863176346677, -0.040134367867362436, 0.002456832102477501, 0.0370179407766837, 0.010526006855204367, 0.0036794155934906096, -0.0030148550993509804, 0.0009274940727743283, 0.0024234318288961984, -0.0008657544209082058, -5.0278957917699625e-06, 0.001010986762637624, -0.0010372220728497195, -0.0017450170876931158, -0.0013214033361007202, 0.0016784660296556178, 0.00039417142784614254, -0.0002152370046110469, -0.0031214477042121914, 0.0009523635106350785, 2.5913386892328617e-05, 0.0004987249723944213, 0.0002730670096253182, 0.0008246167565490742, 0.0009805564714659707, -0.0005942614161931491, 3.326857225124581e-05, -0.00010398328260549398, 0.00020725900104302342, -4.939699882000582e-05, -6.879645589810404e-05, -0.00012479436867344253, -0.0009120447951817103, -0.0022273992347697294, -0.00029258074507335904, -0.0002961121604355587, 0.00017911861503171943, -3.024385334178622e-05, -0.001252437577698216, 0.0005574877187917393, -6.934659642376165e-05, -0.00016730693114867112, 2.3251569805444854e-05, -0.00014644794231049162, -0.0002468359510747899, 0.00016191455540995006, -5.2952906341565025e-06, 0.00027260949883302766, -0.0002965120564090803, 8.825711120871942e-05, 8.529692743358221e-05, -0.00016536807465716103, 4.320691044175376e-05, -4.618382914843321e-05, 8.170774149622341e-06, -1.0747010240678372e-05, -8.411352961040818e-06, -0.00010338023467546521, 0.00017325054167602292, 4.5161636690748196e-06, 2.5234774895458143e-05, -1.373183599362689e-05, 0.00017420860229551546, 1.0034548419972828e-05, -1.1747644318607904e-05, 3.208372898763531e-05, -5.617215033929691e-05, 4.512243634834163e-05, 3.346153891041442e-05, 4.0696607463361214e-05, -5.714695021722792e-05, -2.5581304230019213e-05, 1.5353156227693136e-05, 0.000221331555389547, -6.3905881679132e-05, 9.798287803971849e-06, -2.7301043249104834e-05, -2.1188454786534608e-05, -5.045862714834125e-05, -0.00010418769061104091, 5.706249023478672e-05, 5.349899352623037e-06, 7.229063505106847e-05, -0.00015725211252767696, -1.5129971904074595e-05, -1.0590256621191972e-05, 4.9889039110456033e-05, 6.222458834912325e-05, 4.5565803958855304e-06, 2.3969288329009452e-05, -7.961538546717835e-06, 1.2764840628310088e-05, 2.7336988226470355e-05, -4.501871536787055e-05, -4.350371077077202e-06, -3.5373110205646924e-05, -2.3973284470608564e-05, -0.0002795733959140179, -2.45499197647273e-06, -4.477058478748368e-06, -3.824345723894901e-06, -0.00013656540468820775, 1.2278509796816215e-05, 5.027209396216526e-05, -9.935043669011043e-06, 6.773305748097396e-06, -4.848153096670739e-06, -4.447262511461708e-06, 3.468373422091145e-06, 2.650230737447532e-06, 1.9609915380105318e-05, 7.289257238047502e-06, 0.00013160674728245308, -4.114978060496288e-06, -7.971773400839328e-07, -5.909508060296259e-06, -9.139566528694943e-06, -6.470191348281431e-06, -5.83395526574773e-06, -1.940401963161217e-06, 2.340889985632172e-06, 3.156341575907728e-05, -2.4247078230686643e-06, -4.846656908834691e-05, -0.00021216287421413926]
    geometry_hash: "19b0283ac58fa36c"
    max_error: 0.0003502356475746371
    rms_error: 0.00012311546893344042
    switch_max_error: 0.0034087432352659652
    test_samples: 1747
  - muscle: "glut_max1_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.21154520055126355, 0.031054514841018722, 0.015038892804191961, 0.0010495416390238475, -0.003981291104174439, 0.000730795782839492, -0.02235036290830134, -0.001807176079679999, 0.012118694070752611, 0.001710836505132542, -0.000797754641777565, -0.004542224828808847, 0.0032279029358697957, 1.72057633496683e-05, 0.002839456292710085, -0.005188579338038384, -0.00017125782699421024, -0.0001571753459029172, -0.0025050546763940394, -0.00029331684600092487, 8.774745316850238e-05, 0.0003596870355855957, 0.00026163361610026374, 0.0007828573970340523, -0.0044374596958315525, -0.00021037509333206105, -2.762973650907357e-05, -0.00042990686329809694, 0.0016923282259905035, 0.0009460203863116978, 1.739246045706355e-05, -0.0001373768079290477, -5.797793966651191e-05, -0.00025314868380649485, -2.1552060549449602e-05, -8.404149436454902e-06, 1.515266720688201e-05, -9.440957636080553e-05, -9.339551432334389e-05, 4.353795689050389e-05, 0.0003866797880911408, -4.520239315093472e-06, 0.0004362627816382602, 0.000593378029652891, -0.0004895098830045138, 2.1791458834041335e-06, -1.1723847956770256e-05, -0.00021649511381804283, -0.00018306428975615037, 6.03597667656782e-05, -8.325376751456982e-07, 1.0915372527683605e-05, 3.270673781193826e-05, 4.9365327688002315e-05, 8.604149927759789e-05, 1.746701622159982e-05, 3.538027284997437e-06, -2.3505161729920268e-06, 1.952922058336668e-05, -1.8902838451889413e-05, 0.0001189484626814653, -7.31505135519033e-05, 6.0742551324406095e-06, 4.880002188423269e-05, -0.0004760518752549092, 9.71928075696892e-05, -2.3047728240344645e-06, -1.92240853904501e-05, 1.586000629921681e-05, 0.00036744385928560736, 2.7496780940091124e-05, -1.4530196076870384e-06, 3.927725552944184e-06, 1.5972334452477044e-05, -6.33589097898204e-06, -0.00013923082178741615, -3.0538534203050744e-05, 5.027781991085248e-08, -1.373529446394947e-06, -2.485244960123931e-06, 7.849876649831939e-06, -9.872752439563169e-06, -1.5343482168329052e-05, -2.2752917913920712e-06]
    geometry_hash: "28fecc8579c42f21"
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
    geometry_hash: "d61896898f37b749"
    max_error: 0.00041689020928634135
    rms_error: 8.229492428270519e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "glut_max3_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 6
    coefficients: [0.2744902346639465, 0.05627158090573222, -0.024072571314288662, 0.011820093947599811, -0.0032311036169033742, 0.021865146150591968, -0.007012395002381385, -0.001983284233582626, 0.002885967266884501, 0.0014830078712090395, -0.0017987198994938933, -0.004952722371894886, -1.86342515211113e-05, -0.004361550704252061, 0.0043200194646633, -0.000449011417445703, 0.0006280884923536034, -0.0009329266416688825, 0.0004418191567758241, -0.00042748068400333747, 0.0002558388210893775, 0.00037687924909246865, 0.00018874435566178292, 0.00010363488414439845, -2.028500345611856e-05, -0.0005569933903447297, -0.0008894415725634744, 0.0013030297675674586, -0.0014807733389397904, 0.0003225923479013397, 0.00013252247991143496, -0.0002872079750637609, 0.0003334930421118053, -0.00020291916145430324, 3.4289936065932322e-06, -4.1668307187938e-05, 2.9194517032226052e-05, -4.8053232849476526e-05, 0.00046815886858733805, -0.0004182741231596982, 9.792117043114322e-05, 0.00037350219313436386, -0.0005612389650561447, 0.0003869096763438196, -2.3329988140759084e-05, -0.00020253774954065337, 0.000436077396976101, -0.0004950455529049027, 7.346204710024173e-05, -2.4687898076002368e-05, 2.623944672835705e-05, -8.345278380023567e-05, 8.748436337268552e-05, -2.524222760359613e-05, 9.23073724953281e-06, 7.88873914997115e-06, 8.897518183108713e-06, -4.3830586540022625e-05, 1.4567157577571203e-05, -0.00015485216592207423, 8.411387787899531e-05, -1.0081162268951298e-05, -7.97163792946167e-05, 8.99730153018948e-05, -5.887199431548842e-06, -4.489291110061317e-06, 0.0001360966147082287, -0.00028873961954997414, 0.00026326102849260323, -9.904838609751747e-05, 2.1152787512303754e-05, -4.877189315639403e-05, 0.00014988241995209044, -0.00014869528316372542, 5.8811292186297994e-05, 2.4561886906664076e-06, -9.646714388915334e-06, 4.086018627596484e-06, -1.8797314056744335e-05, 1.9138302181473544e-05, -7.296329110586307e-06, -3.693019459748867e-06, 5.373120684744467e-06, -1.2784687244290785e-06]
    geometry_hash: "4c2e58727a9acabe"
    max_error: 0.0007837665341658973
    rms_error: 0.0001026253482803691
    switch_max_error: 0
    test_samples: 3008
  - muscle: "iliacus_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 12
    coefficients: [0.18915514082798765, -0.03754289949975792, -0.006962077840489681, -0.0027895106771671854, -0.000700044303386515, -0.007296452642275835, 1.3198939188446667e-05, 0.0033617220275527007, 2.9083509071041973e-05, 4.7191421891543344e-05, 0.0016021694229011337, -0.0004064905682997848, 0.00044451621717539366, 0.004069330633197965, 8.43743379711852e-05, -7.45430118545926e-05, 0.0007376351673810698, 0.00030560163691175914, 0.0003230455141904927, 7.694353909163296e-05, 0.000737256055494348, -0.000874194360081898, 0.00011096353970327557, 0.00011223509838938629, 8.911474237018833e-06, 5.067305869427864e-06, 0.0010508874555797821, 0.0003850704225694587, 0.0003865419042566149, 2.5642545635064154e-06, -6.0335357577884434e-05, 9.990675981948949e-05, 6.982366401854537e-05, 1.2153563133219545e-05, 7.035418795710824e-07, -0.0001743908974320573, -0.0006680731578329153, 0.00013254961812870876, 0.0005264546198385287, 6.821475384064748e-05, -4.032865022777511e-06, 0.0004541999176688093, 6.686438584852727e-05, 1.8411726066189553e-05, -1.2398310199240635e-05, -6.166449204146418e-05, 0.00015118419679084017, 0.00010375465813724165, 9.841716956608643e-06, 9.357674526990268e-07, -9.227318568820777e-05, -2.1953953428595115e-05, -1.7525756324556565e-05, -8.359881840482161e-06, -2.4355506341426953e-06, 4.321942443628512e-06, -0.0004070493307931921, 0.0003345339760880636, 6.301670295505321e-05, 0.00041115310962169143, 2.8620308876396872e-05, -1.0782038181888167e-05, 0.0002717669612035035, 4.769397359555209e-05, 5.761210702463222e-05, -6.340658670354117e-06, 1.709331401413081e-05, 7.912674281062925e-05, 3.760208175548486e-05, 2.6219290422479656e-07, -2.2007465927171197e-06, -0.0001580212571228652, -3.692697422694887e-05, -2.9573426533205002e-05, -4.393144613735049e-06, -6.633240062366526e-06, 1.6203335351874617e-06, -2.6084278467096044e-05, -2.9412784664875917e-05, -2.1212818784901838e-05, -2.2980710251706127e-06, -3.281707227791261e-06, -2.6623683848770067e-06, -2.6618206060957147e-07, 4.148365360717889e-05, 0.0005341856793789457, -2.8842104609266673e-05, -0.00020154817554092358, 1.5759147059646842e-05, 4.458627501661169e-06, 0.00017987943434530427, 5.4215917353839195e-05, 4.377816990376484e-05, -4.550631088762779e-06, 1.2878013263934465e-05, 3.688371519736788e-05, 1.555799442992515e-05, 2.1473396430900647e-06, 1.0407156321022096e-06, -9.938514517925845e-05, -1.4850947596100777e-05, -4.0116470899647035e-06, 8.680591189552387e-06, 6.417794495757665e-07, -1.3905387326466787e-06, -4.8242374994560126e-05, -5.1481393295097496e-05, -3.554451397554428e-05, -1.1901317260503057e-05, -3.33252905054667e-06, -2.3869872878098998e-06, 9.162444063417968e-07, 7.666296544935623e-06, -8.577494493084515e-06, -4.791169793377343e-06, -6.1290702302020115e-06, -2.101642320265072e-06, 7.201997526830946e-06, -9.292074475899875e-07, 2.468469495458849e-06, 0.00029531979658883694, -2.7315753394588708e-05, -2.8986928994891247e-05, -0.0003216609290132362, 1.7467401338820393e-05, 8.693735056618318e-06, 8.249094769542706e-06, -2.2941089720512882e-05, -1.5707960301133884e-05, 5.778744747099957e-07, 4.017891652895838e-06, 1.5934280074639066e-05, 1.8010120322747028e-05, -5.251970749757093e-07, -2.014612080275331e-06, -6.032878293092165e-05, -1.3072150522196769e-06, -2.019738271215811e-06, -4.070343508859148e-06, 2.258089262326176e-06, 3.1487190868392708e-06, -4.232125450869264e-05, -3.893676884082847e-05, -2.502194372638119e-05, -8.231176266014603e-06, -3.653724233104556e-06, -2.702011203103324e-06, 4.1407132827552134e-06, 1.4349766538112316e-05, -1.7898467679391234e-05, -5.5623797958637305e-06, -1.8492882207015627e-06, 9.315229622312423e-07, 1.4190943209374192e-06, -2.6214621785754234e-06, 4.466922770736775e-07, 1.0539233714490176e-05, 8.916629682642471e-06, -3.712903367752707e-06, -3.1855385446066466e-06, -4.692558909323273e-06, -5.967214780103899e-06, 2.4350646078634275e-06, -3.5876631325309246e-06, -1.99755328960886e-06, 6.17208098701184e-05, -0.0003292383765701145, 1.5940380565151847e-05, 2.494068756953788e-05, 1.2510132735948423e-05, -2.63674319895983e-06, -7.497240950081261e-05, -5.428184437758071e-05, -2.379634714473057e-05, 3.4445213565857887e-06, 1.462415321098981e-05, 7.658380479942295e-06, -1.1084302986821365e-05, -2.31762552069831e-06, -1.3073283049217418e-06, -3.558592219459474e-05, 2.938038735167868e-06, -3.0234822812528448e-06, -5.16370883999708e-06, 1.7944671173019075e-06, 4.491759186640908e-06, -3.0505014120092472e-05, -2.4909257230873884e-05, -1.0339715144537507e-05, 5.2866194120243116e-06, -5.411927264505343e-06, -3.679966425852137e-06, 1.5770576469885453e-07, 9.199342723056223e-06, -1.571307923371975e-05, -1.090434082608151e-05, -2.612205866830109e-06, 1.3501453526355519e-06, -4.841466950474452e-06, -7.094832647344336e-06, 1.0629436933150494e-07, 1.5970972361310893e-05, 1.4499415429623639e-05, 1.8467136186735588e-06, -8.30845575826166e-06, 3.7336776305351447e-06, 7.882344959449895e-08, 8.505196947258827e-06, -3.786770582336986e-06, -2.561353645997587e-06, 4.597909352184283e-06, 3.6072854761393433e-06, 1.240835805718367e-05, 4.509766823759914e-06, 9.024012486915828e-07, 8.43554620043385e-06, -8.155920259173732e-06, -4.441337066888619e-06, 1.7392301303044554e-06, -8.548438585787569e-07, -0.0001728124084287493, -6.879574631092711e-05, 2.1684972580596382e-05, 0.00020144195882516747, 4.6685793926136045e-06, -8.318753821179639e-06, -1.7431904335344443e-05, -6.330071960666515e-06, 3.08627719054869e-06, -1.088993217306161e-06, 1.2944653500065477e-05, -5.130690447743518e-06, -1.2969926125136862e-05, -3.666576137119428e-06, -1.4379380068220088e-07, -1.0739628167025434e-05, -1.2103622327461263e-05, 4.186470450904596e-06, 4.867162508352741e-06, -2.5050356700359533e-06, -3.427942310918523e-06, -1.6632125474999002e-05, -1.4402515448725623e-05, -1.8071416776523006e-05, -7.82708985969437e-06, -1.0534576293786994e-06, -2.786423401331195e-06, -5.138394985350545e-06, 6.7309314647104895e-06, -4.523214358708427e-06, -3.72449454862368e-06, -9.227866272232336e-06, 1.492681850554822e-06, 1.0172902315288317e-07, 8.54648898509055e-06, -4.5955668071606306e-06, 7.965306616588804e-06, 4.027183681694596e-06, 8.677454521766838e-06, 3.850534871271185e-06, -3.163223607690293e-06, 4.261099894302133e-06, -7.996061801135603e-07, 1.029639257222269e-06, -2.0322428610236308e-07, 3.389692531514279e-06, 6.5825389409130036e-06, 6.588879209950738e-06, 7.004575025878775e-06, 1.7941181984721945e-06, 7.953689663127357e-06, -3.5572623343167282e-06, 3.122879745365809e-06, 3.6836206625380544e-06, 3.5395380607422116e-07, 2.543209174797607e-07, 4.679562131693878e-06, -9.001700050345769e-06, -7.479517369179107e-06, 2.9836988942947e-07, -5.046284256037627e-06, 1.8089356305476716e-06, -3.010642199947114e-06, 1.0783466179516425e-06, 4.167097826513529e-06, -7.511989279549385e-07, -8.675036048151512e-05, 0.00019569677966003454, -3.193071730042769e-06, 3.9597704076340626e-05, -1.244812390596441e-06, -6.069156163194771e-07, 4.280373063751563e-05, 2.287126341630624e-05, 1.5399849269671186e-05, -1.5634837343863904e-06, -3.6655741502383535e-06, -7.481159975003467e-06, -2.443456601858562e-06, 6.147497740820703e-07, 4.274606835756926e-06, 8.904533163854522e-06, -7.270688304237891e-06, -2.9861248485524706e-07, 5.5337700360676555e-06, -2.773594344199637e-06, -9.077744189091193e-07, -1.5944831210378364e-05, 5.714452622111966e-06, -1.123887980369424e-05, -4.943095472471173e-06, 9.038634986004803e-07, 6.631719454220905e-06, 7.686433281171848e-07, 6.72665841628372e-06, -8.082176408855902e-06, 4.720442022291924e-06, -2.947368264815569e-06, 3.118674390566818e-06, 8.363963547125877e-06, 3.825745763985588e-06, 2.8826598497601548e-06, 1.1182930425486941e-05, 5.286809187608856e-06, 4.7549562470062075e-06, 7.313056194421807e-06, -1.1056569148708103e-06, -1.2501984745224244e-06, -4.745494623757521e-06, 7.637024982670519e-06, -1.3875009680753114e-06, 4.007857815306917e-06, 5.298069221414525e-06, -6.350802862422543e-06, -6.764110964361947e-06, 2.720710246266703e-06, -9.266835968482603e-06, 1.1851569086613658e-05, 2.591067324225088e-06, 6.871353185442663e-06, 2.646290219942614e-06, -7.0102907445619165e-06, -1.4449693860955092e-06, -3.241778613206414e-07, -8.062073749522943e-06, -8.287136161475709e-06, 3.707138001346618e-06, 2.57292188022634e-06, -7.1066153191152906e-06, 3.393396695410224e-06, 3.4782771589029593e-06, -5.240020989236104e-07, -1.7683618820616236e-06, -2.870583584791003e-06, 9.343641584092027e-06, 5.701462765739734e-06, 3.138030848472284e-06, 4.9792551224705e-06, -3.64846266049735e-06, 1.7332867632538462e-06, 2.4345334772850723e-06, -2.666206188371713e-06, 1.984148605656069e-06, -3.2134703295624473e-06, 8.274392946873945e-05, 0.00010226708458358443, -1.5667003988656066e-05, -0.00012003617563099196, 1.9359311730653912e-06, 7.342090401149331e-07, 1.6537005713677728e-05, 5.879319622823467e-06, 5.989661901007037e-07, -1.5215021843724572e-06, -1.0896434095448119e-05, 7.201256349626682e-06, 4.744795164948358e-07, -4.5886209654378096e-07, -2.86964530126528e-06, 5.929902549433255e-06, -1.4954112729824245e-06, -3.837104488034568e-06, -8.858428735668198e-06, 2.734673520385065e-06, 9.313040546610512e-06, -9.190358513935763e-06, 6.952904740978147e-06, 9.233633302286829e-06, -2.499020109178087e-06, 7.402512122154262e-06, 1.3077962439165403e-06, 5.495186929128483e-06, 2.4615244827686465e-06, -1.4186402994271989e-05, 4.936921828782497e-06, 1.1819592782158478e-05, -7.1815174936088875e-06, 1.1413165441870162e-07, -1.6873781450489184e-06, 2.077378177632782e-06, 1.0328918899731371e-05, 6.464665785447913e-06, -3.938780220895886e-06, -2.151496627924323e-06, 5.326755555368893e-06, -6.7614482041092555e-06, 9.212751479121897e-07, -3.0740232799504984e-06, 1.820726433633635e-06, 6.468927466464813e-06, 3.032117951879759e-06, 9.235210949052682e-07, -1.585132426857249e-05, 4.856137546405146e-07, -2.434073360593367e-06, 1.9884425485771027e-06, -4.327485491637761e-06, 1.2520833559420065e-05, 6.526009399231638e-06, -7.487133197569657e-06, 2.973021824936363e-06, 1.6088474955597013e-05, 7.688894424464726e-06, -1.0219686812557668e-05, 3.180202756889914e-06, -3.6011389765947616e-06, 5.254529349043619e-06, -2.0398056321511674e-05, 1.2867560762857805e-07, 2.8924906312796944e-06, -3.071408726340021e-06, -7.85616021341123e-06, -7.045408466955339e-06, 8.722769754652435e-06, 1.0689545819112338e-06, 7.777609031767145e-07, 4.727274478593056e-06, -1.19559279972548e-07, 6.546029965057691e-07, -5.576603325482434e-06, 9.044161985887891e-07, -2.7375696151326465e-06, 2.1279858647446646e-07, 1.107920051987353e-06, -9.325949381838017e-06, -9.40025634108981e-06, -4.000511544565324e-06, 4.028611895482254e-06, 3.6924707524208826e-06, -5.43837930565996e-06, 4.2558301325383526e-06, 9.38668400809975e-06, 1.8262235540107866e-06, 3.5852955175088287e-06, -1.972801668651986e-06]
    geometry_hash: "f9319cd634bf33f8"
    max_error: 0.0005496967281232445
    rms_error: 9.880457111978108e-05
    switch_max_error: 0.010222073568505963
    test_samples: 2055
  - muscle: "psoas_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 10
    coefficients: [0.24383826987737864, -0.03624236364920499, -0.008616581324785605, -0.00202481781462505, -0.0005467286536728833, -0.010008576370599478, -8.078868296157885e-05, 0.003081294529957847, 4.258893392292168e-05, 6.012552135940175e-05, 0.0014467352596317991, -0.0015304149126610057, 0.0003243622385255061, 0.0035820866992415648, 5.1916629953695195e-05, -9.105407279851125e-05, 0.0009384496239166382, 0.00025790714313914304, 0.00023772613372618787, 5.509664943767996e-05, 0.0006164948333734408, -0.0004248530324557639, 0.00010125177654368447, -0.0001705309243079085, -5.243909224607657e-05, -1.4518541273431721e-05, 0.0013918727245215913, 0.000329289054598277, 0.00028799603250210534, 1.4889776721142054e-06, 7.864173390958589e-05, 0.00011197023066683198, 7.26742825921066e-05, 4.902766754871635e-06, -7.920952697580679e-07, -0.00011956061507666949, -0.0002226280697636385, 9.726942305926891e-05, 0.00041102091376454944, 8.468819087439337e-05, 6.3071742974537e-06, 0.0006385963542175331, 6.93424086162508e-05, 1.5492599582046644e-05, -9.28945505370857e-06, 0.00019092229034409878, 0.00018474348575217429, 0.00010691037446339512, 1.147629425259155e-05, 9.882304329507422e-07, -7.809446786424556e-05, 8.708230246813693e-06, -4.861070723489401e-06, -8.823696507770643e-06, -1.2464641833102616e-06, 2.0818721254097064e-06, -0.0003131333355576437, 0.0001384687979690723, 3.949981452404637e-05, 0.0004060466082766075, 6.847935002926417e-05, -2.071529534682577e-07, 0.0003210842240490206, 5.4952007046062686e-05, 3.848236600363788e-05, -5.620250237474092e-06, 0.00020308714663577087, 0.00011179950890132217, 5.376562555845758e-05, 3.3308072433403133e-06, 4.114759869559034e-06, -0.0001245978904024237, 2.200303560270454e-05, -2.066732323681875e-06, -7.440354691705393e-06, -4.87694837469708e-06, 1.836235312151782e-06, -5.928057598772065e-05, -2.9221309076906647e-05, -1.6386087279222985e-05, -1.1161941219452644e-06, -1.467509608659823e-06, 3.2973514198446863e-06, -1.231435901252278e-06, 3.688326208229474e-05, 0.00021352970501918597, -1.588465394516728e-05, -0.0001932599820663089, 5.322671770954144e-07, 3.957017208338568e-06, 0.000188600513715049, 4.956306343966351e-05, 2.8153697559624514e-05, -2.8460572520721995e-06, 0.0001209548720183956, 5.277261528342974e-05, 2.1971363866865407e-05, -2.7953650480570674e-06, 2.0535768518548e-06, -7.374644588412935e-05, 2.5299967994117255e-05, -4.04967168621154e-06, -3.898255091532476e-06, -7.453042272085794e-06, -5.467427138484652e-06, -0.00011104573398042122, -5.241424736642303e-05, -3.1117461190696364e-05, -5.729734458761887e-06, -5.7388895852555075e-06, 4.771320819595059e-06, 2.2060582912050734e-06, -1.4013423689700956e-05, -1.91079930721874e-05, -7.332336172841271e-06, -5.376939124860142e-06, 4.293945316703466e-06, 3.75751818750029e-06, 2.9197146007668365e-06, -3.367297792187129e-07, 0.0002341249611644298, 8.239834056629062e-06, -1.5628816060300122e-05, -0.00032233665603336505, -4.3032051115085215e-06, 4.554391756367023e-06, 2.6668405456420347e-05, -5.963066893112579e-06, -1.3992440261966509e-05, 4.048175805541843e-06, 5.217649791690659e-05, 2.4634980802433904e-05, 1.38326513538314e-05, -4.179820858609303e-06, 2.5916246104915874e-06, -3.591863780185568e-05, 2.4710597945909348e-05, 3.7881411131231054e-06, -3.0400514307052664e-06, -4.505859431314236e-06, 6.472519957395698e-06, -9.062167127526569e-05, -3.393700802168274e-05, -2.0280548521316434e-05, -6.594482133743012e-07, -5.6152541682894845e-06, -9.90510846859005e-07, 6.075678647227889e-06, -3.440038635568751e-05, -4.868084142543707e-05, -2.39179473122089e-05, -3.7591828339406346e-06, -1.6388480904860096e-06, -1.1150033134834262e-05, -1.3288254856905484e-06, 5.012533232999707e-06, 1.0138031920110545e-05, -9.552590623557785e-07, -5.43369681482556e-06, -2.138558380441164e-06, 2.4724528902800435e-06, -1.5065635618745723e-06, 6.767121264027119e-07, 1.3451128526253243e-06, -3.9174605008661755e-06, 4.840377261144882e-05, -0.00011421071404668386, 1.821257148750313e-05, 2.4294327856610372e-05, 1.5054644343655971e-05, -1.5109100689295125e-07, -5.9383147599648924e-05, -4.111117303770247e-05, -2.2086887418845126e-05, 1.0964576208005334e-06, 3.5524292950793886e-05, 5.660788903353145e-06, 4.503091911665134e-06, -4.759113612433369e-06, -2.414850474249739e-06, -2.0339552795806647e-05, 5.084433758134444e-06, -5.645626219700531e-06, -4.99735999311273e-06, 2.2409780224248187e-06, 2.9745334413528372e-06, -6.294728256163157e-05, -2.0550252666318655e-05, -9.219341441603967e-06, -2.9039729311421243e-06, 1.8733722101579235e-06, 7.785535104277324e-07, -7.966110557326433e-07, -3.427728541956822e-05, -3.733390159647191e-05, -2.0410615202454435e-05, 4.38683858635133e-06, -1.2273742389806447e-05, -2.2450130339832027e-05, -1.497958299037757e-06, -3.570683951818208e-06, 1.5061410825959545e-05, -8.916820908946336e-06, -8.836462308814611e-06, 5.2385175421493194e-06, 4.279050549822458e-06, -1.8128708354274372e-06, -1.4437832316307256e-06, -5.588845567768794e-06, -2.2247635629811047e-06, 1.047716621090561e-05, 5.421808313576823e-06, 1.0406774934532583e-05, 2.0835696353129964e-06, 2.313817509414484e-06, 1.0262338187237723e-05, -9.586448937530422e-06, -3.5622536304314357e-06, -1.7034419364960794e-06, -3.562540935924456e-08, -0.00013587579581052082, -2.7980769802995813e-05, 1.8010668827176438e-05, 0.00021173625302287044, 1.349263149933976e-05, -4.682290549076269e-06, -2.15507903467146e-05, -5.150897201741865e-06, 1.373650479208533e-06, -2.799671749547219e-06, 2.6142231407619956e-05, -6.603380799214672e-06, -6.857267572904764e-06, -4.189659651952123e-06, -3.5790915906618114e-06, -3.414514277574942e-06, 8.997759427470895e-07, -3.6032652312240504e-06, 4.154687680077076e-06, -2.4083441922362588e-06, -1.3949740696674533e-06, -3.413421346925093e-05, -1.050553390042223e-05, -3.169012901901919e-06, -1.642208821953135e-06, -8.630507861666092e-08, 9.345731929581108e-06, -2.198839880560956e-06, -2.3906348356770047e-05, -1.9841196138143438e-05, -1.869686237235376e-05, -9.420690383446095e-06, 1.3367328868614619e-06, -6.979239629718646e-06, 2.173129351625214e-07, -3.2634653929066883e-07, 4.582214016462176e-06, -1.4407000190340264e-05, 4.95932914250015e-06, 7.453048574313218e-06, 1.0729057818718212e-06, 3.7705218849999405e-06, -3.0388053591263744e-06, 3.4712819583180788e-06, 6.232960976092776e-06, 1.7797336311184565e-05, 8.22419277292036e-06, 1.0076877839339646e-05, 1.998877563661719e-06, 1.3241356721992736e-06, 4.397732461421569e-06, -3.883903580134969e-06, -5.460547871128086e-07, 1.8386121483270656e-06, -1.158082773795783e-06, 4.892691377442065e-06, 1.3592845695744961e-05, -9.065647890031274e-08, -4.021341559001411e-06, 8.07457851952265e-06, 1.290373558708442e-06, 2.0579128221772314e-06, -2.5101670901269566e-06, 3.612008004872191e-06, -2.427774021565935e-06, -2.2712790137213843e-06]
    geometry_hash: "2d0fd86339484938"
    max_error: 0.00045849614807863537
    rms_error: 0.00010782962939611385
    switch_max_error: 0.006803695638131935
    test_samples: 2055
  - muscle: "quad_fem_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 8
    coefficients: [0.0837011062382174, 0.011257394392260015, -0.01346040285808115, 0.02481910220524714, 0.008527536149978882, 0.016465270051376425, 0.000545030952308145, -0.0017438634958907046, 0.0013957054430502986, -0.0007170424516267054, -0.0014678885238714235, 0.002458490447854383, -0.008548055859673448, -0.0010718635315617932, 0.008224732727770905, 0.001553636965951326, 0.00018283793505764127, -0.0011887415760082143, 0.00010349930671298204, -0.0005132571433289771, -0.0004997450886720953, -0.001917713043021905, 0.0009697289130729472, -9.836464351838388e-05, -0.0020138513847502548, 0.000362303592769701, -0.00024267281280758132, 0.0014296471300388354, -0.002977291662993845, -0.00020157556977394098, 2.491090709494762e-05, -0.00013968563576557106, 0.0005467375516496965, -4.953314287700294e-05, 5.500656663816772e-05, 0.00024232443027593948, -0.00017216885555548835, 0.000814075314216689, -5.7428503795135695e-05, 0.000559217917625621, -0.000279153551642062, 9.72352409761357e-06, -0.0006086954103348577, 0.0002602342744885047, 0.00013547397462911355, -1.9443688788894885e-05, 0.0001499965435902538, -0.0005407976351979519, 0.00011199677871485287, 6.908235180755084e-06, 2.003494993632682e-06, -1.64830045971661e-05, 7.101571826777554e-05, -4.8915961981977504e-05, 3.068915662239872e-05, -6.464379608273783e-06, 2.8882284822138516e-05, 0.0003059183225220731, -0.0003530071456164425, -3.4605042991434757e-06, 0.0004902283497283435, -0.0002818321452562124, 4.243802409084922e-05, -5.235129553400803e-05, 0.0003024543435266241, 5.987630413045248e-05, -3.551575059555558e-06, -6.108794751447592e-05, 8.277782905174855e-05, -3.277666268344379e-05, -4.970020826073924e-05, -4.8408512549772584e-06, 2.215129917011632e-05, -7.777764334956378e-05, 8.016946836078689e-05, 2.340389232537938e-05, 3.033084103006627e-06, 6.660668737420049e-07, -2.7411238711258308e-06, 7.548155844209215e-06, -9.468137201422922e-06, 2.9104855322613596e-06, -8.69356199583643e-06, -2.380913632339443e-07, -6.211732125925696e-05, 2.8902665109901734e-06, -6.74382707204913e-05, 5.776774779011768e-05, -0.0004204383638729356, 0.0001433628458280771, -2.1718266650046842e-05, 0.00017990442942296593, -0.0002729619306757501, 4.7592380219035734e-05, 1.5057042901328438e-05, -4.222798081586633e-05, 0.0001672728886333744, -0.00012700307209623904, -7.211092875341464e-06, -3.173664001851612e-06, 8.903074515168278e-06, -1.595230710608946e-05, 4.993553743664193e-05, -5.250018909512686e-06, 1.2035753036066284e-05, -7.468362735538538e-06, 1.8086438933044863e-06, -6.019273374262305e-06, 5.384933822490437e-06, -1.3973941432050353e-05, -6.439969376508171e-06, -1.364341953555063e-06, -3.715938074182052e-07, -1.2267715828643426e-06, -1.4048839775760653e-06, 2.184601374281572e-06, -1.8794572268827631e-06, 3.91847858984977e-07, 5.651883302980467e-07, 1.265018522840799e-07, 8.356262512864476e-06, -8.590521618246876e-05, 0.00010823916701635832, 3.2633311779337154e-06, -4.585812548052769e-05, 5.666830867297643e-05, 4.84968194663627e-07, -9.688988027229555e-05, 0.00012446357216494152, -3.67059861701239e-05, -5.1201792788435755e-06, 5.623340270163831e-05, -0.00014205192280314564, 8.511478912665467e-05, 1.951215120784785e-06, 4.8751157081725965e-06, -2.23067712813333e-05, 6.635752810675763e-05, -7.821184014465316e-05, 2.7651914786377684e-05, -2.7520364536233477e-06, 3.5361079614573697e-06, 5.478661375586138e-06, -1.5938850438271697e-05, 2.6176390698739455e-05, -2.5700987337355626e-05, 1.0652262339860726e-05, -4.249005711912165e-06, -3.103344047224372e-06, 8.20212843430108e-06, -9.424088012920118e-07, 1.9656856741431066e-06, 5.27802088497483e-06, -2.0611382505031207e-06, 5.26274557990172e-06, -7.185166709327085e-07, -2.0082293012403257e-06, 2.2498377704614644e-06, 1.6130142054063163e-07, 3.3425332761308956e-06, -5.786566249935823e-06, 3.0345036591286645e-06, 2.033015888778343e-07, 1.9992566771430977e-06, 2.2267032848945166e-07]
    geometry_hash: "f7d170f71c2058cc"
    max_error: 0.0008265870942310467
    rms_error: 7.580737586902276e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "gem_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 5
    coefficients: [0.06396964235547768, -0.0002743452024965549, 0.0026113321407995687, 0.018632221841057242, 0.002762507310788817, 0.015617999152105785, -0.004580545395607942, -0.0013208130225618004, 0.0006050409932378308, -0.001177936238847429, -6.922666452491142e-05, -0.0008506775694426161, -0.006686282651022685, -3.1539439115439605e-05, 0.0008751475783534536, 0.001066077446342309, -2.321328737715591e-05, 8.34906632030697e-05, -0.000666139226449214, -0.0002950997186454291, -0.00015010763741098862, -0.0011817060476567536, 0.0003541674285791342, -0.00031917660307677164, 0.0007333420175686772, 0.000738071640704969, -0.00013763855785072418, -6.85182244729968e-05, -0.0026121863050989846, -3.9616230936630795e-05, 7.174403583293343e-06, -7.588555868077991e-06, 0.000262790058207934, 4.794432946546799e-05, 2.6599190460654986e-05, 9.212207431580353e-06, 0.0001007298001444401, 0.00032995829407378517, 5.829035818067028e-05, 0.0008257488446307262, -0.0002407255593566263, 9.533419888466575e-06, -0.0001659185379966038, -3.184640967405516e-05, 6.002929240201455e-06, 2.605999499092691e-06, -4.600150414672685e-05, 7.117831625235765e-05, 0.00025210524082126877, -1.606583156762816e-05, -9.067627240559195e-07, 6.005451655938055e-06, -2.91327802150115e-06, -4.618395592040996e-05, 8.585811587559298e-06, -7.970823710949889e-07]
    geometry_hash: "183f289414bcbe26"
    max_error: 0.0007778436082319581
    rms_error: 0.00013557772502162616
    switch_max_error: 0
    test_samples: 3008
  - muscle: "peri_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483]
    degree: 5
    coefficients: [0.1352232940855651, 0.008229870310911403, 0.013401025811092149, 0.008772849562974664, 0.0008665390321099579, 0.005419530304813052, -0.022382779244842596, -0.001452865906107286, 0.003184791297487087, -0.0010542886712189775, -0.00046911025449096537, -0.004611847125004535, -0.0009335027672439187, -0.0001982484283152089, 0.003944594752646121, 0.00018370973858572743, -0.00014314129628842205, -0.00031205521655832926, -0.0021532479460336412, -0.0001393086183920512, 4.799417809812692e-05, -2.3217581156718013e-05, 0.00132918994171146, 0.0002656322054229662, -0.00015709815293146902, -0.0011025011527809158, -5.077564344369447e-05, -0.0005993714657525544, -0.0005869532971770274, 0.00039789200696488907, 1.455781967646246e-05, -1.6052960910200935e-05, 0.00023257247251168333, 1.182540614221838e-05, 2.74366827050449e-05, 1.7858536826283382e-06, 7.30802767023506e-05, -9.327174365892301e-05, 5.470546121536304e-05, -0.0008387151463664346, -5.252789352937746e-05, 3.605401752504766e-05, -2.9462925568006007e-05, 0.0011663347288446235, 0.00010186676991555753, 4.032108937685126e-06, 2.4612787066642418e-05, -1.1896642789363174e-05, -0.0002698883098389659, -1.855008554164341e-05, -1.872950633850943e-06, -6.207365185113211e-07, 1.2203257459643231e-05, 1.4792772936871281e-05, -4.386266472673673e-06, -4.731586669705655e-06]
    geometry_hash: "99f40ad719192ddc"
    max_error: 0.0007365875400855149
    rms_error: 0.00013152673480799662
    switch_max_error: 0
    test_samples: 3008
  - muscle: "rect_fem_l"
    coordinates: ["hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l"]
    center: [0.5235987755982989, -0.17453292519943298, 0, -0.9599310849999999]
    half_width: [1.0471975511965976, 0.6981317007977318, 0.7853981633974483, 1.1344640149999998]
    degree: 4
    coefficients: [0.42089913277216295, -0.04229004512845316, 0.009072890237607342, 0.0009025779096930184, -0.04387590064724556, -0.0018150364047790574, -0.00468774542150407, -0.0005640819178621832, -0.00022593103018299067, -0.00031444457076595624, -0.0001519617013261435, -3.058168345646322e-05, 0.0006684817992435277, 0.00041546510409335726, -0.005106226167832699, 0.0019798501389757515, -0.00044951358680551435, -1.2244945104101594e-05, 0.00044910583021207784, 0.005551377806347601, 0.002583327004032361, 6.904389162349794e-05, 0.0002025359162642199, -0.00019924958083957856, -1.7585712345970858e-05, -0.0001743901103129987, -0.00012609347196185718, 9.687026267294145e-06, -1.3692756340443011e-05, -6.047351570370748e-05, -2.174928238799283e-05, -2.3848071122645208e-05, 0.00025987410996788224, 8.355069884992148e-05, 0.0009100936121445187, 0.00011856413721179753, 0.00020028673188499327, 2.9007937861737458e-05, 3.093644604708645e-05, 0.0005352551046179687, 0.00024505962515039597, -1.8033589886068992e-05, -0.000210321619989499, -2.5066335735857586e-05, 8.004120701001858e-05, 4.177911741819751e-05, 3.119587055690544e-05, -1.4855637989171645e-05, 1.2036229986103907e-05, 0.001012212006083222, 2.9487236248783138e-05, 1.6112436584616906e-05, 8.064008928628725e-05, -6.121936907491753e-05, 2.3774562218468524e-05, -8.285258959412309e-06, -3.957100199386988e-06, 2.007333909840266e-06, -1.5118624226364114e-06, -4.3873068453159114e-05, 1.2563757051642729e-05, 2.968794807038189e-06, -6.106474225731088e-06, -7.804518701464605e-06, -4.3890377782887397e-07, -9.050530741442e-06, -1.2175481867077183e-05, 6.941774490493227e-05, -2.2482233893312547e-05, 0.0006605392804956124]
    geometry_hash: "5c3a308c0c5a6de6"
    max_error: 0.0006576495751874356
    rms_error: 0.0001681592348931551
    switch_max_error: 0.00045278352903355135
    test_samples: 2113
  - muscle: "vas_int_l"
    coordinates: ["knee_angle_l"]
    center: [-0.9599310849999999]
    half_width: [1.1344640149999998]
    degree: 3
    coefficients: [0.2196311838296449, -0.04188745586689648, -0.0042643286696329875, 0.0005667813514952937]
    geometry_hash: "5b1e50230d781880"
    max_error: 0.0004863277543875888
    rms_error: 0.0002564903872160594
    switch_max_error: 0.00041283545712628156
    test_samples: 2099
  - muscle: "med_gas_l"
    coordinates: ["knee_angle_l", "ankle_angle_l", "subtalar_angle_l"]
    center: [-0.9599310849999999, 0, 0]
    half_width: [1.1344640149999998, 1.57079633, 1.57079633]
    degree: 5
    coefficients: [0.4326454124359431, 0.019327929489442706, 0.04458771839541118, 0.0018789232906633608, 0.0009379552163606528, 0.00010053478654091214, 1.1053847124219212e-05, -0.00889919817356475, -0.004823978946574496, 0.005372964816608903, -0.001176800934156012, -0.00010702093188187709, -4.498004257411858e-06, 9.189003160421053e-05, -3.299608049330322e-05, 1.1584046027430588e-06, -0.004956927798863011, 0.004554810505260339, -0.008122029802787324, -0.00025777808014270374, -0.0007723278926348282, -4.3000112145815544e-05, -4.9232228906311134e-05, -9.735370938047658e-05, 5.801766383254892e-05, -1.5501564782904387e-05, -2.7318454944985803e-05, -1.4861273470916296e-05, 5.051823972892031e-05, -1.0741938773050614e-06, 0.0006505986771814009, 0.00029105472838412516, -0.0042130773059337635, 0.0006535567164079421, -0.0003402867673895096, -0.0004748571106452408, -5.096491274491725e-05, -2.9006476119066004e-05, -6.535893172096765e-05, 4.330704148502568e-05, -1.9022982244331954e-05, 1.9786348999163116e-05, 1.3091041908454689e-05, -5.9547836228972905e-05, 4.133199945518042e-06, -9.553114666964573e-06, 1.541752853818953e-05, -3.148146153464406e-05, -9.588568452217386e-06, 1.2878600026696574e-06, 9.320957468836923e-05, -0.00022595233380905328, 0.001146703098932964, -0.000599842642036034, 0.0004890742660551292, 1.3023250645694884e-05]
    geometry_hash: "37121460ba86b0de"
    max_error: 0.0007801154460838067
    rms_error: 0.00025117993393428253
    switch_max_error: 0.005840510044578084
    test_samples: 1658
  - muscle: "soleus_l"
    coordinates: ["ankle_angle_l", "subtalar_angle_l"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 5
    coefficients: [0.2899422468491951, 0.04374690564831721, -0.0001403820014282899, -0.010285794876170361, -0.004198632032184469, 0.005284407409810595, -0.00454127215089034, 0.004636758624722833, -0.008900670286721432, -5.217192602485669e-06, 0.0007482517206145145, 7.755303486545169e-05, -0.003739945976232774, 0.0005743379068727975, -0.0003626383476656755, 4.312715141277282e-05, -0.00018714510680476073, 0.0012382109542760846, -0.0006400106424215653, 0.0005602022322150009, 4.8558189513552016e-06]
    geometry_hash: "451e365c18c631bf"
    max_error: 0.000451540321683902
    rms_error: 0.0001294672487138407
    switch_max_error: 0
    test_samples: 3004
  - muscle: "tib_post_l"
    coordinates: ["ankle_angle_l", "subtalar_angle_l"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 8
    coefficients: [0.3496788886208673, 0.009338543575982097, -0.010193628522380165, -0.0006193545479546602, 0.0005314843790691976, 0.007037326552027803, -0.0011495842312347522, 0.00805329702725701, -0.004705391489333524, 0.0022926833380565387, -4.608854196438558e-05, -0.000898840548853962, 0.0013586642752462538, -0.0007274051803204972, -0.0005493411992265491, 9.123862469292289e-05, -0.0003918726048247122, 0.0003311653336663601, -0.0016151099458149808, 0.0007940308237251722, -0.00035896831089777566, -6.410377587191864e-06, 0.00017177245177446486, -0.00028710388810537904, 0.0006233718262843998, -0.0007455769063034381, 0.0003021655253960433, 1.3543064221055066e-05, -1.5982894843557747e-05, -6.862682957926549e-06, 5.570882670790452e-05, -9.347224231201803e-05, 0.00019253221609284783, 0.00010022447513296063, -0.0001284670988332316, 6.464532995477675e-05, 4.695452972861973e-07, -1.5913351087340025e-05, 1.2746823040899373e-05, -6.887019651625861e-05, 0.00011101693905431283, -0.0001825705773148611, 0.0002502816101862818, -9.913220309179917e-05, 4.402131840367328e-06]
    geometry_hash: "35bc6e13817be81e"
    max_error: 0.0005211449636527976
    rms_error: 0.00015631964091853515
    switch_max_error: 0
    test_samples: 3004
  - muscle: "tib_ant_l"
    coordinates: ["ankle_angle_l", "subtalar_angle_l"]
    center: [0, 0]
    half_width: [1.57079633, 1.57079633]
    degree: 9
    coefficients: [0.30674546551076215, -0.023475946515357664, -0.01856711721173484, 0.007594434655625692, 0.00793869177544783, 0.0015587857046423642, 0.00403790807855727, -0.002547251032536568, 0.02113515191082005, 0.002286924133370849, 0.00018410554934684064, -0.0016138652893624874, 0.004054949965483879, 0.0018809432012306612, -0.0008716251717709509, -0.0001317803057857341, 0.00013321459579797342, -0.0033095290846049293, 0.0007835110854903064, -0.001892299030598303, -0.00043870384816635614, -7.93262627610457e-05, 0.00023460944775075465, -0.001485111453253716, -0.00024038053516956193, -0.0007996141160470391, -0.0007542657842122985, 0.00014682524576554876, -4.108190010274167e-05, 4.308842772359648e-05, -0.00016005023702511052, -0.0001271293645504377, 5.224073888242733e-05, -0.00034123909246256394, 0.00023988401574913504, 0.00015452649683991675, -2.703664720340785e-05, -2.2663605458898623e-05, 0.00015744509690623193, -5.530704663299484e-05, 0.0004249448715166041, 1.5391859510317268e-05, 0.00013903406040241022, 0.00024432334644379776, -9.35410853567246e-06, -9.354720539712416e-06, -9.763013839429898e-06, 0.0001017171822662639, -3.102144296175197e-05, 0.0002596026881945691, 0.00015830941014052392, 1.7534936602846378e-05, 0.00013048058457585402, -2.0068159878573666e-05, -5.485976602512238e-05]
    geometry_hash: "864ad3f025715363"
    max_error: 0.0005455313546664509
    rms_error: 0.0001197212936405662
    switch_max_error: 0
    test_samples: 3004
  - muscle: "ercspn_r"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 4
    coefficients: [0.15690094836618987, -0.021719819818294725, -0.02691167299671851, -0.008112433354716809, -0.0050800777153831335, -0.0020767596909460487, 0.0036025358773053005, -0.004525266761698625, -0.008863773728477901, 0.0017408584459134117, 0.0003551111213878157, -6.151858217470725e-05, -0.00028993148813434593, 0.0009133754275775192, 0.002468484872573181, 0.0025143494959789614, 0.0003357136912082039, 0.0006861284617486671, 0.0008116519765982128, 0.00026977666332903417, 5.306480841448612e-05, -2.9756269773688537e-05, -8.579028610071529e-05, 0.0008671204193487859, 0.0015699020754272007, 4.3584907592101064e-05, 6.653546622918105e-05, 0.0004172100957874775, 0.0004855617372968537, -3.269674278022419e-05, 4.26255295212132e-05, 0.00015108871160029628, -6.596560018909772e-05, 0.0003101773141840771, -2.6231601648502276e-05]
    geometry_hash: "f93e7ca4a2d6ad84"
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
    geometry_hash: "470a41abfb062492"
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
    geometry_hash: "49498ae82fc4c01c"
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
    geometry_hash: "ff298ecb4f2c12ea"
    max_error: 0.00038088636603515746
    rms_error: 6.941959734758513e-05
    switch_max_error: 0
    test_samples: 3008
  - muscle: "extobl_r"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 6
    coefficients: [0.23151612923963785, 0.06215237067068392, -0.024894664959122164, -0.03789093670686174, -0.006619623387288186, -0.024082259604849693, 0.03900389621765293, -0.005305337168480862, 0.008804931943550734, 0.0029800200084955522, -0.001054318372685011, 0.00729055872063188, 0.0016512078829330333, -0.007130522940046147, 0.012763518599180025, -0.0007617840681599213, 0.00022602640439249873, 0.0001310595381403916, 0.004101756322700064, 0.0013134731890752384, 0.00013568720852029123, -0.00040369611620416927, -0.0008509414156090698, 0.0022026196121262024, -0.0008948807866108937, -0.0014403146565492608, 0.00018116203685714563, 0.0003228481164329699, 0.004892916669851153, -0.0015096899837950832, 1.9962809722141523e-05, -8.831073394421069e-05, 0.0002035386349662516, -0.00016852588753664072, 0.00011510010351122526, -1.6580495668376366e-05, 6.544855328377687e-05, 0.00011824905358626748, -9.642179638241087e-05, -0.0007702718776376188, 9.797077112529647e-05, -0.00015379871371910546, 0.001134046496215665, -0.0023831992809304468, -9.583787397989378e-05, 4.242371442672903e-05, -9.787984493605735e-05, 0.00024549553851411127, -0.0002271905869459319, -0.00025101828070000907, 3.210156700886345e-06, -1.3384712812467808e-05, -5.528982985240664e-06, -5.575607747133432e-05, -8.258300634183958e-05, 9.000014156702108e-06, 1.9552470402784167e-06, -7.613252706966706e-06, -2.380986422322038e-05, 4.365819152822921e-06, 0.0001327199660856406, 4.583236520758494e-05, 9.44932923930069e-05, -0.000491094578921164, 0.00014720308001009864, 0.00011397846958993393, -3.097278199499471e-05, 0.00012846755065496813, -7.448049413537379e-05, -0.0004401270313596225, 0.00011793166016118228, -2.9512296867316765e-06, 1.3488458003878487e-05, -4.9300877968544084e-05, -7.443177897168705e-05, -6.9886615475635e-05, -2.2192627759948682e-05, 5.792318453956274e-06, -3.948021973561372e-06, 1.2153131255413537e-06, -2.113489187372694e-06, -2.2466874728344237e-05, -5.306052979865351e-07, -7.376784869581042e-07]
    geometry_hash: "fa13a529401b5b19"
    max_error: 0.0006067728912549364
    rms_error: 0.0001090772830223716
    switch_max_error: 0
    test_samples: 3008
  - muscle: "extobl_l"
    coordinates: ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
    center: [-0.43633231299858244, 0, 0]
    half_width: [0.8726646259971648, 0.7853981633974483, 0.7853981633974483]
    degree: 6
    coefficients: [0.2315161121975077, 0.062152731443647496, 0.024893362836380252, 0.037891384117927154, -0.0066203742242075024, 0.02408059087064725, -0.039002750270539406, -0.005305783394413509, 0.00880456653209145, 0.002979788718379531, -0.0010536991390542164, -0.007287319259730241, -0.0016511879926287155, -0.0071290872448955805, 0.01276636181677014, -0.0007606151538661449, -0.0002270563059492818, -0.00013001548206729847, -0.004098950007769941, -0.0013148435126140807, 0.0001364198029622936, 0.00039887729573032284, 0.0008518030388191935, 0.002200729704451893, -0.0008978782155661323, -0.0014405371024231153, -0.00018233207048343872, -0.0003185167817077155, -0.004892995652454801, 0.0015062845792907702, 2.0295383591711764e-05, -8.60532579289657e-05, 0.00020176247584589296, -0.00016976250346932594, 0.00011458264065309264, -1.7877445900171792e-05, -6.324592035477569e-05, -0.00011997000600391117, -9.213650572949227e-05, -0.0007700612978170209, 9.74616234122216e-05, 0.00015788405448618375, -0.0011352498279711466, 0.002380991271253654, 9.715899638729864e-05, 4.727258091053934e-05, -9.756650713719302e-05, 0.00024422137632336747, -0.00022872450680456855, -0.0002481655154338884, -2.527958643214184e-07, 1.1127200901015874e-05, 2.313162025061854e-06, 5.491343721195971e-05, 8.527321385931776e-05, -5.375377867932395e-06, 2.526837579762508e-06, 8.19476454981882e-06, 3.0045432011922026e-05, 1.5790277034458034e-06, 0.00013318487519946542, 4.763792750022727e-05, -0.00010207299552477973, 0.0004946405238862399, -0.00014361354144507642, -0.00011809972820637894, -3.3235830181461054e-05, 0.00012728408456951263, -6.826097894069512e-05, -0.0004444411250610175, 0.00011628646444063485, 1.058547885160733e-06, -1.6372965668618493e-05, 4.890875137239155e-05, 7.166519929937747e-05, 7.189208665108584e-05, 1.789258394778585e-05, 2.0916648757240454e-06, -5.228438943182029e-06, 4.185236688722121e-06, -4.383040953601021e-06, -2.461673227403761e-05, -3.1921988167945843e-06, -1.455893678399861e-06]
    geometry_hash: "109004282d36f7b7"
    max_error: 0.0006245643225308573
    rms_error: 0.00010464539491369021
    switch_max_error: 0
    test_samples: 3008

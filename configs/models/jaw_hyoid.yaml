# dynopt model file: jaw_hyoid — sagittal (2-D) jaw-hyoid model for the speech extension of
# Pandy & Anderson (2000, Phonetica 57:219-228, last section): minimum-metabolic-energy jaw cycles.
#
# Every number carries a source tag from ../shared/docs/jaw_hyoid_parameters.md (the "doc"):
#   [C] open-source model code/data, mainly ArtiSynth dynjaw (artisynth_models commit bcda205;
#       Hannam, Stavness, Lloyd & Fels 2008, J Biomech 41:1069; Peck et al. 2000 muscle data)
#   [V] primary publication (usually abstract level; reference given)
#   [D] derived here from [C]/[V] numbers (method stated)
#   [E] engineering estimate, no primary source: vary it in sensitivity runs
# Landmarks: ../shared/data/jaw/artisynth_dynjaw_muscles_derived.csv (ArtiSynth landmarks, mm).
#
# FRAME [D] (doc section 2): skull-fixed, X anterior, Y superior, Z = X x Y (to the subject's
# right), SI units (m). Origin at the left condyle centre in the intercuspal (closed) position:
# X = -(y_A - 31.45 mm), Y = z_A - 79.64 mm, Z = -x_A, with (x_A, y_A, z_A) the ArtiSynth (Amira)
# model frame (x left, y posterior, z up). With the jaw closed the mandible frame coincides with
# the skull frame, so mandible attachments are the closed-jaw landmarks.
#
# DEGREES OF FREEDOM (Laboissiere, Ostry & Feldman 1996, Biol Cybern 74:373 [V]: jaw rotation,
# condylar translation along the articular path, horizontal and vertical hyoid position):
#   jaw_opening         theta (rad), opening positive: a jaw point p maps to c(s) + R(-theta) p
#   condyle_translation s (m): the condyle's anterior position X; its height is Y = f(s) on the
#                       ArtiSynth curvilinear articular path [C->D] (doc section 2)
#                         Y = -0.69813 X + 0.026733 X^2 - 2.7313e-4 X^3   (X, Y in mm, 0..12 mm)
#                           = -0.69813 X + 26.733 X^2 - 273.13 X^3        (X, Y in m)
#                       given below as a natural cubic spline through the cubic at 1-mm knots
#                       (-4..16 mm; max deviation from the cubic 6e-8 m over -1..10 mm [D]).
#                       Beyond 12 mm the cubic is extrapolated (not used for speech).
#   hyoid_x, hyoid_y    hyoid translation (m) from its rest position; no hyoid rotation [V, C].
# Skull, thyroid (+ cricoid) and sternum are fixed (welded to ground, zero mass): ArtiSynth's
# JawDemo also runs with the larynx fixed [C].
#
# GRAVITY: head upright, -Y, 9.8 m/s^2 [C] (ArtiSynth setGravity(0, 0, -9.8e3) mm/s^2; the
# condyle-incisor line slopes 25.5 deg down anteriorly, consistent with an upright head [E]).
# Documented alternative, supine (lying on the back, face up; cf. Shiller, Ostry & Gribble 1999,
# J Neurosci 19:9073 [V]): gravity along -X, i.e. `gravity: [-9.8, 0.0, 0.0]` (copy this file).
#
# MUSCLES (doc section 3): the 17 muscles of the doc's table, each bilateral pair merged into one
# sagittal actuator. Instead of projecting the lines of action onto the sagittal plane, each
# actuator keeps its 3-D left-side attachments (Z = lateral position) and has F0 = 2 x F_side:
# the path length is then the true 3-D length L3D(q), the generalised force F dL3D/dq equals
# F0 cos(gamma) times the 2-D moment arm, i.e. exactly the doc's F_2D = 2 F_side cos(gamma) at
# rest [D], fibre strains follow the true 3-D length changes, and the muscle mass
# rho F0 / sigma l_opt is that of both sides (consistent with F0 and sigma, doc section 3.1).
#   F_side: ArtiSynth createPeckMuscle maxima = Peck 2000 CSA x 40 N/cm^2 [C]; infrahyoids are
#   estimates in the ArtiSynth code [C, E]. Specific tension sigma = 0.40 MPa (Peck's 40 N/cm^2)
#   for every muscle, consistent with F0 [C]; the muscle masses follow (total 186 g for both
#   sides, doc: about 0.18 kg). Measured masses (Pearson et al. 2011 via ArtiSynth [C]) are
#   smaller for the suprahyoids (e.g. anterior digastric 4.7 g vs 8.5 g here): vary sigma.
#
# MUSCLE MODEL CHOICES (dynopt's De Groote 2016 Hill model with an elastic tendon and the
# normalised tendon force as state; doc section 4 says rigid tendons would be acceptable, and the
# jaw tasks in configs/speech/ use them: plant option rigid_tendons: ["*"], the tendons then stay
# at l_ts and the tendon parameters below only matter for configs/speech/jaw_cycle_elastic.yaml):
#  * Closed-jaw normalised fibre length k = 1.0 for every muscle (l_ts = L_rest - l_opt cos alpha).
#    The doc proposes k = 0.9 for closers [E] (sarcomeres 2.27-2.55 um at closed jaw, van Eijden &
#    Raadsheer 1992 [V]). Not used because the De Groote passive curve is slightly NEGATIVE below
#    optimal length (-0.9 % F0 at 0.9): with k = 0.9 the ~1550 N of closers would push the jaw
#    open with about 0.35 N m (4x the gravity torque) and need about 1 % tonic activation just to
#    keep the tendon force >= 0. With k = 1.0 the closers are at zero passive force with the jaw
#    closed and stretch on opening; their passive elasticity then holds the jaw against gravity
#    near 1.5 mm of incisor opening, close to the clinical rest position (2-4 mm freeway space).
#  * Passive fibre elasticity is the De Groote curve (1 F0 at 60 % strain). This is much stiffer
#    than ArtiSynth's Peck law (0.015 F0 at l_max): about 4.6 N m/rad of passive closing stiffness
#    near closure (a passive "resonance" near 11 Hz with the jaw inertia) [D]. See speech/README.md.
#  * Muscles the doc gives no tendon (ArtiSynth tendon ratio 0: lateral pterygoid superior,
#    anterior digastric, mylohyoids, geniohyoid) need l_ts > 0 in this model: l_ts = 0.1 L_rest
#    (aponeurosis and attachment compliance) and l_opt = 0.9 L_rest / cos(alpha) [E].
#  * Tendon strain at F0 0.049 (dynopt default, kT = 33.9) [E]; the tendon-force state of the
#    short tendons is a fast, stable mode (time constant ~0.1-1 ms at low activation), handled by
#    the implicit collocation schemes and by CVODES' BDF.
#  * v_max = 10 l_opt/s as in Anderson & Pandy and 3dpredictsim [E] (no jaw-specific value);
#    fibre damping 0.01 F0 per v_max (dynopt default, makes the zero-activation force-velocity
#    inversion well posed) [E]; activation / deactivation time constants 15 / 60 ms (dynopt
#    defaults; no jaw-specific values, doc section 8) [E].
#  * Pennation at optimal length: 10 deg closers, 5 deg lateral pterygoid, 0 strap muscles [E]
#    (exosim uses 0.17 rad for all [C]).
#  * Slow-twitch (type I) AREA fractions [E within V ranges] (Boer et al. review, J Morphol Sci;
#    Eriksson et al. Arch Oral Biol: lateral pterygoid type I 81 % of fibre area; Eriksson &
#    Thornell 1983 Arch Oral Biol 28:781: digastric predominantly type II; Korfage et al. 2005
#    J Dent Res 84:774/784: jaw type I fibres are larger, so area fractions are used).
#
# PASSIVE JOINT ELEMENTS (coordinate_limits):
#  * occlusal stop: a smooth one-sided exponential limit spring on jaw_opening below 0 (teeth in
#    contact at the intercuspal position) [E]: tau = 0.01 N m * exp(-theta / 0.002 rad); it holds
#    the gravity torque (0.080 N m [D]) at 0.36 mm incisor penetration and 1 N m of closer torque
#    at 0.8 mm; at 1.5 mm above occlusion it is below 3e-6 N m. (ArtiSynth: bite planes [C].)
#  * posterior (fossa) wall for the condyle at s < 0 [C: ArtiSynth posterior TMJ wall enabled],
#    exponential limit spring 0.1 N * exp(-s / 0.2 mm) [E].
#  * light body damping of ArtiSynth JawDemo [C] (setDampingParams(10, 100, 0) in kg mm s units):
#    10 N s/m translational (condyle, hyoid), 1e-4 N m s/rad rotational. NOT the JawModel default
#    damping (403 N s/m, 1.089 N m s/rad), which stands in for the missing force-velocity term of
#    Peck muscles (doc section 2.1).
#  * hyoid suspension: the ArtiSynth thyrohyoid membrane stiffness 6 N/mm [C] (thMemStiff 6000
#    kg/s^2), used here as a linear spring on hyoid_y and also on hyoid_x [E], about the rest
#    position (hyoid natural frequency ~120 Hz, damping ratio 0.65 with 10 N s/m).
#  Ligaments are left out for speech-range motion (Koolstra 2002, Crit Rev Oral Biol Med 13:366 [V]).
#
# METABOLICS: Bhargava et al. 2004 by default (the task may select umberger2003; doc section 4
# says run both). basal_rate 0: the whole-body basal rate is NOT part of the jaw costs (doc: it
# would dwarf them); baselines are added in post-processing (speech/README.md).
#
# Coordinate ranges are the optimiser's default bounds and the path-surrogate fitting box;
# path surrogates (polynomial length fits) are fitted at load with a 10 um tolerance.
name: jaw_hyoid
credit: >-
  Geometry, forces and inertias from the ArtiSynth dynamic jaw model (artisynth_models, BSD-style
  licence; Hannam, Stavness, Lloyd & Fels 2008, J Biomech 41:1069-1076; Peck, Langenbach & Hannam
  2000, Arch Oral Biol 45:963-982), as collected in jaw_hyoid_parameters.md.
notes:
  - "2-D jaw-hyoid model (4 dof, 17 bilateral muscle pairs) for the speech extension of Pandy & Anderson 2000; sources tagged [C]/[V]/[D]/[E] in the file comments"
gravity: [0.0, -9.8, 0.0]   # [C] ArtiSynth 9.8 m/s^2, head upright; supine: [-9.8, 0.0, 0.0]

bodies:
  # skull + maxilla, fixed: carries the cranium/maxilla attachments
  - name: skull
    mass: 0.0
    joint: {name: skull_weld, type: weld, parent: ground}
  # thyroid cartilage (+ cricoid), fixed as in ArtiSynth JawDemo [C]
  - name: thyroid
    mass: 0.0
    joint: {name: thyroid_weld, type: weld, parent: ground}
  # sternum / clavicle (sternohyoid, omohyoid origins), fixed
  - name: sternum
    mass: 0.0
    joint: {name: sternum_weld, type: weld, parent: ground}
  - name: mandible
    mass: 0.20                           # kg [C] JawModel.setJawDynamicProps ("from ADAMS model")
    com: [0.0410, -0.0436, 0.0]          # m [C->D] (0, -9.53, 36.08) mm Amira
    # kg m^2 about the COM, body axes [C]: X (antero-posterior) 92.19, Y (vertical) 125.2,
    # Z (transverse, the opening axis) 182.2 kg mm^2; about the condyle 8.98e-4 kg m^2 [D].
    # Caveat [E]: Zhang, Peck & Hannam 2002 (J Biomech 35:975) [V] find the transverse axis the
    # smallest; vary I_cond in [8.1, 9.0]e-4 and the effective mass in [0.15, 0.30] kg.
    inertia: [9.219e-5, 1.252e-4, 1.822e-4]
    joint:
      name: tmj
      type: custom
      parent: skull
      coordinates:
        # [-0.03, 0.30] rad: 2.6 mm of incisor intrusion (into the stop) to ~26 mm opening
        # by rotation alone (speech: up to ~20 mm, doc section 6)
        - {name: jaw_opening, range: [-0.03, 0.30], default: 0.0}
        # [-1, 8] mm of condylar (X) translation; the articular path is given for 0..12 mm [C]
        - {name: condyle_translation, range: [-0.001, 0.008], default: 0.0}
      axes:
        - motion: translation          # X = s
          axis: [1, 0, 0]
          coordinate: condyle_translation
        - motion: translation          # Y = f(s): ArtiSynth curvilinear articular path [C->D]
          axis: [0, 1, 0]
          coordinate: condyle_translation
          function:
            type: spline
            x: [-0.004, -0.003, -0.002, -0.001, 0.0, 0.001, 0.002, 0.003, 0.004, 0.005, 0.006,
                0.007, 0.008, 0.009, 0.010, 0.011, 0.012, 0.013, 0.014, 0.015, 0.016]
            y: [0.00323772832, 0.00234236151, 0.00150537704, 0.00072513613, 0.0,
                -0.00067167013, -0.00129151304, -0.00186116751, -0.00238227232, -0.00285646625,
                -0.00328538808, -0.00367067659, -0.00401397056, -0.00431690877, -0.00458113,
                -0.00480827303, -0.00499997664, -0.00515787961, -0.00528362072, -0.00537883875,
                -0.00544517248]
        - motion: rotation             # R(-theta): opening rotates the incisor down
          axis: [0, 0, -1]
          coordinate: jaw_opening
  - name: hyoid
    mass: 0.010                          # kg [C]
    com: [0.0, 0.0, 0.0]                 # body frame origin at the hyoid COM
    # kg m^2 [C] (ArtiSynth reuses thyroid-like ADAMS values; irrelevant without hyoid rotation)
    inertia: [1.6109e-6, 7.4320e-6, 2.1537e-6]
    joint:
      name: hyoid_slide
      type: custom
      parent: ground
      # hyoid COM at rest (25.4, -75.2) mm [C->D] (0, 6.03, 4.48) mm Amira (mesh centroid)
      parent_frame: {translation: [0.0254, -0.0752, 0.0]}
      coordinates:
        # +-5 mm (the ArtiSynth chewing simulation moved the hyoid 3.4 mm up, 1.6 mm forward [V])
        - {name: hyoid_x, range: [-0.005, 0.005], default: 0.0}
        - {name: hyoid_y, range: [-0.005, 0.005], default: 0.0}
      axes:
        - {motion: translation, axis: [1, 0, 0], coordinate: hyoid_x}
        - {motion: translation, axis: [0, 1, 0], coordinate: hyoid_y}

markers:
  # lower incisor tip [C->D]: ArtiSynth `lowerincisor` marker (moved 1 mm anterior) at
  # (79.4, -37.9) mm, 88.0 mm from the condyle. Opening A is measured on marker/lower_incisor/y.
  - {name: lower_incisor, body: mandible, location: [0.0794, -0.0379, 0.0]}
  # condyle centre (the mandible frame origin), for the condylar path
  - {name: condyle, body: mandible, location: [0.0, 0.0, 0.0]}
  # hyoid reference (its COM), for the hyoid path
  - {name: hyoid, body: hyoid, location: [0.0, 0.0, 0.0]}

coordinate_limits:
  # occlusal stop + JawDemo rotational damping (see header)
  - {coordinate: jaw_opening, damping: 1.0e-4, limit_lower: 0.0, limit_stiffness: 0.01,
     limit_scale: 0.002}
  # posterior TMJ wall + JawDemo translational damping
  - {coordinate: condyle_translation, damping: 10.0, limit_lower: 0.0, limit_stiffness: 0.1,
     limit_scale: 0.0002}
  # hyoid suspension (thyrohyoid membrane stiffness [C], also horizontal [E]) + damping [C]
  - {coordinate: hyoid_x, stiffness: 6000.0, damping: 10.0}
  - {coordinate: hyoid_y, stiffness: 6000.0, damping: 10.0}

metabolics:
  model: bhargava2004
  basal_rate: 0.0        # W/kg: whole-body basal rate excluded from the jaw costs (doc section 4)
  muscle_density: 1059.7 # kg/m^3 (Mendez & Keys 1960)

path_fitting:
  tolerance: 1.0e-5      # m: 10 um max length error (length changes in speech are 1-6 mm)

# Shared by every muscle: v_max 10 l_opt/s [E]; tendon strain 0.049 at F0 [E]; sigma 0.40 MPa
# (Peck's 40 N/cm^2, consistent with F0) [C]; activation/deactivation 15/60 ms [E].
muscle_defaults:
  max_contraction_velocity: 10.0
  tendon_strain_at_max_force: 0.049
  specific_tension: 0.40e6
  activation_time_constant: 0.015
  deactivation_time_constant: 0.060

# Columns per muscle (doc table 3.2): F0 (N), l_opt (m), l_ts (m), pennation (rad), ST fraction;
# path from the upper to the lower attachment, locations in the body frames (m; hyoid points
# relative to the hyoid COM; Z = lateral position of the left-side muscle).
muscles:
  # temporalis_anterior (AT, closer): F_side 158.0 N [C] x 2 sides = 316.0 N; cos(gamma) = 0.973 [D],
  #   so the in-plane force at rest is F_2D = 308 N. L_rest = 90.35 mm (3-D) [C->D]; l_opt 45.20 mm [D] ArtiSynth rule (1-r)L_rest;
  #   l_ts = L_rest - l_opt cos(alpha) = 45.84 mm [D]; alpha 10 deg [E]; ST 0.55 [E]; mass 37.8 g (2 sides) [D].
  - name: temporalis_anterior
    max_isometric_force: 316.0
    optimal_fiber_length: 0.04520
    tendon_slack_length: 0.04584
    pennation_at_optimal: 0.174533
    slow_twitch_fraction: 0.55
    path:
      - {body: skull, location: [0.04029, 0.06436, -0.05831]}
      - {body: mandible, location: [0.02357, -0.02198, -0.03759]}
  # temporalis_middle (MT, closer): F_side 95.6 N [C] x 2 sides = 191.2 N; cos(gamma) = 0.943 [D],
  #   so the in-plane force at rest is F_2D = 180 N. L_rest = 81.52 mm (3-D) [C->D]; l_opt 42.40 mm [D] ArtiSynth rule;
  #   l_ts = L_rest - l_opt cos(alpha) = 39.76 mm [D]; alpha 10 deg [E]; ST 0.5 [E]; mass 21.5 g (2 sides) [D].
  - name: temporalis_middle
    max_isometric_force: 191.2
    optimal_fiber_length: 0.04240
    tendon_slack_length: 0.03976
    pennation_at_optimal: 0.174533
    slow_twitch_fraction: 0.5
    path:
      - {body: skull, location: [-0.00188, 0.06944, -0.07406]}
      - {body: mandible, location: [0.03164, 0.00025, -0.04697]}
  # temporalis_posterior (PT, closer): F_side 75.6 N [C] x 2 sides = 151.2 N; cos(gamma) = 0.912 [D],
  #   so the in-plane force at rest is F_2D = 138 N. L_rest = 63.80 mm (3-D) [C->D]; l_opt 31.30 mm [D] ArtiSynth rule;
  #   l_ts = L_rest - l_opt cos(alpha) = 32.97 mm [D]; alpha 10 deg [E]; ST 0.45 [E]; mass 12.5 g (2 sides) [D].
  - name: temporalis_posterior
    max_isometric_force: 151.2
    optimal_fiber_length: 0.03130
    tendon_slack_length: 0.03297
    pennation_at_optimal: 0.174533
    slow_twitch_fraction: 0.45
    path:
      - {body: skull, location: [-0.01893, 0.02899, -0.07280]}
      - {body: mandible, location: [0.03173, 0.00034, -0.04667]}
  # masseter_superficial (SM, closer): F_side 190.4 N [C] x 2 sides = 380.8 N; cos(gamma) = 0.979 [D],
  #   so the in-plane force at rest is F_2D = 373 N. L_rest = 49.17 mm (3-D) [C->D]; l_opt 26.60 mm [D] ArtiSynth rule;
  #   l_ts = L_rest - l_opt cos(alpha) = 22.98 mm [D]; alpha 10 deg [E]; ST 0.55 [E]; mass 26.8 g (2 sides) [D].
  - name: masseter_superficial
    max_isometric_force: 380.8
    optimal_fiber_length: 0.02660
    tendon_slack_length: 0.02298
    pennation_at_optimal: 0.174533
    slow_twitch_fraction: 0.55
    path:
      - {body: skull, location: [0.03551, -0.00585, -0.05719]}
      - {body: mandible, location: [0.01326, -0.04853, -0.04712]}
  # masseter_deep (DM, closer): F_side 81.6 N [C] x 2 sides = 163.2 N; cos(gamma) = 0.870 [D],
  #   so the in-plane force at rest is F_2D = 142 N. L_rest = 31.06 mm (3-D) [C->D]; l_opt 22.10 mm [D] ArtiSynth rule;
  #   l_ts = L_rest - l_opt cos(alpha) = 9.30 mm [D]; alpha 10 deg [E]; ST 0.55 [E]; mass 9.6 g (2 sides) [D].
  - name: masseter_deep
    max_isometric_force: 163.2
    optimal_fiber_length: 0.02210
    tendon_slack_length: 0.00930
    pennation_at_optimal: 0.174533
    slow_twitch_fraction: 0.55
    path:
      - {body: skull, location: [0.02120, 0.00190, -0.06218]}
      - {body: mandible, location: [0.01431, -0.02423, -0.04686]}
  # medial_pterygoid (MP, closer): F_side 174.8 N [C] x 2 sides = 349.6 N; cos(gamma) = 0.907 [D],
  #   so the in-plane force at rest is F_2D = 317 N. L_rest = 50.77 mm (3-D) [C->D]; l_opt 13.00 mm [V] van Eijden 1995: 12.4-13.5 mm;
  #   l_ts = L_rest - l_opt cos(alpha) = 37.97 mm [D]; alpha 10 deg [E]; ST 0.55 [E]; mass 12.0 g (2 sides) [D].
  - name: medial_pterygoid
    max_isometric_force: 349.6
    optimal_fiber_length: 0.01300
    tendon_slack_length: 0.03797
    pennation_at_optimal: 0.174533
    slow_twitch_fraction: 0.55
    path:
      - {body: skull, location: [0.02058, -0.00360, -0.02190]}
      - {body: mandible, location: [0.00963, -0.04835, -0.04323]}
  # lateral_pterygoid_superior (SP, opener): F_side 28.67 N [C] x 2 sides = 57.3 N; cos(gamma) = 0.981 [D],
  #   so the in-plane force at rest is F_2D = 56 N. L_rest = 21.11 mm (3-D) [C->D]; l_opt 19.07 mm [E] 0.9 L_rest (l_ts = 0.1 L_rest), [V] 21.4 mm;
  #   l_ts = 0.1 L_rest = 2.11 mm [D]; alpha 5 deg [E]; ST 0.75 [E]; mass 2.9 g (2 sides) [D].
  - name: lateral_pterygoid_superior
    max_isometric_force: 57.3
    optimal_fiber_length: 0.01907
    tendon_slack_length: 0.00211
    pennation_at_optimal: 0.087266
    slow_twitch_fraction: 0.75
    path:
      - {body: skull, location: [0.01866, 0.01011, -0.04413]}
      - {body: mandible, location: [0.00051, 0.00015, -0.04823]}
  # lateral_pterygoid_inferior (IP, opener): F_side 66.9 N [C] x 2 sides = 133.8 N; cos(gamma) = 0.621 [D],
  #   so the in-plane force at rest is F_2D = 83 N. L_rest = 32.35 mm (3-D) [C->D]; l_opt 23.00 mm [V] van Eijden 1995: 23 +- 2.7 mm;
  #   l_ts = L_rest - l_opt cos(alpha) = 9.44 mm [D]; alpha 5 deg [E]; ST 0.75 [E]; mass 8.2 g (2 sides) [D].
  - name: lateral_pterygoid_inferior
    max_isometric_force: 133.8
    optimal_fiber_length: 0.02300
    tendon_slack_length: 0.00944
    pennation_at_optimal: 0.087266
    slow_twitch_fraction: 0.75
    path:
      - {body: skull, location: [0.02052, 0.00020, -0.02322]}
      - {body: mandible, location: [0.00057, -0.00208, -0.04859]}
  # digastric_anterior (AD, opener): F_side 40.0 N [C] x 2 sides = 80.0 N; cos(gamma) = 0.985 [D],
  #   so the in-plane force at rest is F_2D = 79 N. L_rest = 40.15 mm (3-D) [C->D]; l_opt 36.13 mm [E] 0.9 L_rest (l_ts = 0.1 L_rest);
  #   l_ts = 0.1 L_rest = 4.01 mm [D]; alpha 0 deg [E]; ST 0.4 [E]; mass 7.7 g (2 sides) [D].
  - name: digastric_anterior
    max_isometric_force: 80.0
    optimal_fiber_length: 0.03613
    tendon_slack_length: 0.00401
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.4
    path:
      - {body: mandible, location: [0.06634, -0.06798, -0.00773]}
      - {body: hyoid, location: [0.00157, 0.00363, -0.01473]}
  # mylohyoid_anterior (AM, opener): F_side 35.4 N [C] x 2 sides = 70.8 N; cos(gamma) = 0.715 [D],
  #   so the in-plane force at rest is F_2D = 51 N. L_rest = 29.31 mm (3-D) [C->D]; l_opt 26.38 mm [E] 0.9 L_rest (l_ts = 0.1 L_rest);
  #   l_ts = 0.1 L_rest = 2.93 mm [D]; alpha 0 deg [E]; ST 0.5 [E]; mass 4.9 g (2 sides) [D].
  - name: mylohyoid_anterior
    max_isometric_force: 70.8
    optimal_fiber_length: 0.02638
    tendon_slack_length: 0.00293
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.5
    path:
      - {body: mandible, location: [0.04990, -0.06221, -0.02162]}
      - {body: hyoid, location: [0.00696, 0.00152, -0.00113]}
  # mylohyoid_posterior (PM, opener): F_side 35.4 N [C] x 2 sides = 70.8 N; cos(gamma) = 0.801 [D],
  #   so the in-plane force at rest is F_2D = 57 N. L_rest = 32.97 mm (3-D) [C->D]; l_opt 29.68 mm [E] 0.9 L_rest (l_ts = 0.1 L_rest);
  #   l_ts = 0.1 L_rest = 3.30 mm [D]; alpha 0 deg [E]; ST 0.5 [E]; mass 5.6 g (2 sides) [D].
  - name: mylohyoid_posterior
    max_isometric_force: 70.8
    optimal_fiber_length: 0.02968
    tendon_slack_length: 0.00330
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.5
    path:
      - {body: mandible, location: [0.03038, -0.04728, -0.02798]}
      - {body: hyoid, location: [0.00572, 0.00151, -0.00825]}
  # geniohyoid (GH, opener): F_side 32.0 N [C] x 2 sides = 64.0 N; cos(gamma) = 1.000 [D],
  #   so the in-plane force at rest is F_2D = 64 N. L_rest = 35.69 mm (3-D) [C->D]; l_opt 32.12 mm [E] 0.9 L_rest (l_ts = 0.1 L_rest);
  #   l_ts = 0.1 L_rest = 3.57 mm [D]; alpha 0 deg [E]; ST 0.5 [E]; mass 5.4 g (2 sides) [D].
  - name: geniohyoid
    max_isometric_force: 64.0
    optimal_fiber_length: 0.03212
    tendon_slack_length: 0.00357
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.5
    path:
      - {body: mandible, location: [0.06461, -0.06490, -0.00199]}
      - {body: hyoid, location: [0.00436, 0.00268, -0.00099]}
  # digastric_posterior (PD, hyoid): F_side 40.0 N [C] x 2 sides = 80.0 N; cos(gamma) = 0.907 [D],
  #   so the in-plane force at rest is F_2D = 73 N. L_rest = 86.95 mm (3-D) [C->D]; l_opt 43.50 mm [E] half of L_rest;
  #   l_ts = L_rest - l_opt cos(alpha) = 43.45 mm [D]; alpha 0 deg [E]; ST 0.4 [E]; mass 9.2 g (2 sides) [D].
  - name: digastric_posterior
    max_isometric_force: 80.0
    optimal_fiber_length: 0.04350
    tendon_slack_length: 0.04345
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.4
    path:
      - {body: skull, location: [-0.01935, -0.00748, -0.05139]}
      - {body: hyoid, location: [0.00162, 0.00397, -0.01469]}
  # stylohyoid (SH, hyoid): F_side 15.6 N [C] x 2 sides = 31.2 N; cos(gamma) = 0.941 [D],
  #   so the in-plane force at rest is F_2D = 29 N. L_rest = 73.02 mm (3-D) [C->D]; l_opt 36.50 mm [E] half of L_rest;
  #   l_ts = L_rest - l_opt cos(alpha) = 36.52 mm [D]; alpha 0 deg [E]; ST 0.5 [E]; mass 3.0 g (2 sides) [D].
  - name: stylohyoid
    max_isometric_force: 31.2
    optimal_fiber_length: 0.03650
    tendon_slack_length: 0.03652
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.5
    path:
      - {body: skull, location: [-0.01175, -0.01422, -0.03951]}
      - {body: hyoid, location: [0.00165, 0.00428, -0.01477]}
  # thyrohyoid (TH, hyoid): F_side 20.0 N [C] x 2 sides = 40.0 N; cos(gamma) = 0.998 [D],
  #   so the in-plane force at rest is F_2D = 40 N. L_rest = 19.27 mm (3-D) [C->D]; l_opt 9.60 mm [D] ArtiSynth rule (r = 0.5);
  #   l_ts = L_rest - l_opt cos(alpha) = 9.67 mm [D]; alpha 0 deg [E]; ST 0.5 [E]; mass 1.0 g (2 sides) [D].
  - name: thyrohyoid
    max_isometric_force: 40.0
    optimal_fiber_length: 0.00960
    tendon_slack_length: 0.00967
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.5
    path:
      - {body: hyoid, location: [0.00143, -0.00174, -0.01791]}
      - {body: thyroid, location: [0.01458, -0.09177, -0.01668]}
  # sternohyoid (STEH, hyoid): F_side 50.0 N [C] x 2 sides = 100.0 N; cos(gamma) = 0.997 [D],
  #   so the in-plane force at rest is F_2D = 100 N. L_rest = 85.09 mm (3-D) [C->D]; l_opt 42.50 mm [D] ArtiSynth rule (r = 0.5);
  #   l_ts = L_rest - l_opt cos(alpha) = 42.59 mm [D]; alpha 0 deg [E]; ST 0.5 [E]; mass 11.3 g (2 sides) [D].
  - name: sternohyoid
    max_isometric_force: 100.0
    optimal_fiber_length: 0.04250
    tendon_slack_length: 0.04259
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.5
    path:
      - {body: hyoid, location: [0.00858, -0.00650, -0.00286]}
      - {body: sternum, location: [0.02697, -0.16625, -0.00932]}
  # omohyoid (OH, hyoid): F_side 50.0 N [C] x 2 sides = 100.0 N; cos(gamma) = 0.998 [D],
  #   so the in-plane force at rest is F_2D = 100 N. L_rest = 47.94 mm (3-D) [C->D]; l_opt 24.00 mm [D] ArtiSynth rule (r = 0.5);
  #   l_ts = L_rest - l_opt cos(alpha) = 23.94 mm [D]; alpha 0 deg [E]; ST 0.5 [E]; mass 6.4 g (2 sides) [D].
  - name: omohyoid
    max_isometric_force: 100.0
    optimal_fiber_length: 0.02400
    tendon_slack_length: 0.02394
    pennation_at_optimal: 0.000000
    slow_twitch_fraction: 0.5
    path:
      - {body: hyoid, location: [0.00736, -0.00610, -0.00942]}
      - {body: sternum, location: [0.02080, -0.12761, -0.01261]}

# ---- path_surrogates: generated by `dynopt speech cache-paths` (17 fitted; a cache: refitted on load when the geometry or path_fitting changes,
# rerun the command after editing the model). Max length error 7.621383 um (mylohyoid_anterior).
path_surrogates:
  - muscle: "temporalis_anterior"
    coordinates: ["jaw_opening", "condyle_translation"]
    center: [0.135, 0.0035]
    half_width: [0.16499999999999998, 0.0045000000000000005]
    degree: 3
    coefficients: [0.09490516489486536, 0.003935358859372046, 0.001484833542209638, -0.0001053278412635389, -0.00017273561611408814, -0.00016950393397156992, -2.2876949076697235e-06, -5.578360831764346e-06, -1.5998687586410827e-07, 4.27861938321726e-06]
    geometry_hash: "ebdd8f0995c5d928"
    max_error: 4.938740478660497e-07
    rms_error: 1.8186977597276438e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "temporalis_middle"
    coordinates: ["jaw_opening", "condyle_translation"]
    center: [0.135, 0.0035]
    half_width: [0.16499999999999998, 0.0045000000000000005]
    degree: 3
    coefficients: [0.08804430661132814, 0.004144436051437247, 0.003892198187786646, -8.367115155547125e-05, -7.826987226166184e-05, -0.00017629518382659176, -2.7416687559208567e-06, -6.0988959271238924e-06, -4.142979643551361e-06, 5.966012502709151e-06]
    geometry_hash: "d1734dde00516252"
    max_error: 4.265933454955517e-07
    rms_error: 1.088585990702222e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "temporalis_posterior"
    coordinates: ["jaw_opening", "condyle_translation"]
    center: [0.135, 0.0035]
    half_width: [0.16499999999999998, 0.0045000000000000005]
    degree: 3
    coefficients: [0.06921036365812598, 0.002101920204008394, 0.004679039568793183, -9.689293706621859e-05, -6.753821868647715e-06, -0.00010695754487434337, -9.169307897585382e-07, -8.185759715689913e-06, -1.4661768627472773e-05, 2.5857741322694196e-06]
    geometry_hash: "38b9d9e9a38ce30c"
    max_error: 1.6387450157417938e-06
    rms_error: 4.436383917683331e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "masseter_superficial"
    coordinates: ["jaw_opening", "condyle_translation"]
    center: [0.135, 0.0035]
    half_width: [0.16499999999999998, 0.0045000000000000005]
    degree: 3
    coefficients: [0.053488964115719684, 0.004829377147370383, -0.00010423195921820572, -5.785664928913222e-05, -0.0006338292753323622, -8.606146467848784e-05, -2.841735107425599e-06, 9.744374503584387e-06, 2.2651383961578942e-06, -1.0900912199526395e-07]
    geometry_hash: "d40fb8cf1ff87ad9"
    max_error: 1.342754442426597e-06
    rms_error: 3.8973817068831536e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "masseter_deep"
    coordinates: ["jaw_opening", "condyle_translation"]
    center: [0.135, 0.0035]
    half_width: [0.16499999999999998, 0.0045000000000000005]
    degree: 3
    coefficients: [0.034273449213065944, 0.002410340378999832, 0.0011475049874421787, -2.4412982402175735e-05, -0.000517129941435502, -3.010595171960581e-05, -1.8848394703909432e-06, -2.947332567220634e-06, -1.936592083882664e-06, -2.506243356757711e-06]
    geometry_hash: "c534af3182bc112a"
    max_error: 2.0975175488539832e-06
    rms_error: 5.902061432916302e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "medial_pterygoid"
    coordinates: ["jaw_opening", "condyle_translation"]
    center: [0.135, 0.0035]
    half_width: [0.16499999999999998, 0.0045000000000000005]
    degree: 3
    coefficients: [0.054025570891823256, 0.0025484029252684968, 0.0009032406683213397, -1.3995575424921073e-05, -0.0006955247096647651, -9.632768692857853e-05, -2.5606197752341207e-06, 2.761558568565037e-07, 8.148558456976142e-06, 9.85352045734416e-07]
    geometry_hash: "02bebeb0ff0d4144"
    max_error: 1.3178464087076902e-06
    rms_error: 4.381932237788546e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "lateral_pterygoid_superior"
    coordinates: ["jaw_opening", "condyle_translation"]
    center: [0.135, 0.0035]
    half_width: [0.16499999999999998, 0.0045000000000000005]
    degree: 3
    coefficients: [0.019600042999283113, 4.359211851037919e-05, -0.001931844892997139, 3.0357234172951234e-06, 1.7650415472380497e-05, 0.00013519142380748227, -4.499812019436954e-08, -4.977134862046522e-07, -4.932397748915804e-07, -4.096833315020151e-06]
    geometry_hash: "ed42490a2f2ebe3e"
    max_error: 7.717210446442357e-07
    rms_error: 4.711420920812834e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "lateral_pterygoid_inferior"
    coordinates: ["jaw_opening", "condyle_translation"]
    center: [0.135, 0.0035]
    half_width: [0.16499999999999998, 0.0045000000000000005]
    degree: 3
    coefficients: [0.03085793863567931, 0.00019589216034303862, -0.00212273110209877, -2.797313429313042e-07, -3.42050031374108e-05, 0.0001399574078527349, -2.1702079736747593e-07, -1.314668958614585e-06, -2.4322631975932816e-06, -3.5813607670107584e-06]
    geometry_hash: "0fd1f88f54885c5a"
    max_error: 6.005281675096341e-07
    rms_error: 3.039057286659969e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "digastric_anterior"
    coordinates: ["jaw_opening", "condyle_translation", "hyoid_x", "hyoid_y"]
    center: [0.135, 0.0035, 0, 0]
    half_width: [0.16499999999999998, 0.0045000000000000005, 0.005, 0.005]
    degree: 7
    coefficients: [0.035288386271317744, -0.009963112786376353, 0.004617363939336573, -0.004568025988965589, 0.0010915574069124475, 0.0005975397717260574, 0.0003109895050504917, 0.000509883946786523, 0.0016541454999746783, -2.178392510224697e-05, -4.749369652569554e-05, 0.0001620870864067819, 3.453198836014121e-05, 0.00016342891724835978, 0.00016382456033985988, 9.975513557395279e-05, -0.00012319086813756392, 0.00020905149339975056, 0.00014364929278751768, -8.918477997742517e-05, -4.555626953768844e-05, -0.00018566536237668265, 4.4385908106577893e-05, 0.00024411023519311736, 1.733924870794952e-05, -4.6365597189799676e-06, 7.814923064526788e-08, -4.156780151172956e-05, -9.099769134084163e-06, -4.864486910119521e-06, -2.3640945179668823e-05, 2.543729948833386e-06, 9.4552855081927e-06, 1.5333740756330208e-05, -3.6156664800140683e-06, 1.1330589403401528e-05, -3.309987620627526e-05, 3.741441034777978e-05, 2.3934258392813e-07, -2.603140738129062e-07, -5.268833103912337e-05, -5.151501919866215e-05, 1.8910875377536493e-05, 3.0837461673520726e-05, -1.3831656529764e-05, 6.202916346321086e-06, -7.093183552600442e-06, 4.719285896243941e-06, -1.1860063323034784e-05, -5.6702093600292414e-05, -9.949001348210003e-06, 3.418651882209315e-06, 1.3441851516015955e-05, -5.038301998111996e-06, -5.3718199451157214e-06, 8.666752289242936e-07, -5.511026485987245e-07, 3.704268312766593e-06, 8.115830675699274e-07, -3.818486616615117e-06, 2.5784207838881186e-06, -1.0342223144694653e-06, -1.247363499188653e-06, -4.1077491768811296e-06, 9.643402811987407e-07, 1.566548580196182e-07, 2.78954579944246e-07, 1.3294765110012187e-07, -1.3165397949318666e-06, -5.0978382329171394e-08, 7.618042472705305e-07, -5.650551557017863e-06, 4.4707202889518975e-06, -4.499454137600141e-06, 3.4629034238383303e-06, -1.644228825376565e-05, -2.2075014605003397e-06, 4.018864203343549e-06, -6.13632940603175e-06, -4.645696800389821e-06, 9.421963761047042e-07, 3.509407805683795e-06, 7.864350259376908e-06, -7.355014624230088e-06, -1.504902333853898e-05, 4.641699980044883e-06, 1.438485823633944e-06, 1.8657564638095148e-07, -8.122166224159918e-06, -9.849425382451197e-07, -1.5181024870279296e-07, 9.739029334462174e-07, 9.026384565986074e-07, 8.434079798722935e-07, 4.798014928796452e-06, 2.8745958987064413e-06, -1.4179441962359061e-06, -4.239523048522013e-06, 3.741799785792861e-07, 2.2101098993880316e-06, 1.8519411952504641e-07, 2.4962977970737626e-07, -1.535439900367814e-06, -1.849719806718487e-06, 1.6362718376045677e-07, -7.735114247001444e-08, 1.582464700411065e-07, -2.8708049936524543e-07, -1.1747212805951477e-07, 6.357840808501811e-07, -2.468560003740217e-07, 1.4903429248321608e-07, -8.520839487493166e-08, 7.139737493413305e-07, -1.0027811791750297e-07, -6.550512267031428e-08, 4.0778425621365486e-08, 9.19461183293041e-09, 5.622471988692414e-07, 1.3401299916615349e-08, -2.25017201878194e-08, -3.835318886063114e-08, -6.752433402250214e-08, -1.2636059181315936e-07, 4.780336901131655e-08, 1.2595112774912635e-08, -7.296515011673993e-08, -5.02141031584874e-07, 6.494417827797095e-08, -1.280676490292505e-06, 1.035982726066284e-06, -2.778259858868471e-06, 2.4701392027507854e-06, 3.7989936253806473e-07, -3.895580162403743e-06, -6.266267036318682e-07, -2.5713512427724943e-07, 2.4664937974528618e-06, 1.3506653912290542e-06, -2.255501867348896e-06, 2.3378551695484225e-06, 2.672056037277221e-06, 3.10048714353943e-07, -1.9190989835426027e-06, -2.506754611623762e-06, 2.0979042479827413e-07, -1.2816297711648903e-07, -6.725885474317705e-08, -8.851601799809587e-07, 9.299392826263932e-07, 3.381151195029543e-06, -1.714700515937006e-07, -7.511368779863331e-07, -2.957229436455447e-07, 3.836422611621879e-06, 6.542185318446352e-07, 9.424364423109936e-08, -3.645130483245977e-07, -1.239557174208723e-06, -1.4752073715280756e-07, 1.6205317665399994e-07, -1.6848243975934796e-08, -4.0812948257114707e-08, -2.4432264294964343e-07, -5.6246013362371786e-08, -1.6466790813193416e-07, -4.68625154425549e-07, 1.8941003971103422e-07, 5.315822576680112e-07, 6.194313112525679e-07, -3.512781983880899e-07, -1.0710656466766156e-07, -6.916804267968886e-09, 6.33946589540514e-07, 1.0154877559596329e-06, -9.001450323582183e-08, -9.39952181987402e-10, -5.00698181362008e-08, -2.027118399499476e-07, -1.440177072304613e-07, 1.515315673176512e-07, 5.433264219865155e-09, 8.428227533640834e-09, -6.352488251784048e-09, 1.2215411196534827e-08, 1.4239814983984936e-08, -7.48770517290838e-08, 5.120540103538482e-09, -1.6136520898729416e-08, 3.154557240825033e-08, -8.576424923950079e-08, 1.611973430602443e-08, -1.9630268358552564e-08, -2.8611942810958955e-08, 1.3905003415017627e-08, -1.0075271517530232e-07, -5.457759312150761e-09, 4.671161589228052e-09, 1.352558581263297e-08, 3.748604157955879e-08, 6.814292353779456e-08, -3.7135491319275056e-08, -6.717651400773599e-09, -1.5539997872835322e-08, 1.9658114026889014e-09, -1.5349463684299842e-08, -4.903452790816014e-09, 1.2248834005438087e-08, 1.900585076506156e-09, 6.310930826972886e-09, -4.246042924313338e-08, 5.899413249512751e-08, -1.343368808705083e-07, -1.8992395531867317e-07, 1.5189767523468261e-07, -7.485314748894725e-08, 9.474606734000595e-07, -7.172244767105495e-08, -9.628699533040123e-07, 8.070185722466713e-08, -1.6457785551258774e-07, 6.437942764465419e-07, -2.9947440549747104e-07, -2.643411347239674e-07, 2.5639077347625008e-06, 5.185734741707971e-07, -2.2984883504233713e-08, -8.489230326282781e-07, -1.6630287748236055e-07, 1.83137461611017e-07, 9.670649957741353e-09, -2.925587281311396e-07, -3.447121389872298e-07, 4.362640266074983e-07, 1.5452674267469566e-07, -4.878095962918477e-07, -1.9507973480671575e-07, 1.1650162540134496e-06, 1.7203967996686186e-06, -9.019847991273025e-08, 3.1070611775747392e-09, -3.489400841560646e-07, -3.1146795335237164e-07, 2.9347391711353086e-07, 5.760671814035717e-08, 8.796156033317356e-09, -6.950816195525337e-09, 7.34569142520345e-08, -1.1156100557587979e-07, -5.638274743846641e-07, -7.56372839564773e-08, 1.2545835762839684e-07, 2.1581225743807496e-07, -4.938168005879215e-07, -1.8359581043643568e-07, -2.3896500427315507e-08, 2.6213320968894015e-07, 7.557407001918385e-07, 1.5347459893454555e-07, -8.898059008341253e-08, -5.009211397773784e-09, -9.284385809489527e-08, -1.2882017012083327e-07, 6.509540975961988e-08, 1.0901593324001488e-07, -1.3598263795003272e-08, 2.0208292454309448e-08, 7.932097874086102e-09, 2.1360783951284696e-08, 4.322361703974407e-08, -9.371986378188708e-09, 5.568704105275666e-08, -7.34287432334912e-09, -5.573163609281738e-08, -1.477809786403401e-07, 4.748674846043003e-08, -4.184821165780824e-09, -1.0731087583117459e-08, -7.016753580703576e-08, -2.3542936040366162e-07, -3.125802184293164e-08, 3.202489970366473e-08, 9.318809780000354e-08, 1.3273755553977138e-07, 1.0971070985792136e-07, -6.518049608478426e-08, -2.0585830209929495e-08, -3.4145641153563885e-08, -3.390228212977353e-08, -3.583680222343493e-08, -3.709699438798916e-09, 4.894611475476219e-08, 1.549314542045126e-08, 2.667526805384532e-08, 2.419226947910663e-09, -9.298035876038713e-09, 3.746502952279189e-08, -9.78293572550063e-09, 1.2957170902259123e-09, 6.2796306122847764e-09, 5.3372412853162025e-09, 1.9857015219102944e-08, 1.1777838680725216e-08, 1.968994400580482e-09, 2.4729295442537248e-08, 1.2716937292217664e-09, -6.189530388095426e-09, 4.303071314461116e-08, 6.206132258608602e-09, -2.7042766693732905e-08, -3.220562958899e-08, -1.6278681981558294e-08, -3.5154803960650704e-08, -1.0260555877334034e-08, -1.0828322982204628e-08, 4.2803214702039434e-08, 3.209047040461992e-09, 1.4744965278150378e-08, -1.96249022879361e-09, 4.217004728836114e-09, -8.270232218147684e-09, -5.206184596418507e-08, -2.4688335162780006e-08, 2.4695735344762866e-09, -2.9386883531338027e-08, 3.1863578137899092e-09, -1.3406181589283069e-08, 3.047497515176977e-08, 4.079420793442402e-08, -3.61050539934238e-08]
    geometry_hash: "5444b0fdd281c745"
    max_error: 4.458817920554789e-06
    rms_error: 3.049637487936295e-07
    switch_max_error: 0
    test_samples: 3016
  - muscle: "mylohyoid_anterior"
    coordinates: ["jaw_opening", "condyle_translation", "hyoid_x", "hyoid_y"]
    center: [0.135, 0.0035, 0, 0]
    half_width: [0.16499999999999998, 0.0045000000000000005, 0.005, 0.005]
    degree: 7
    coefficients: [0.026037615225769844, -0.005924101599688182, 0.001568389114237484, -0.0020864854896033387, -0.0006371301429822625, 0.0012663325890190892, -0.0009732268006437765, 0.0016754749166968703, 0.0011431674050693618, 0.0002559140441971992, -0.00073681614289121, 0.0005148483956569121, 0.00019426137133812064, -6.88763136887725e-05, 0.0002370695964676892, 0.00014314852452284294, -0.00026666167578724237, 0.0003317525818027941, 6.746713822110719e-05, 1.8468062686166493e-05, -0.0003206701247649004, 2.763826134791601e-05, 0.000100824285708706, 0.00010777212909755473, 6.412358348875771e-05, -1.8806369737751086e-05, 3.7204303904827036e-05, -5.6671004526426204e-05, -3.324424223209115e-05, 3.271499779280179e-05, -7.225386381889081e-06, 5.856816308832846e-06, -1.1688035528279498e-06, 1.4172514299319108e-05, 1.938369852142766e-06, -1.883841175161066e-06, -1.0564946161376084e-05, 2.38345899417626e-06, -1.943148766110928e-05, -3.7280468365745524e-06, -5.473186964624702e-06, -1.123894885087429e-05, -3.0103294591903803e-07, -9.038565767580838e-06, -1.0636232160479324e-05, 1.9773783167484133e-06, -1.2793374013130333e-05, -1.3960426952331811e-05, 7.619109803923077e-06, -7.4184026356862995e-06, -6.961388868644006e-06, -1.5675207086081025e-06, -5.656654620012444e-07, -4.960012989689646e-06, -4.0361255230428604e-06, 7.707858198803738e-07, 1.2519500269257668e-06, -3.169917658669643e-07, -2.5743091967129645e-06, 4.58282830460028e-06, -4.090781992420789e-06, 1.5787465342157592e-06, -4.290514773177617e-06, 7.309079463832696e-06, -2.691705576855192e-06, -1.9449491817841475e-07, 2.556298273910977e-07, -1.4496089037953517e-06, 6.159145389110688e-07, -5.306657727883e-07, -3.5652658162630254e-06, 7.980803660567446e-06, -1.2389398048444789e-05, -6.835001077916856e-06, -4.150141639060008e-06, 2.493249545837995e-05, 3.019191166121104e-06, -8.57478191769692e-06, -1.4070287491227141e-05, -4.967947669344191e-06, 2.476117970416652e-06, -1.3783905603631739e-05, 3.4708963661429006e-06, 1.576409579426711e-05, -6.690021264590842e-07, 2.532659657981717e-06, -3.1592943193445974e-06, -4.296269657381527e-06, -8.09225422785804e-06, -1.6544912904897286e-06, -3.103658032519198e-07, 4.273875106353717e-06, -1.8292139337148133e-07, -6.097127566038464e-06, 5.210244053624037e-06, -5.414833596865161e-07, 4.2656130145921856e-06, -1.9935240298559487e-06, 4.826996654566323e-06, -1.0116579161450205e-06, -5.568744529631815e-07, -3.862623569173805e-07, -1.962688919979874e-06, -9.601562671368327e-07, -4.664315005837816e-07, 4.8788844942585666e-08, -4.1209679941082657e-07, 4.837407135523599e-07, 5.819373405225502e-07, -1.653683705962319e-06, 5.962377120693846e-07, -4.3693384169369155e-07, 1.3848212294347673e-06, -1.2385968250111032e-06, 3.591528620055076e-07, 1.7733541076273564e-07, -5.507269957285495e-07, 7.692319334021586e-07, -4.810517327908203e-07, 4.08942965400483e-08, 2.0634049903245086e-09, 6.230778119532304e-08, -9.60808084692839e-08, 3.4545592989777957e-08, -7.432168564444829e-08, -6.032689244242175e-09, -4.4793985392532767e-07, 1.7846243670654678e-06, -2.3060832364920313e-06, -3.9109123785853886e-07, -8.843906391665834e-07, 6.80249378987288e-06, 1.229856163432605e-06, -2.0330294636660136e-06, -2.196229840107642e-06, -2.5128753614292795e-07, 4.177959591775606e-07, -3.2943086518262066e-06, 1.1787580135505427e-06, 4.67751106042779e-06, 1.8511832788943366e-06, 1.253997820096277e-06, -8.743500325944844e-07, -1.296168307080766e-06, -1.359721915503367e-06, 2.3654387696135214e-08, -1.7923333043557585e-07, 1.1655877924360637e-06, -3.39732154510087e-07, -1.7777059146178923e-06, 1.7976860700848278e-06, 4.594036769505673e-07, 1.4733316550013098e-06, 4.73377125192351e-07, 1.2572893830195306e-06, 3.287406522411932e-07, -1.9748997777152359e-07, -2.869441596322208e-07, -4.7649999283783373e-07, -2.36458337063203e-07, 4.1980436722009795e-08, 2.5516722903721266e-08, -2.211464290984112e-07, 1.2928173707488134e-07, 2.927597308708747e-07, -6.932983748421208e-07, 2.0278277075697925e-07, -2.761999228033413e-07, 5.258296114758189e-07, 1.9371990149427722e-08, 3.48028127381023e-07, 1.3965489595493944e-07, -5.981838726176654e-09, 1.871069389214027e-07, -1.0286683443454004e-07, 1.1591369259191076e-07, -1.5395570237448934e-08, 1.244276371558788e-08, -1.5813654972122496e-08, -1.9878304543497428e-09, -2.1503400521980996e-08, 2.751932979340329e-08, -1.3123312017035951e-08, 2.4510242406816015e-08, -4.388681589138516e-08, -1.710545003850997e-08, 9.780710724162142e-08, -2.3015259586556936e-09, -1.2891637685366684e-08, -7.857579901046724e-08, -6.386713519644878e-08, -3.0283098408932045e-09, 2.6067378099880804e-08, 1.4914706003653234e-08, 1.0390564523758724e-07, -8.499497046595179e-08, 6.515175042625212e-08, -5.339404247397123e-09, -4.445658204096383e-08, -5.4616113367200354e-08, 5.333636024493741e-08, -6.871115634830422e-08, 2.0506839713254368e-08, 1.417674919832223e-09, 1.1671087792185126e-08, 2.8381370463422853e-08, 9.621833651113718e-09, 1.7176718308664554e-09, -1.7850661233384563e-09, 6.30888692776524e-10, 5.1133522476725243e-08, -6.228299934152168e-08, 1.7490140620934854e-07, 2.4738335929218427e-07, 6.603751268053498e-08, -1.588675667537348e-07, -1.8180393243245002e-07, 1.517075201501537e-07, 6.732500734074551e-07, 2.5225365222535175e-07, -9.121694836496034e-08, 3.6957096930727974e-07, 1.1288605286515706e-07, -3.1815552268656054e-07, -2.8443843743339036e-07, -5.122099237429078e-08, 1.1502639365200688e-07, 3.6027378468254984e-07, 5.536667078194977e-07, 1.5613137951789374e-07, 2.5063442166166738e-08, -3.136841068356582e-07, -1.1776619670571856e-07, 4.643213704498956e-07, 2.3238983695961402e-07, 1.1092425245170755e-07, -2.833207145000682e-07, -7.664508864912739e-08, -3.0224180888921686e-07, 6.471813248631579e-08, 4.867668626630254e-08, 8.58349143480117e-08, 2.69318545500985e-07, 2.420459374133742e-07, 7.945173258879273e-08, 2.3511858342651125e-08, 9.665548421860068e-08, -7.469528370165387e-08, -2.6659419209331393e-07, 8.743640127849841e-08, -1.0058493456661825e-07, 2.7531684178037943e-07, -8.72112964583089e-08, 4.855496545282035e-07, -1.2590252727081816e-08, -1.8668624587532366e-07, 4.986444097358882e-10, -4.053020796911402e-07, 8.687408380996803e-08, 1.15557212101706e-08, 1.2359841164991602e-08, 7.457415850644762e-08, 1.1842806518904485e-07, 8.927413017281161e-08, 9.569921266369704e-08, 2.833678649334244e-08, -3.9195764647405764e-08, 3.002728172203359e-08, 4.615605312002584e-08, 1.010435892945962e-08, -1.3537840992453467e-07, -1.969647859661507e-08, -8.649295669461553e-08, 1.2381042068397083e-07, -1.9841522337820803e-07, -2.5102628063079613e-08, 1.0028185393806568e-07, -6.067948875041688e-08, 2.519849244779757e-07, 1.280782517696929e-09, 1.447015358203187e-08, -7.131046030899862e-08, -9.479121114693408e-08, -1.926203269463685e-07, -1.1215124242786441e-08, -1.0369794160692237e-08, 2.6344872040821142e-08, 2.7237628126822517e-08, 6.603716742049886e-08, 8.689723111782071e-08, 2.5314591759868007e-08, 8.867579400188887e-09, 1.291468574210825e-08, 1.5817721159234267e-08, 1.4316169700675161e-08, -2.863739285094995e-08, -1.8002575559449359e-09, 3.601360717188359e-08, 5.1559513489512225e-08, 1.2889309100699831e-08, -2.7304507411255037e-08, -5.742815526846325e-08, 5.7937350032970715e-08, -2.696786324753898e-09, 3.810571455371677e-09, 5.868842378493854e-09, -5.1218361634998546e-08, 6.907611154970743e-09, -1.1053495210800461e-08, 1.738265364550003e-08, 6.244537094038244e-08, 3.611636844425038e-08, 2.5297872885870584e-08, 1.5687475425717177e-08, -2.9890036878722015e-08, -2.0233280270727903e-08, -6.969750084131515e-08, -9.334628823422422e-08, -2.7440257770571146e-08, 1.6369352549274303e-08, 2.230852836666062e-08, -1.453049232777096e-08, 1.6656967575928592e-08, 2.907772949970946e-08, 3.279493047596182e-08, 4.1030458672542715e-08, -5.365079268709695e-09, -8.005687129701998e-09, 1.607239405147543e-08, 7.91482648881116e-09]
    geometry_hash: "07be4b5e7995200d"
    max_error: 7.621383022550499e-06
    rms_error: 5.66044048561833e-07
    switch_max_error: 0
    test_samples: 3016
  - muscle: "mylohyoid_posterior"
    coordinates: ["jaw_opening", "condyle_translation", "hyoid_x", "hyoid_y"]
    center: [0.135, 0.0035, 0, 0]
    half_width: [0.16499999999999998, 0.0045000000000000005, 0.005, 0.005]
    degree: 6
    coefficients: [0.030409103612724198, -0.001613621194290436, -0.0022568908071948944, 0.0006784698990924472, -0.003469072470249556, 0.0009327684475740191, -0.0010286138414553783, 0.0013895990782518985, 0.00045016606224323287, 0.0003326699316313336, -0.0006645288152981812, 0.0001378229423612202, 0.00019414767422624464, 6.976400559553291e-05, 0.00010735051689085238, 2.636415782968202e-05, -9.430276339857358e-06, 4.3047096428567655e-05, 5.916283949543298e-05, -5.020664458455321e-05, 8.986985300334847e-05, -7.166293693503272e-05, -4.815390335206318e-06, 0.0001461878451207429, 3.1071390561004213e-05, -1.8532964470602751e-06, -3.074335172134607e-05, 2.6356394486464286e-06, 2.110681815877758e-05, -6.933699434913141e-05, 1.664811388574567e-05, -2.1061674446161626e-06, 1.9458593995463773e-05, 5.778229706040594e-07, 6.105738515761232e-06, -6.709271542712665e-06, 1.7718200314560002e-05, -2.1817367653296412e-05, -2.9046604566291918e-06, -1.2952016804700291e-05, 4.87012574157286e-05, 4.036307785866019e-06, -1.4166452523723191e-05, -4.367567993223665e-06, 9.662275198626828e-09, 4.210103961468805e-06, -2.2571809786071092e-05, -1.0171560583579585e-05, 2.0538282685918767e-05, 2.349786312402295e-05, 1.818557304021611e-06, -4.297695753169246e-06, -5.130486768698851e-06, 2.001644180050303e-06, 1.3094038307333243e-06, -2.2674666590003425e-07, 2.279539977904237e-06, -5.873409990571153e-09, -2.3924101364653545e-06, -4.713248677877304e-06, -4.263845446688537e-07, 1.4206316948896887e-06, 3.954131002943073e-06, -2.1135744508608775e-06, 1.1991816882208303e-06, -2.1973850463582598e-07, -5.837589566546171e-07, 3.05585022858545e-07, -2.8931421377716895e-07, 2.4714174064524676e-07, -5.670308820212594e-07, 5.884867644562794e-07, -1.7260619085396917e-06, -1.7867725338076681e-06, 7.084980826560991e-07, -5.921112185622708e-07, 3.6433566904389396e-06, -7.708837337746803e-07, -6.245908674496738e-06, -9.259217220916832e-07, -6.96570214839971e-07, 3.7793309159875256e-06, -2.36365294699911e-06, -2.2940298845402405e-06, 1.1964751693486e-05, 3.720236319998053e-07, 2.386503341077092e-09, -4.176309350058311e-06, -1.6295629632563544e-06, -3.6875398796318263e-07, 3.5187417593593545e-07, -2.201115988772728e-06, 6.142778368929098e-07, 2.7539494086163e-06, -4.6693422744239215e-06, -3.216452924343288e-07, -1.3452296019687401e-06, 5.3991015397228455e-06, 1.0710358069169647e-06, 3.782502121077988e-07, 9.249664477367218e-08, -1.2509177294084903e-06, -6.597026238448152e-07, -4.968984335014714e-07, -1.761138526163693e-08, -9.168666000258641e-09, 1.9661684687603934e-07, -2.811078374792997e-08, -3.40370246476025e-07, 5.108242624420788e-07, -1.0582952757864646e-07, 2.7700759562228506e-07, -5.664077627476054e-07, 7.919519014586998e-08, -5.310818565601464e-08, -1.082734566474129e-07, 3.8457168358122874e-07, 3.187613035108908e-08, 3.5449983053102045e-08, 4.5719306373986095e-08, 1.1657419231539647e-08, -6.784265814156071e-08, -2.7011731966584677e-08, -4.3955771752628574e-08, -2.8071354900525014e-08, 4.042354361538356e-09, 8.438392120235877e-08, -3.838734797678534e-07, 4.3129943907586274e-07, -5.6927830697055637e-08, 4.602680772392435e-07, -1.8344090490678068e-06, -1.0257253074472029e-07, 4.877822719298172e-07, -1.3796667028180392e-07, -1.1774540587642907e-07, -2.511884502838514e-07, 1.5881973406455575e-06, 4.2882570890946987e-07, -1.6151203895051812e-06, -1.086592594172969e-06, 6.126766376937162e-08, 3.319694783540031e-07, 5.919942912982705e-08, -3.8580105646780173e-07, -9.36915450427814e-08, 7.886491805285866e-08, -6.231158323199869e-07, -2.4690736502535747e-07, 9.248375361152398e-07, 1.7004061269534402e-06, 2.633084012721594e-09, -6.667553678853488e-07, -1.3130175466911339e-06, 4.2242470006510676e-07, -2.4596719429498996e-08, 9.341354873202665e-08, 1.3282221674445756e-07, -2.3506512843117946e-07, -1.610854967019318e-07, -3.1068932300273646e-08, -1.4327430914135933e-08, 1.0331943291604224e-07, 7.91610960896023e-08, -1.823924407671141e-07, -7.249226187017718e-07, -1.2043841201362116e-08, 2.042540988888692e-07, 1.063136532889944e-06, -1.114268774688903e-07, 3.2471188347918274e-08, -1.4214784087221784e-07, -6.134975114763532e-07, 2.571163839150737e-07, -8.574085460737041e-08, 3.750481878260072e-09, 3.490790871486666e-08, 7.994006138532287e-08, -8.700215958108122e-08, -2.761364522664799e-08, -5.97440551905303e-08, -1.4143183213073633e-08, 4.6974462766096325e-09, -1.8479111140441982e-08, 1.553055109345507e-08, 1.769836307032125e-09, 2.976962960785352e-08, 1.255934153875421e-08, -5.357016073163821e-09, -1.043613954713957e-07, 2.880151022586149e-08, 3.070935583547995e-09, -1.0506671828199442e-09, 7.669525407744513e-08, -3.565862569001237e-08, 4.8525372963296305e-08, -1.0772227268969956e-09, -1.9537565684692296e-08, -4.2794458371375124e-08, 2.5201847409029464e-08, -4.265944501335974e-08, 9.524674799981206e-09, 1.0140893067154647e-08, 1.6658083783994273e-08, 1.1829553816764507e-08, 3.240627328119016e-09, 6.878075524607337e-09, -5.92060699064743e-09, 6.914988131466938e-10, -1.6149183684195734e-08]
    geometry_hash: "bf991264130abde1"
    max_error: 5.587657147067271e-06
    rms_error: 3.60590547550815e-07
    switch_max_error: 0
    test_samples: 3016
  - muscle: "geniohyoid"
    coordinates: ["jaw_opening", "condyle_translation", "hyoid_x", "hyoid_y"]
    center: [0.135, 0.0035, 0, 0]
    half_width: [0.16499999999999998, 0.0045000000000000005, 0.005, 0.005]
    degree: 8
    coefficients: [0.02991491089658235, -0.010872638769949981, 0.004549246059541641, -0.004737909191856117, 0.0006303301274618127, 0.0005375365264565921, 0.0005542154623910782, 0.00030998664924321924, 0.0018104181054876402, 6.837546266716176e-06, -2.7996945091964094e-05, 0.00024850738134936845, 2.6929609863553354e-05, 0.00015262398562984847, 0.00020575316736150126, 0.00011647315982166063, -8.291676505944688e-05, 0.00021130063086577847, 0.000249181616948182, -0.00011405176081464393, 2.3595313320715225e-05, -0.00021710725418638848, 3.695914752150809e-05, 0.0003478839211032084, 5.1751563405285966e-05, -7.853659910636912e-06, 2.385909238967281e-07, -5.5908809814057304e-05, -7.596737644258544e-06, -2.5571303033165307e-06, -3.7065517768720854e-05, 2.674831415272113e-06, 1.512324603876362e-05, 2.687074056006702e-05, -5.056650611208878e-06, 1.9259007922365214e-05, -3.843524156307681e-05, 5.402446112265961e-05, 2.570434528567812e-05, -1.1261513797976483e-05, -4.565690994817772e-05, -0.0001034157978471341, 2.3631065010712848e-05, 8.96206272774023e-05, -1.4157193811494164e-05, 7.974301379051722e-06, -1.892545741065732e-05, -1.3459195897734698e-07, -7.789215666342257e-06, -9.873322690650508e-05, -2.8482016013407017e-05, 3.9370226845969485e-06, 3.0468910565400086e-05, 3.7065414694763425e-06, -9.920585170961415e-06, 1.2613769103971835e-06, -7.919269481725208e-07, 5.6049666852549746e-06, 6.167700089347879e-07, -5.561609173968166e-06, 4.65511625594072e-06, -1.2204354599276402e-06, -4.57277700589026e-06, -9.35491459342309e-06, 1.9887452123553335e-06, 2.1859834033915586e-07, 1.1436486064832506e-06, 5.643062466841777e-07, -2.8263006669986155e-06, -1.1401162067325992e-07, 2.6911449604171696e-06, -1.0645279882624408e-05, 1.103195679623533e-05, -2.3921390521572967e-06, 2.6241479731120805e-06, -2.4677225406356382e-05, -2.133711740876932e-05, 8.02846430283631e-06, 7.720562432696779e-06, -9.641477649211092e-06, 2.8568605882018123e-06, -9.293869787692888e-07, 1.569568253765166e-05, -9.12937797849992e-06, -5.2386443261399695e-05, 3.149977023757213e-06, 2.5005283401310465e-06, 9.205790767676358e-06, -1.2840784985256012e-05, -3.5257407189900363e-06, -1.0772337313206355e-07, 2.4497956923129713e-06, 2.815629689140138e-06, -3.572996738378321e-07, 8.86281052444115e-06, 7.140864451332837e-06, -1.7680358772085246e-06, -1.4239934498146174e-05, -5.922465093258124e-06, 5.134015192281333e-06, 3.7990092637873086e-07, 2.1401696932134704e-06, -2.116941570020729e-06, -5.150769814825411e-06, 2.3042810895333238e-07, -1.29555632352326e-07, 2.2343301897201033e-07, -5.388167386234462e-07, -8.094284838777882e-08, 1.0522607522345053e-06, -5.738007391391863e-07, 1.6725711551419825e-07, 4.968004785029166e-07, 1.8976443164818922e-06, -3.181989747682603e-07, -1.3198707483429691e-07, -6.058365830303496e-07, -8.320820435111858e-08, 1.7521079486334298e-06, 8.197365572721165e-09, 1.6028203188750564e-08, 4.903587006638933e-08, -2.1569950102115335e-07, -4.408837426043987e-07, 1.2429283101432384e-07, 4.403007917325209e-08, 2.393336542882913e-07, -2.1261749604955082e-06, 1.6486257629665794e-06, -2.304221437823383e-06, 1.8186792987091583e-06, -7.5683859607492135e-06, -3.033373931700226e-07, 1.8482532018360858e-06, -4.067834424584145e-06, -2.9880960407765414e-06, 2.252254434159902e-07, 2.966545952215446e-06, 6.3967122956997935e-06, -4.798463336087701e-06, -1.0495413472402545e-05, 6.20230875085914e-06, 9.52079120449653e-07, -3.2733810351539813e-07, -7.757388488343007e-06, -3.1810144268560897e-07, -3.6111106895059415e-07, 1.026004020702679e-06, -1.670243114748899e-06, 7.505374194017069e-07, 1.1221240619903398e-05, 1.0462757394124443e-06, -1.3494845366890767e-06, -7.360953326210658e-06, 6.338569029734112e-06, 2.783975017079193e-06, 1.8365765196127e-07, 4.7589484132605463e-07, -3.20778747285983e-06, -1.8417542498020911e-06, 4.2294157856516914e-07, -8.894555822522374e-08, -8.379429732561934e-08, -6.5077864080587e-07, 1.3525016195266444e-07, -1.5756105559217598e-07, -1.3181364051633075e-06, 1.9123368387945633e-07, 2.4338062047329397e-06, 2.709526525611232e-06, -1.0504922846961735e-06, -1.560501344117633e-07, -1.343769738102264e-06, 1.0677099215589878e-06, 3.669044080490439e-06, -1.2199271034863257e-07, -3.1423915478658146e-08, 3.473466211229927e-08, -6.049757415473653e-07, -7.450395847184252e-07, 4.1372104067022693e-07, 9.15777505666461e-08, 4.446946148289298e-08, -5.9282930888974994e-08, 6.286925657655986e-08, 4.705110231017729e-08, -1.5912211482542136e-07, 7.838523020340597e-08, 2.325348666628747e-09, -8.66646956431086e-08, -3.5865321468454366e-07, 8.989009017163832e-08, -7.2769669713778566e-09, 1.1401318514127745e-07, 5.110577719655159e-08, -4.783887461018341e-07, -4.036204890603472e-08, 1.869998912164183e-08, 9.336140501118454e-09, 2.133052876411061e-07, 3.732099529364622e-07, -9.594548687600647e-08, -7.941364632431847e-08, -2.915194795942109e-08, -3.1074642220650234e-08, -5.944106925397967e-08, -5.8293847203839935e-08, 8.05781829358382e-08, 8.910548879742874e-08, 1.5204018025916522e-08, -7.478248109751897e-09, -3.035225551465434e-07, 1.0343782516998068e-07, -7.641776414360499e-07, 5.555312995803843e-07, -1.5936321385479467e-06, 1.610423058327814e-06, 2.793913860265371e-07, -2.4747808321738323e-06, -5.07639437595777e-07, -1.886693320095028e-07, 1.6042787551274822e-06, 1.014529319046882e-06, -1.5620741401415956e-06, 1.6206299112775483e-06, 2.743740701354681e-06, 2.4697438068063576e-07, -1.4520040305799866e-06, -2.4104133108354e-06, 3.1710759697357e-07, -1.1148785562893823e-07, -9.899679811252399e-08, -1.356440882347685e-06, 8.319523306413913e-07, 4.323234415828521e-06, -1.0633686104876804e-06, -7.006047959597183e-07, -9.065186116562813e-07, 6.142877363549127e-06, 5.703464400760858e-07, 1.1281588124836684e-07, -3.285615735400173e-07, -1.8051654476792726e-06, 1.0980353022891865e-07, 2.424524300527861e-07, 9.963259739363831e-09, -1.9598870683064732e-07, 6.50240360065839e-08, 3.576081698956561e-08, -1.7713390687614042e-06, -5.068796529479505e-07, 2.2323430465315602e-07, 2.151949971434003e-06, -4.6194415946075105e-07, -7.92627055746678e-07, -1.4327455240083492e-07, -5.641431326004101e-07, 2.3438035890038867e-06, 1.8616419971515504e-06, -3.131202742433403e-07, 5.315714757824887e-09, -9.528771960412923e-09, -5.571664055957782e-07, -1.721605861748715e-07, 4.1751217956650887e-07, 1.3995249652260076e-08, 6.759315435954768e-08, -3.763810010190024e-08, 1.3942999491203328e-07, 7.798595595391662e-09, -1.9246683557814208e-07, 1.6620399071404196e-07, -1.552656688214443e-08, -3.364678093063167e-07, -6.962140456946439e-07, 1.4665786205981878e-07, -3.229638975111177e-08, 3.0907966317614406e-07, -4.2320737955122886e-08, -9.690462789687352e-07, 1.5811274653596837e-08, 1.7044876650151754e-08, -2.832561182998056e-08, 4.784894079266511e-07, 6.863307100475482e-07, -3.6445838140570874e-07, -8.899900987891784e-08, -2.1917527821790333e-08, 2.0774718575316483e-08, -7.672988756806464e-08, -6.359918398381572e-08, 1.5151828724280771e-07, 4.3604362070522164e-08, 1.0336188597346712e-08, -1.137920058795219e-08, 4.793067845631939e-08, 7.479291632748754e-09, -1.7836187424869465e-08, 4.37113514569955e-08, 2.8079142073680317e-08, 7.640070905420437e-09, 9.719805455154095e-09, 3.300094407288077e-08, 4.146824124797093e-09, 2.6943661345884194e-08, -3.68040070606946e-08, -2.1426453775875752e-08, 1.0393734521412708e-07, 8.850192477771693e-09, -8.753026345531672e-10, -3.039628969358667e-08, -8.066911520183997e-08, -1.546335305992083e-07, 7.982444971180479e-08, 3.283104099537393e-08, 1.4650376778860557e-08, 6.901168307210176e-09, 6.596381083306707e-08, 7.017122143033372e-08, -8.549248256538599e-08, -4.947891554031609e-08, -8.146770534581423e-09, 1.4057017643662069e-09, 7.820674840288227e-10, 1.8750076398501662e-08, -1.575532307589836e-08, 2.7744793619554528e-08, 1.5643860286773e-08, 5.9274926649585685e-09, -2.983949670132778e-08, -3.047315981686711e-08, -1.3715837692082321e-08, -6.268479455337238e-08, -1.534672737888379e-07, 1.279525043867045e-07, -2.0719137446145765e-07, 7.338116091534323e-07, -1.971555056748798e-08, -8.172614063042505e-07, 4.202158735080259e-08, -1.2460713323107017e-07, 5.41703850627162e-07, -2.327936268192444e-07, -3.2501545681314323e-07, 2.10880090735157e-06, 6.565778218931086e-07, 6.568114685994569e-09, -7.722575862224308e-07, -3.1513241445612995e-07, 2.266038627095515e-07, -1.227990250949374e-08, -2.2768261700350807e-07, -4.118055582884139e-07, 4.287652918345471e-07, 4.402498898654076e-07, -7.91138793395033e-07, -2.3130641881756867e-07, 1.0060129086680231e-06, 2.6180413425609645e-06, -2.041897082709183e-07, 3.278715686930378e-08, -3.616401614859083e-07, -5.059349743035585e-07, 4.84179580394362e-07, 1.0852691458844804e-07, 5.3350703401643397e-08, -6.688363502862998e-08, 2.2665899092815314e-07, -7.248335243684038e-08, -1.2058576902607576e-06, 7.179159182540252e-08, 1.4470721793773757e-07, 7.415963171096221e-07, -1.4480969895677329e-06, -2.782341516619447e-07, -4.1075560860495036e-08, 1.8329796934961928e-07, 1.7160300084037586e-06, 1.4934668976655394e-07, -2.2992860277238897e-07, -1.6675487906176326e-08, -8.041073673493354e-08, -2.5116818456553994e-07, 1.5443457716060906e-07, 2.4833135835602315e-07, -1.1420830545478712e-08, 5.679169054975982e-08, 2.983191468465684e-08, 3.3182787475140625e-08, -1.6768123419265703e-08, 2.1274585088887537e-07, 9.513774528205626e-08, 2.4061151238414e-08, -4.4747743858072124e-07, -1.7682483793509636e-07, 1.634247162853774e-07, -2.9057852282266454e-08, 2.0690087821314222e-07, -4.718216064307424e-07, -6.726098165421073e-07, 3.8161121968891715e-08, 5.751587842727928e-08, 5.269261092485769e-08, 5.079045806054588e-07, 2.8857132650242886e-07, -3.924749070789569e-07, -1.9679601622440126e-08, -2.1032903643678924e-08, -2.2413267614554216e-09, -6.384850644545992e-08, 2.9442628117306428e-08, 1.4601726957064504e-07, -6.369588477203786e-09, 1.1692789170982029e-08, -4.8535426830208604e-08, 6.712745101965748e-08, 1.2728058378947772e-08, -2.297519449124227e-08, 6.335747437059828e-08, -9.029178322791928e-09, 2.1281922996650048e-08, 3.685860405724139e-08, 1.3139754921639723e-07, -2.1319134697260512e-08, 1.056274204638125e-07, -2.71531117984998e-08, -8.466068158674888e-08, 2.8359100726168804e-07, 1.89736401476522e-08, -3.736884677192895e-08, -8.12052856283744e-08, -1.337883645084698e-07, -2.7047254389632844e-07, 2.7846944680631406e-08, 2.3270887234520346e-08, 8.116487406246559e-08, 6.615263958226623e-08, 1.0263655508797141e-07, 8.556415167390594e-08, -1.44822977211284e-07, -1.343305844881686e-07, -7.863944631562783e-08, -4.1267825631016547e-08, -2.4181488644210714e-09, -2.8936890047600106e-08, -6.761112976764325e-09, 3.1998560147637134e-08, 7.864419647037059e-08, 4.255467511964694e-08, -1.6770112858939294e-07, -8.352023756067788e-09, -4.023355029572941e-08, -1.3782289236060056e-08, 9.339556519852913e-09, 1.147731160737328e-09, -1.0256272573871888e-09, -1.9152972860364128e-08, -5.675855365100656e-09, -1.2825003364298221e-08, 7.809950528546652e-09, -1.752633199456173e-09, 1.726242748906087e-08, 2.3199557292963018e-08, -4.986016331142283e-08, 2.2027992835297456e-08, 3.004560409358751e-08, -3.952199879317063e-09, 5.662147268025281e-08, 8.424977439124587e-08, 2.27428964445486e-08, -4.4712840860787134e-08, -2.206087991070315e-08, -6.074693485494915e-08, -7.603377200520942e-08, -3.6924682663834265e-08, 7.562145491019573e-09, 9.061494168797868e-08, -1.2224628815937014e-08, 4.651518292777172e-08, -1.0934222642040727e-08, 1.8497454230089763e-08, 1.7070066865371033e-08, -1.6257169795274518e-09, -9.607225470193993e-08, -3.509388720055246e-08, 1.2357491025731314e-07, -2.2216987785732427e-08, 7.252399186134948e-09, 5.537861813141199e-09, -2.058140043215526e-08, -1.828986765787093e-08, 5.304699259090821e-08, 5.129867925997927e-08, -1.2932753637953568e-07, -8.599417090847591e-10]
    geometry_hash: "65c9045e11de2f77"
    max_error: 5.2870831818326025e-06
    rms_error: 4.840360153829159e-07
    switch_max_error: 0
    test_samples: 3016
  - muscle: "digastric_posterior"
    coordinates: ["hyoid_x", "hyoid_y"]
    center: [0, 0]
    half_width: [0.005, 0.005]
    degree: 2
    coefficients: [0.08703943377998812, 0.002665317209650844, -0.003663150829524494, 5.1399015396511154e-05, 0.00011212536496174815, 3.323521077547313e-05]
    geometry_hash: "a8b7f95840f1b5ae"
    max_error: 2.375906393195515e-06
    rms_error: 8.690920326227508e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "stylohyoid"
    coordinates: ["hyoid_x", "hyoid_y"]
    center: [0, 0]
    half_width: [0.005, 0.005]
    degree: 2
    coefficients: [0.07311867352372149, 0.0026558582692989383, -0.003878915448300723, 6.13562967294992e-05, 0.00014082464138536908, 3.3970993049946393e-05]
    geometry_hash: "ebb73ee03f94046b"
    max_error: 3.891877297920732e-06
    rms_error: 1.335188043876389e-06
    switch_max_error: 0
    test_samples: 3004
  - muscle: "thyrohyoid"
    coordinates: ["hyoid_x", "hyoid_y"]
    center: [0, 0]
    half_width: [0.005, 0.005]
    degree: 4
    coefficients: [0.019597289882407738, 0.003170549091311999, 0.0038214991190961573, 0.00018822289950208652, -0.0006183403855284079, 0.00012817237348053116, -1.5704478584320436e-05, 1.377553333230904e-05, 3.9961627937918235e-05, -1.2302367664180183e-05, 9.713776005810392e-07, 4.914198154038183e-06, -8.366214581957476e-06, 1.4315612215713453e-08, 1.0522643365412344e-06]
    geometry_hash: "18aa9aeee5bfeca1"
    max_error: 2.4081345882890487e-06
    rms_error: 6.737985115183661e-07
    switch_max_error: 0
    test_samples: 3004
  - muscle: "sternohyoid"
    coordinates: ["hyoid_x", "hyoid_y"]
    center: [0, 0]
    half_width: [0.005, 0.005]
    degree: 2
    coefficients: [0.08515964449510754, 0.0004121042646604246, 0.004964217381847948, 7.303161892862681e-05, -2.400271524625316e-05, 1.067878822814151e-06]
    geometry_hash: "40e7c4dbc8012392"
    max_error: 4.800678760200072e-06
    rms_error: 1.7008034091391458e-06
    switch_max_error: 0
    test_samples: 3004
  - muscle: "omohyoid"
    coordinates: ["hyoid_x", "hyoid_y"]
    center: [0, 0]
    half_width: [0.005, 0.005]
    degree: 3
    coefficients: [0.048066976463146234, 0.001248777592056897, 0.004818415696414935, 0.00012243221048624902, -0.0001251754547292293, 9.168142820653642e-06, -1.6190372776840273e-06, -1.0676122861079618e-05, 6.03380410843441e-06, -4.550581091909091e-07]
    geometry_hash: "5589ee563f44b59a"
    max_error: 8.047873443356446e-07
    rms_error: 2.660004631703885e-07
    switch_max_error: 0
    test_samples: 3004

#pragma once
/// \file gait_template.hpp
/// A kinematic template of a symmetric half gait cycle, the generated (never measured) initial
/// guess of the walk tasks (`dynopt walk template TASK.yaml -o GUESS.sto`, app/cmd_walk.cpp).
///
/// **Joint patterns** (functions of the stride phase \f$\varphi \in [0, 1)\f$ from right heel
/// strike; the left leg is the right one half a stride later, \f$\varphi + 1/2\f$), round
/// numbers chosen to look like walking, not fitted to any recording (deg):
///  - hip flexion \f$10 + 25\cos 2\pi\varphi\f$;
///  - knee flexion \f$5 + 15\,b(\varphi; 0.15, 0.12) + 55\,b(\varphi; 0.72, 0.16)\f$ with the
///    periodic bump \f$b(\varphi; c, w) = \exp(-(d(\varphi, c)/w)^2)\f$, \f$d\f$ the periodic
///    distance (knee_angle = -knee flexion: the OpenSim knee angle is negative in flexion);
///  - ankle (dorsiflexion positive) \f$5\sin 2\pi\varphi - 15\,b(\varphi; 0.62, 0.08)\f$;
///  - every other coordinate 0 (pelvis tilt, lumbar, 3-D rotations, subtalar, mtp).
///
/// **Pelvis.** Forward position \f$x = v\,t\f$ (`speed`); height per row such that the
/// total vertical ground force equals `support_fraction` times the body weight (its mean over
/// a walking cycle; the body always stands on a foot), or, with `support_fraction` 0, such
/// that the lowest contact sphere of both feet is `penetration` below the ground. Speeds
/// \f$\dot q\f$: exact derivatives of the patterns; of the pelvis height, periodic central
/// differences over the half cycle (its height repeats after T by the symmetry).
///
/// **Muscles.** Activations, excitations and normalised tendon forces constant at
/// `activation`; reserve and other controls 0.
#include "engine/io/trajectory.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::tasks {

struct GaitTemplateOptions {
  double speed = 1.3;          ///< m/s
  double half_cycle = 0.55;    ///< s (right heel strike to left heel strike)
  int rows = 56;               ///< rows over [0, half_cycle], >= 3
  double penetration = 1e-3;   ///< m (support_fraction 0 only)
  double support_fraction = 1.0;  ///< vertical ground force / body weight (0: use penetration)
  double activation = 0.05;    ///< activations, excitations, tendon forces (normalised)
};

/// The template for the setup's plant (every state and control named). \throws InputError
/// when the model lacks q/pelvis_tx, q/pelvis_ty or contact spheres, or options are invalid
Trajectory gaitTemplate(const MusculoskeletalSetup& setup, const GaitTemplateOptions& options);

}  // namespace dynopt::tasks

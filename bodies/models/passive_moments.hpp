#pragma once
/// \file passive_moments.hpp
/// Published passive joint moments (ligaments, joint capsules and other non-muscle tissue)
/// written as model-file `coordinate_limits` entries.
///
/// **anderson1999**: Anderson (1999, PhD thesis, University of Texas at Austin, table G.2 and
/// eq. 4.4), the passive moments of the Anderson & Pandy jumping and walking model, in the form
/// and OpenSim coordinate conventions tabulated by Falisse et al. (2019, J R Soc Interface
/// 16:20190402; code antoinefalisse/3dpredictsim):
/// \f[ M(q) = k_1 e^{k_2 (q - \theta_2)} + k_3 e^{k_4 (q - \theta_1)} - d\,\dot q \f]
/// (N m) with \f$k_1 < 0 < k_2\f$ (upper limit \f$\theta_2\f$) and \f$k_4 < 0 < k_3\f$ (lower
/// limit \f$\theta_1\f$), damping d = 0.1 N m s/rad (Falisse et al. 2019). The metatarsophalangeal
/// joint also gets the linear spring of Falisse et al. (2022, PLoS ONE 17:e0256311), 25 N m/rad
/// about 0 with 2 N m s/rad damping: the thesis' toe moment alone leaves the toes free between
/// 0 and 65 degrees of dorsiflexion, so the toe contact would bend them up instead of loading.
///
/// Each side of the two-sided law is one `coordinate_limits` entry (the model file's law is
/// \f$K (e^{(l - q)/s} - e^{(q - u)/s})\f$ per entry): the upper side as {limit_upper =
/// \f$\theta_2\f$, limit_stiffness = \f$-k_1\f$, limit_scale = \f$1/k_2\f$}, the lower side as
/// {limit_lower = \f$\theta_1\f$, limit_stiffness = \f$k_3\f$, limit_scale = \f$-1/k_4\f$}.
#include <string>
#include <vector>

#include "bodies/models/model_description.hpp"

namespace dynopt::bodies {

/// Names of the passive-moment sets (`dynopt import-osim --passive-moments NAME`).
std::vector<std::string> passiveMomentSets();

/// Adds the set's entries to `model.coordinate_limits` for every coordinate of the model that
/// the set covers (hip flexion / adduction / rotation, knee, ankle, subtalar, mtp and the three
/// lumbar coordinates, matched by the OpenSim Gait2354 names with or without the _r / _l
/// suffix) and returns the provenance note for the model file, listing the coordinates covered.
/// \throws InputError for an unknown set or a model without any covered coordinate
std::string addPassiveJointMoments(ModelDescription& model, const std::string& set);

}  // namespace dynopt::bodies

/// \file musculoskeletal_plant.cpp
/// The musculoskeletal plant: building its Core (model data and variable layout) from a model
/// description, its variables, and the Plant interface over the point functions of
/// musculoskeletal_dynamics.cpp, musculoskeletal_implicit.cpp and musculoskeletal_outputs.cpp.
#include "bodies/models/musculoskeletal_plant.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "bodies/models/musculoskeletal_core.hpp"
#include "bodies/models/surrogate_path_model.hpp"
#include "engine/core/names.hpp"

namespace dynopt::bodies {

namespace {
VariableInfo var(std::string name, std::string unit, double lo, double hi, double scale) {
  VariableInfo v;
  v.name = std::move(name);
  v.unit = std::move(unit);
  v.bounds = {lo, hi};
  v.scale = scale;
  return v;
}
}  // namespace

void MusclePathModel::lengthGradientHessian(const double* q, double& length, double* grad,
                                            double* hess) const {
  const int k = static_cast<int>(spannedCoordinates().size());
  Dual qd[detail::kMaxSpan], L, g[detail::kMaxSpan];
  for (int cst = 0; cst == 0 || cst < k; cst += kChunk) {
    const int nd = detail::seedChunk(q, k, cst, qd);
    lengthAndGradient(qd, L, g);
    length = L.value();
    for (int j = 0; j < k; ++j) {
      grad[j] = g[j].value();
      for (int d = 0; d < nd; ++d) hess[j * k + cst + d] = g[j].derivatives()(d);
    }
  }
}

MusculoskeletalPlant::~MusculoskeletalPlant() = default;

MusculoskeletalPlant::MusculoskeletalPlant(const ModelDescription& model,
                                           std::vector<MusclePathPtr> paths,
                                           const MusculoskeletalPlantOptions& opt) {
  auto c = std::make_shared<Core>();
  c->skel = model.buildSkeleton();
  c->nq = c->skel.numCoordinates();
  c->nm = static_cast<int>(model.muscles.size());
  c->nc = static_cast<int>(model.contacts.size());
  c->implicit = opt.implicit_multibody;
  c->residual_scale = opt.implicit_residual_scale;
  c->coord_names = c->skel.coordinateNames();
  for (int b = 0; b < c->skel.numBodies(); ++b) c->body_names.push_back(c->skel.body(b).spec.name);
  if (static_cast<int>(paths.size()) != c->nm)
    throw InputError("musculoskeletal plant: " + std::to_string(paths.size()) +
                     " muscle paths for " + std::to_string(c->nm) + " muscles");
  // passive_scaling: the matched muscles' passive force times the factor (a glob that matches
  // no muscle is an error, as in rigid_tendons)
  std::vector<char> scaled(c->nm, 0);
  for (size_t k = 0; k < opt.passive_scaling.muscles.size(); ++k) {
    const std::string& pat = opt.passive_scaling.muscles[k];
    bool any = false;
    std::vector<std::string> names;
    for (int m = 0; m < c->nm; ++m) {
      names.push_back(model.muscles[m].name);
      if (globMatch(pat, model.muscles[m].name)) scaled[m] = 1, any = true;
    }
    if (!any)
      throw InputError("passive_scaling.muscles[" + std::to_string(k) + "]: no muscle matches '" +
                       pat + "'" + didYouMean(pat, names));
  }
  for (int m = 0; m < c->nm; ++m) {
    const auto& ms = model.muscles[m];
    c->muscle_names.push_back(ms.name);
    HillMuscleParameters hp = ms.parameters;
    if (scaled[m]) hp.passive_force_scale *= opt.passive_scaling.factor;
    c->muscles.emplace_back(hp);
    if (paths[m]->spannedCoordinates().size() > detail::kMaxSpan)
      throw InputError("muscle '" + ms.name + "' spans more than " +
                       std::to_string(detail::kMaxSpan) + " coordinates");
    c->met.push_back(MetabolicMuscleParameters::fromMuscle(
        ms.parameters, ms.slow_twitch_fraction, ms.specific_tension,
        model.metabolics.muscle_density));
  }
  c->paths = std::move(paths);
  c->in_path_group.assign(c->nm, 0);
  for (int m = 0; m < c->nm; ++m) {
    const auto* sp = dynamic_cast<const SurrogatePathModel*>(c->paths[m].get());
    if (!sp) continue;
    const PathSurrogate* s = &sp->surrogate();
    auto it = std::find_if(c->path_groups.begin(), c->path_groups.end(), [&](const auto& G) {
      return G.surrogates.size() < 64 && G.surrogates[0]->sameBox(*s);
    });
    if (it == c->path_groups.end()) it = c->path_groups.insert(it, Core::PathGroup{});
    it->muscles.push_back(m);
    it->surrogates.push_back(s);
    c->in_path_group[m] = 1;
  }
  c->rigid.assign(c->nm, 0);
  c->ft_slot.assign(c->nm, -1);
  for (size_t k = 0; k < opt.rigid_tendons.size(); ++k) {
    const std::string& pat = opt.rigid_tendons[k];
    bool any = false;
    for (int m = 0; m < c->nm; ++m)
      if (globMatch(pat, c->muscle_names[m])) c->rigid[m] = 1, any = true;
    if (!any)  // "rigid_tendons[k]: " prefix: the task reader reports it at that key
      throw InputError("rigid_tendons[" + std::to_string(k) + "]: no muscle matches '" + pat +
                       "'" + didYouMean(pat, c->muscle_names));
  }
  for (int m = 0; m < c->nm; ++m)
    if (!c->rigid[m]) c->ft_slot[m] = c->ne++;
  c->muscle_row.assign(1, 0);
  for (int m = 0; m < c->nm; ++m)
    c->muscle_row.push_back(
        c->muscle_row.back() +
        (c->rigid[m] ? 0 : 2 + 2 * static_cast<int>(c->paths[m]->spannedCoordinates().size())));
  std::map<std::string, int> group_index;
  for (const auto& cs : model.contacts) {
    auto params = cs.parameters;
    if (opt.contact_smoothing > 0.0) params.penetration_smoothing = opt.contact_smoothing;
    c->contacts.emplace_back(params);
    c->contact_body.push_back(c->skel.bodyIndex(cs.body));
    c->contact_loc.push_back(cs.location);
    c->contact_names.push_back(cs.name);
    std::string g = cs.body;
    if (g.size() > 2 && g.compare(g.size() - 2, 2, "_r") == 0) g = "right";
    else if (g.size() > 2 && g.compare(g.size() - 2, 2, "_l") == 0) g = "left";
    if (!group_index.count(g)) {
      group_index[g] = static_cast<int>(c->groups.size());
      c->groups.push_back(g);
    }
    c->contact_group.push_back(group_index[g]);
  }
  for (const auto& mk : model.markers) {
    c->marker_names.push_back(mk.name);
    c->marker_body.push_back(c->skel.bodyIndex(mk.body));
    c->marker_loc.push_back(mk.location);
  }
  for (const auto& l : model.coordinate_limits)
    c->limits.push_back({c->skel.coordinateIndex(l.coordinate), l});
  for (int j = 0; j < c->nq; ++j)
    for (const auto& pat : opt.reserve_coordinates)
      if (globMatch(pat, c->coord_names[j])) {
        c->reserve_coord.push_back(j);
        break;
      }
  c->nr = static_cast<int>(c->reserve_coord.size());
  c->reserve_scale = opt.reserve_optimal_force;
  const MetabolicModel mm = opt.metabolic_model != MetabolicModel::ModelFile
                                ? opt.metabolic_model
                                : metabolicModelNamed(model.metabolics.model);
  c->umberger = mm == MetabolicModel::Umberger2003;
  if (opt.metabolic_velocity_smoothing > 0.0 || opt.metabolic_power_smoothing > 0.0) {
    if (c->umberger)
      throw InputError("metabolic_velocity_smoothing: the metabolic smoothing options are "
                       "for bhargava2004 (the model uses umberger2003)");
    Bhargava2004Parameters bp = c->bhargava.parameters();
    if (opt.metabolic_velocity_smoothing > 0.0)
      bp.velocity_smoothing = opt.metabolic_velocity_smoothing;
    if (opt.metabolic_power_smoothing > 0.0) bp.power_smoothing = opt.metabolic_power_smoothing;
    c->bhargava = Bhargava2004Metabolics(bp);
  }
  c->basal = model.metabolics.basal_rate * c->skel.totalMass();

  // variables
  for (int j = 0; j < c->nq; ++j) {
    const auto& co = c->skel.coordinate(j);
    VariableInfo v = var("q/" + co.name, "rad|m", co.min_value, co.max_value, 1.0);
    v.guess = co.default_value;
    states_.push_back(v);
  }
  for (int j = 0; j < c->nq; ++j)
    states_.push_back(var("v/" + c->coord_names[j], "rad/s|m/s", -50.0, 50.0, 10.0));
  for (int m = 0; m < c->nm; ++m)
    states_.push_back(var("a/" + c->muscle_names[m], "-", opt.min_excitation, 1.0, 1.0));
  for (int m = 0; m < c->nm; ++m)
    if (!c->rigid[m]) states_.push_back(var("ft/" + c->muscle_names[m], "-", 0.0, 5.0, 1.0));
  for (int m = 0; m < c->nm; ++m)
    controls_.push_back(var("e/" + c->muscle_names[m], "-", opt.min_excitation, 1.0, 1.0));
  for (int k = 0; k < c->nr; ++k)
    controls_.push_back(var("tau/" + c->coord_names[c->reserve_coord[k]], "-",
                            -opt.reserve_bound, opt.reserve_bound, 1.0));
  if (c->implicit)
    for (int j = 0; j < c->nq; ++j)
      controls_.push_back(var("qdd/" + c->coord_names[j], "rad/s^2|m/s^2",
                              -opt.acceleration_bound, opt.acceleration_bound, 100.0));
  core_ = c;
  dynamics_ = detail::makeDynamics(c);
  detail::listOutputs(*c, output_names_, output_units_);
}

const SkeletonModel& MusculoskeletalPlant::skeleton() const { return core_->skel; }
int MusculoskeletalPlant::numCoordinates() const { return core_->nq; }
int MusculoskeletalPlant::numMuscles() const { return core_->nm; }
int MusculoskeletalPlant::numContacts() const { return core_->nc; }
bool MusculoskeletalPlant::rigidTendon(int m) const { return core_->rigid.at(m) != 0; }
int MusculoskeletalPlant::tendonStateIndex(int m) const {
  return core_->rigid.at(m) ? -1 : core_->ift(m) - 1;
}
double MusculoskeletalPlant::totalMass() const { return core_->skel.totalMass(); }

std::vector<std::string> MusculoskeletalPlant::outputNames() const { return output_names_; }

std::string MusculoskeletalPlant::outputUnit(const std::string& n) const {
  const int i = indexOf(output_names_, n);
  return i < 0 ? std::string() : output_units_[i];
}

PointFunctionPtr MusculoskeletalPlant::outputs(const std::vector<std::string>& names) const {
  for (const auto& n : names)
    if (indexOf(output_names_, n) < 0)
      throw InputError("plant has no output '" + n + "'" + didYouMean(n, output_names_));
  return detail::makeOutputs(core_, names);
}

std::vector<PathConstraint> MusculoskeletalPlant::pathConstraints() const {
  if (!core_->implicit) return {};
  const int nq = core_->nq;
  return {PathConstraint{"inverse_dynamics_residual", detail::makeImplicitResidual(core_),
                         std::vector<double>(nq, 0.0), std::vector<double>(nq, 0.0)}};
}

std::string MusculoskeletalPlant::summary() const {
  std::ostringstream os;
  os << "musculoskeletal plant: " << core_->nq << " coordinates, " << core_->nm << " muscles, "
     << core_->nc << " contacts, " << core_->nr << " reserve actuators, mass "
     << core_->skel.totalMass() << " kg, metabolics "
     << enumName(core_->umberger ? MetabolicModel::Umberger2003 : MetabolicModel::Bhargava2004)
     << (core_->implicit ? ", implicit multibody dynamics" : "");
  if (core_->ne < core_->nm) os << ", " << core_->nm - core_->ne << " rigid tendons";
  return os.str();
}

}  // namespace dynopt::bodies

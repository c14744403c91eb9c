// The musculoskeletal plant type on the shipped planar and full-body models: task files build
// it (errors at their key), the full-body dynamics Jacobian against finite differences at a
// standing-like state, the static standing equilibrium on the ten foot contacts (vertical ground
// force = body weight); the commands on model files are tested in tests/app/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "engine/components/register_engine.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/core/names.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/function/derivative_check.hpp"
#include "engine/io/table_io.hpp"
#include "engine/study/study.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"
#include "tests/support/model_files.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using namespace dynopt::tasks;
using dynopt::testing::TempDir;
namespace fs = std::filesystem;

namespace {

const fs::path& kFull = dynopt::testing::kFullBodyModel;
const fs::path& kPlanar = dynopt::testing::kPlanarModel;

/// Setups are loaded once per model and option set (the YAML parse and hash checks take a
/// moment for the full body).
const MusculoskeletalSetup& setupOf(const fs::path& file, const std::string& reserves = "",
                                    double reserve_force = 1.0, double reserve_bound = 1.0,
                                    double min_excitation = 0.0) {
  static std::map<std::string, MusculoskeletalSetup> cache;
  const std::string key = file.string() + "|" + reserves + "|" + std::to_string(reserve_force) +
                          "|" + std::to_string(reserve_bound) + "|" + std::to_string(min_excitation);
  auto it = cache.find(key);
  if (it == cache.end()) {
    bodies::MusculoskeletalPlantOptions o;
    if (!reserves.empty()) o.reserve_coordinates = {reserves};
    o.reserve_optimal_force = reserve_force;
    o.reserve_bound = reserve_bound;
    o.min_excitation = min_excitation;
    it = cache.emplace(key, loadMusculoskeletalSetup(file.string(), o)).first;
  }
  return it->second;
}

/// Jacobian check against the 4th-order central stencil
/// f' = (-f(x+2h) + 8 f(x+h) - 8 f(x-h) + f(x-2h)) / 12h, error |a - f| / max(1, |f|) as in
/// checkPointFunction, taking for each entry the best of several steps h (times max(1, |w_j|)).
/// One step cannot suit every entry here: the stiff contacts (k ~ 5e6 N/m^1.5 at 1 mm) need
/// h <~ 1e-5 for the truncation error, while the light toes (I ~ 2e-4 kg m^2, accelerations of
/// 1e4 rad/s^2 from cancelling terms) make the round-off of small h ~ 1e-4 absolute. A wrong
/// analytic entry matches no step. Also counts structurally missing entries.
DerivativeReport checkJacobian4(const PointFunction& f, const std::vector<double>& w0,
                                const std::vector<double>& steps = {1e-3, 1e-4, 1e-5, 1e-6}) {
  DerivativeReport r;
  const int n = f.numInputs(), m = f.numOutputs();
  auto ws = f.createWorkspace();
  std::vector<double> y(m), jac(f.jacobianSparsity().size());
  f.evalJacobian(ws.get(), w0.data(), y.data(), jac.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  Eigen::MatrixXi declared = Eigen::MatrixXi::Zero(m, n);
  for (size_t s = 0; s < jac.size(); ++s) {
    const auto [i, j] = f.jacobianSparsity()[s];
    J(i, j) += jac[s];
    declared(i, j) = 1;
  }
  std::vector<double> w = w0;
  std::vector<std::vector<double>> yk(4, std::vector<double>(m));
  const double off[4] = {2, 1, -1, -2};
  std::vector<double> best(m), best_fd(m);
  for (int j = 0; j < n; ++j) {
    std::fill(best.begin(), best.end(), 1e300);
    for (double step : steps) {
      const double h = step * std::max(1.0, std::abs(w0[j]));
      for (int k = 0; k < 4; ++k) {
        w[j] = w0[j] + off[k] * h;
        f.eval(ws.get(), w.data(), yk[k].data());
      }
      w[j] = w0[j];
      for (int i = 0; i < m; ++i) {
        const double fd = (-yk[0][i] + 8 * yk[1][i] - 8 * yk[2][i] + yk[3][i]) / (12 * h);
        const double e = std::abs(J(i, j) - fd) / std::max(1.0, std::abs(fd));
        if (e < best[i]) best[i] = e, best_fd[i] = fd;
      }
    }
    for (int i = 0; i < m; ++i) {
      if (!declared(i, j)) {
        if (best[i] > 1e-6) ++r.missing;  // no step gives ~0 where nothing was declared
        continue;
      }
      ++r.checked;
      if (best[i] > r.max_error) {
        r.max_error = best[i];
        r.worst = "d" + std::to_string(i) + "/dw" + std::to_string(j) + ": analytic " +
                  std::to_string(J(i, j)) + " vs FD " + std::to_string(best_fd[i]);
      }
    }
  }
  return r;
}

/// A standing-like point input: default pose lowered onto the ground (1 mm penetration), small
/// velocities, moderate activations, tendon forces at equilibrium, excitations and reserves set.
std::vector<double> standingPoint(const MusculoskeletalSetup& s, unsigned seed) {
  const auto& p = *s.plant;
  const int nq = p.numCoordinates(), nm = p.numMuscles();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Eigen::VectorXd q = lowerOntoGround(s, s.skeleton.defaultCoordinates(), 1e-3);
  Eigen::VectorXd act(nm);
  for (int m = 0; m < nm; ++m) act[m] = 0.2 + 0.1 * U(rng);
  const Eigen::VectorXd x = restingState(s, q, act);
  const auto pl = p.pointLayout();
  std::vector<double> w(pl.size(), 0.0);
  w[0] = 0.3;
  for (int i = 0; i < pl.nx; ++i) w[pl.x(i)] = x[i];
  for (int j = 0; j < nq; ++j) w[pl.x(nq + j)] = 0.05 * U(rng);  // slow motion, feet sliding
  for (int m = 0; m < nm; ++m) w[pl.x(2 * nq + nm + m)] *= 1.0 + 0.05 * U(rng);  // off equilibrium
  for (int m = 0; m < nm; ++m) w[pl.u(m)] = 0.3 + 0.2 * U(rng);
  for (int j = nm; j < pl.nu; ++j) w[pl.u(j)] = 0.02 * U(rng);  // reserves: about 1 N m
  return w;
}

class MusculoskeletalTask : public ::testing::Test {
 protected:
  void SetUp() override {
    registerEngine(reg);
    registerMusculoskeletal(reg);
  }
  LoadedTask task(const std::string& text, const fs::path& file) {
    std::ofstream(file) << text;
    return loadTask(file, {}, reg);
  }
  RegistrySet reg;
};

std::string taskText(const std::string& model, const std::string& plant_extra = "",
                     const std::string& problem_extra = "") {
  return "name: ms\n"
         "plant:\n"
         "  type: musculoskeletal\n"
         "  model: " + model + "\n" + plant_extra +
         "problem:\n"
         "  time: { initial: 0.0, final: 0.2 }\n"
         "  costs: [ { type: control_effort, controls: \"e/*\" } ]\n" + problem_extra +
         "transcription: { type: trapezoidal, intervals: 4 }\n"
         "solver: { type: ipopt, hessian: limited_memory }\n";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Plant type and task files

TEST(MusculoskeletalModels, BothModelFilesBuildPlants) {
  REQUIRE_MODEL(kPlanar);
  REQUIRE_MODEL(kFull);
  const auto& planar = setupOf(kPlanar);
  EXPECT_EQ(planar.plant->numCoordinates(), 10);
  EXPECT_EQ(planar.plant->numMuscles(), 18);
  EXPECT_EQ(planar.plant->numContacts(), 10);
  EXPECT_EQ(planar.fit.fitted, 0) << "the shipped planar model's surrogates are stale";
  const auto& full = setupOf(kFull);
  EXPECT_EQ(full.plant->numCoordinates(), 23);
  EXPECT_EQ(full.plant->numMuscles(), 54);
  EXPECT_EQ(full.plant->numContacts(), 10);
  EXPECT_EQ(full.fit.fitted, 0) << "the shipped full-body model's surrogates are stale";
  EXPECT_NEAR(full.plant->totalMass(), 75.1646, 1e-3);
  EXPECT_EQ(full.plant->numStates(), 2 * 23 + 2 * 54);
  EXPECT_EQ(muscleRegionSummary(full.model), "24 right leg, 24 left leg, 6 trunk");
  // the isometric resting state is an equilibrium of the tendons: dft/dt = 0 at rest
  const Eigen::VectorXd x = restingState(full, full.skeleton.defaultCoordinates(),
                                         Eigen::VectorXd::Constant(54, 0.1));
  const auto pl = full.plant->pointLayout();
  std::vector<double> w(pl.size(), 0.1), y(pl.nx);
  w[0] = 0.0;
  for (int i = 0; i < pl.nx; ++i) w[pl.x(i)] = x[i];
  auto ws = full.plant->dynamics()->createWorkspace();
  full.plant->dynamics()->eval(ws.get(), w.data(), y.data());
  for (int m = 0; m < 54; ++m) EXPECT_NEAR(y[2 * 23 + 54 + m], 0.0, 1e-6) << m;
}

TEST_F(MusculoskeletalTask, TaskFileBuildsThePlantRelativeToItself) {
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  // the model path is relative to the task file, not to the current directory
  const std::string rel = fs::relative(kPlanar, d.path).string();
  const LoadedTask t = task(taskText(rel, "  reserve_coordinates: [\"pelvis_*\"]\n"
                                          "  reserve_optimal_force: 50\n"
                                          "  min_excitation: 0.01\n",
                                     "  point_constraints:\n"
                                     "  - {type: bounds, variable: com/y, at: 0.5, lower: 0.8}\n"),
                            d.path / "task.yaml");
  Study s(t, reg, [](const std::string&) {});
  EXPECT_EQ(s.plant().numControls(), 18 + 3);  // excitations + pelvis_tilt, _tx, _ty reserves
  EXPECT_EQ(s.plant().controls()[18].name, "tau/pelvis_tilt");
  EXPECT_EQ(s.plant().controls()[0].bounds.lower, 0.01);
  ASSERT_EQ(s.problem().point_constraints.size(), 1u);
  EXPECT_NE(s.describe().find("point constraints (1)"), std::string::npos);
  EXPECT_NE(s.describe().find("musculoskeletal plant: 10 coordinates, 18 muscles, 10 contacts, 3 "
                              "reserve actuators"),
            std::string::npos)
      << s.describe();
}

TEST_F(MusculoskeletalTask, BadInputFailsAtTheKey) {
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  const auto error = [&](const std::string& text) {
    try {
      Study s(task(text, d.path / "task.yaml"), reg, [](const std::string&) {});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    } catch (const std::exception& e) {
      return std::string("WRONG EXCEPTION: ") + e.what();
    }
    return std::string();
  };
  const std::string file = (d.path / "task.yaml").string();
  std::string e = error(taskText("no_such_model.yaml"));
  EXPECT_EQ(e.rfind(file + ":4:3: plant.model: model file '", 0), 0u) << e;
  EXPECT_NE(e.find("no_such_model.yaml' does not exist"), std::string::npos) << e;
  e = error(taskText(kPlanar.string(), "  metabolic_model: umberger2030\n"));
  EXPECT_NE(e.find(file + ":5:3: plant.metabolic_model: unknown model 'umberger2030' (did you "
                          "mean 'umberger2003'?)"),
            std::string::npos)
      << e;
  e = error(taskText(kPlanar.string(), "  reserve_coordinates: [\"hip_flexion_rr\"]\n"));
  EXPECT_NE(e.find("plant.reserve_coordinates[0]: no coordinate matches 'hip_flexion_rr' (did you "
                   "mean 'hip_flexion_r'?)"),
            std::string::npos)
      << e;
  e = error(taskText(kPlanar.string(), "  rigid_tendons: [\"soleus_*\", \"vasti_rr\"]\n"));
  EXPECT_EQ(e.rfind(file + ":5:", 0), 0u) << e;
  EXPECT_NE(e.find("plant.rigid_tendons[1]: no muscle matches 'vasti_rr' (did you mean "
                   "'vasti_r'?)"),
            std::string::npos)
      << e;
  e = error(taskText(kPlanar.string(), "  reserve_bound: 0\n"));
  EXPECT_NE(e.find("plant.reserve_bound"), std::string::npos) << e;
  e = error(taskText(kPlanar.string(), "  acceleration_bound: 10\n"));
  EXPECT_NE(e.find("plant.acceleration_bound: is only used with implicit_multibody"),
            std::string::npos)
      << e;
  e = error(taskText(kPlanar.string(), "  implicit_residual_scale: 10\n"));
  EXPECT_NE(e.find("plant.implicit_residual_scale: is only used with implicit_multibody"),
            std::string::npos)
      << e;
  e = error(taskText(kPlanar.string(), "  implicit_multibody: true\n  implicit_residual_scale: 0\n"));
  EXPECT_NE(e.find("plant.implicit_residual_scale"), std::string::npos) << e;
  // a malformed model file reports its own file and line
  std::ofstream(d.path / "bad_model.yaml") << "name: x\nbodies:\n  - name: pelvis\n    mas: 1\n";
  e = error(taskText("bad_model.yaml"));
  EXPECT_EQ(e.rfind((d.path / "bad_model.yaml").string() + ":3:5: bodies[0]", 0), 0u) << e;
}

TEST_F(MusculoskeletalTask, PlantOptionsAreOneDefinition) {
  // the task keys besides `model` are bodies::MusculoskeletalPlantOptions' own visit, in order
  const SchemaRows rows = schemaOf<MusculoskeletalPlantConfig>();
  const SchemaRows opts = schemaOf<bodies::MusculoskeletalPlantOptions>();
  ASSERT_EQ(rows.size(), opts.size() + 1);
  EXPECT_EQ(rows[0].key, "model");
  for (size_t i = 0; i < opts.size(); ++i) {
    EXPECT_EQ(rows[i + 1].key, opts[i].key);
    EXPECT_FALSE(opts[i].unit.empty()) << opts[i].key;
  }
  EXPECT_EQ(MusculoskeletalPlantConfig{}.options(), bodies::MusculoskeletalPlantOptions{});
  // metabolic_model is an enum, read and written by name ("" = the model file's setting)
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  for (const std::string name : {"umberger2003", "bhargava2004", "\"\""}) {
    const LoadedTask t = task(taskText(kPlanar.string(), "  metabolic_model: " + name +
                                                             "\n  min_excitation: 0.02\n"),
                              d.path / "task.yaml");
    const auto& pc = t.config.plant.as<MusculoskeletalPlantConfig>();
    EXPECT_EQ(pc.metabolic_model, name == "umberger2003"   ? bodies::MetabolicModel::Umberger2003
                                  : name == "bhargava2004" ? bodies::MetabolicModel::Bhargava2004
                                                           : bodies::MetabolicModel::ModelFile);
    EXPECT_EQ(pc.options().min_excitation, 0.02);
    const ConfigNode written = writeStruct(pc);
    EXPECT_EQ(written.find("metabolic_model")->scalar(), name == "\"\"" ? "" : name);
    MusculoskeletalPlantConfig back;
    ReadContext ctx;
    readStruct(written, back, "plant", ctx);
    EXPECT_EQ(back, pc);
    Study s(t, reg, [](const std::string&) {});
    // the planar model file's own setting is bhargava2004
    EXPECT_NE(s.describe().find(name == "umberger2003" ? "metabolics umberger2003"
                                                       : "metabolics bhargava2004"),
              std::string::npos)
        << s.describe();
  }
}

TEST_F(MusculoskeletalTask, RigidTendonsOption) {
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  const LoadedTask t =
      task(taskText(kPlanar.string(), "  rigid_tendons: [\"*_l\", \"vasti_r\"]\n"), d.path / "task.yaml");
  Study s(t, reg, [](const std::string&) {});
  // 9 left muscles and vasti_r lose their ft/ state: 2 x 10 + 18 + 8
  EXPECT_EQ(s.plant().numStates(), 2 * 10 + 18 + 8);
  const auto names = s.plant().stateNames();
  EXPECT_EQ(indexOf(names, "ft/vasti_r"), -1);
  EXPECT_EQ(indexOf(names, "ft/soleus_l"), -1);
  EXPECT_GE(indexOf(names, "ft/soleus_r"), 0);
  EXPECT_NE(s.describe().find("10 rigid tendons"), std::string::npos) << s.describe();
}

TEST_F(MusculoskeletalTask, ImplicitMultibodyOption) {
  REQUIRE_MODEL(kPlanar);
  TempDir d;
  const LoadedTask t =
      task(taskText(kPlanar.string(), "  implicit_multibody: true\n  acceleration_bound: 500\n"),
           d.path / "task.yaml");
  Study s(t, reg, [](const std::string&) {});
  EXPECT_EQ(s.plant().numControls(), 18 + 10);
  EXPECT_EQ(s.plant().controls()[18].name, "qdd/" + s.plant().states()[0].name.substr(2));
  EXPECT_EQ(s.plant().controls()[18].bounds.upper, 500.0);
  EXPECT_FALSE(s.plant().pathConstraints().empty());
}

// ---------------------------------------------------------------------------------------------
// Derivatives

TEST(MusculoskeletalModels, FullBodyDynamicsJacobianMatchesFiniteDifferences) {
  REQUIRE_MODEL(kFull);
  const auto& s = setupOf(kFull, "*", 50.0, 1.0, 0.01);
  ASSERT_EQ(s.plant->numControls(), 54 + 23);
  const auto& f = *s.plant->dynamics();
  for (unsigned seed : {1u, 2u}) {
    const auto w = standingPoint(s, seed);
    // the contacts must be loaded for this to test the contact derivatives
    const auto grf = s.plant->outputs({"grf/total/y"});
    double fy = 0.0;
    auto ows = grf->createWorkspace();
    grf->eval(ows.get(), w.data(), &fy);
    EXPECT_GT(fy, 1.0) << "no ground contact at the test state";
    const DerivativeReport r4 = checkJacobian4(f, w);
    const DerivativeReport r2 = checkPointFunction(f, w, 1e-6, 1e-6);
    std::cout << "[ jacobian ] full body, seed " << seed << ": " << r4.checked
              << " entries, max relative error " << r4.max_error
              << " (4th-order stencil, best of h = 1e-3..1e-6); " << r2.max_error
              << " (checkPointFunction, central, h = 1e-6); grf_y " << fy << " N\n";
    EXPECT_LE(r4.max_error, 1e-6) << r4.worst;
    EXPECT_EQ(r4.missing, 0);
    EXPECT_EQ(r2.missing, 0);
  }
}

TEST(MusculoskeletalModels, FullBodyOutputsJacobianMatchesFiniteDifferences) {
  REQUIRE_MODEL(kFull);
  const auto& s = setupOf(kFull, "*", 50.0, 1.0, 0.01);
  // with the jump's apex height and the walk's foot separations
  const auto f = s.plant->outputs({"metabolic_rate", "grf/total/y", "grf/right/x", "com/y",
                                   "muscle_force/soleus_r", "metabolic_rate/med_gas_l",
                                   "com/apex_height", "separation/calcn_r/calcn_l",
                                   "separation/toes_r/toes_l"});
  const auto w = standingPoint(s, 3);
  std::vector<double> y(f->numOutputs());
  auto ws = f->createWorkspace();
  f->eval(ws.get(), w.data(), y.data());
  EXPECT_GT(y[6], y[3]);  // the apex is at or above the mass centre
  // standing: the right foot on the +z side, its heel and toes about a hip width from the left
  EXPECT_GT(y[7], 0.1);
  EXPECT_LT(y[7], 0.3);
  EXPECT_GT(y[8], 0.1);
  EXPECT_LT(y[8], 0.4);
  const DerivativeReport r = checkJacobian4(*f, w);
  std::cout << "[ jacobian ] full-body outputs: " << r.checked << " entries, max relative error "
            << r.max_error << "\n";
  EXPECT_LE(r.max_error, 1e-6) << r.worst;
  EXPECT_EQ(r.missing, 0);
}

// ---------------------------------------------------------------------------------------------
// Static equilibrium: standing on the ten contacts with reserve torques only

TEST(MusculoskeletalModels, FullBodyStandsInStaticEquilibrium) {
  REQUIRE_MODEL(kFull);
  // every coordinate gets a reserve (100 N m or N per unit); excitations at the minimum
  const auto& s = setupOf(kFull, "*", 100.0, 10.0, 0.01);
  StaticEquilibriumOptions o;
  const StaticEquilibriumResult r = solveStaticEquilibrium(s, o);
  ASSERT_TRUE(r.converged) << r.status;
  const auto& p = *s.plant;
  const auto pl = p.pointLayout();
  std::vector<double> w(pl.size(), 0.0);
  for (int i = 0; i < pl.nx; ++i) w[pl.x(i)] = r.x[i];
  for (int j = 0; j < pl.nu; ++j) w[pl.u(j)] = r.u[j];
  const auto f = p.outputs({"grf/total/x", "grf/total/y", "grf/total/z", "grf/right/y",
                            "grf/left/y", "com/x", "com/z"});
  std::vector<double> y(7);
  auto ws = f->createWorkspace();
  f->eval(ws.get(), w.data(), y.data());
  const double weight = p.totalMass() * 9.80665;
  EXPECT_NEAR(p.totalMass(), 75.16, 0.01);
  const double rel = std::abs(y[1] - weight) / weight;
  // reserves on the pelvis translations (N) and the largest joint reserve (N m)
  const auto names = p.controlNames();
  double max_reserve = 0.0, pelvis_ty = 0.0;
  std::string worst;
  for (int j = 54; j < pl.nu; ++j) {
    const double tau = 100.0 * r.u[j];
    if (names[j] == "tau/pelvis_ty") pelvis_ty = tau;
    if (std::abs(tau) > std::abs(max_reserve)) max_reserve = tau, worst = names[j];
  }
  std::cout << "[ standing ] " << r.iterations << " iterations, vertical ground force " << y[1]
            << " N vs body weight " << weight << " N (relative error " << rel << "); right "
            << y[3] << " N, left " << y[4] << " N; horizontal " << y[0] << ", " << y[2]
            << " N; pelvis_ty reserve " << pelvis_ty << " N; largest reserve " << max_reserve
            << " (" << worst << "); max |qdd| " << r.max_acceleration << ", max |M0 qdd| "
            << r.max_generalised_residual << ", max |dft/dt| " << r.max_tendon_rate << "\n";
  EXPECT_LT(rel, 0.01);
  EXPECT_LT(std::abs(y[0]), 0.01 * weight);
  EXPECT_LT(std::abs(y[2]), 0.01 * weight);
  EXPECT_LT(r.max_generalised_residual, 1e-6);
  EXPECT_LT(r.max_tendon_rate, 1e-6);
  // both feet carry load
  EXPECT_GT(y[3], 0.2 * weight);
  EXPECT_GT(y[4], 0.2 * weight);
}

TEST(MusculoskeletalModels, PlanarStandsWithRigidTendons) {
  REQUIRE_MODEL(kPlanar);
  // the static problem without tendon-force unknowns: right leg rigid, left leg elastic
  bodies::MusculoskeletalPlantOptions po;
  po.reserve_coordinates = {"*"};
  po.reserve_optimal_force = 100.0;
  po.reserve_bound = 10.0;
  po.min_excitation = 0.01;
  po.rigid_tendons = {"*_r"};
  const MusculoskeletalSetup s = loadMusculoskeletalSetup(kPlanar.string(), po);
  ASSERT_EQ(s.plant->numStates(), 2 * 10 + 18 + 9);
  const StaticEquilibriumResult r = solveStaticEquilibrium(s, StaticEquilibriumOptions{});
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_EQ(r.x.size(), 2 * 10 + 18 + 9);
  EXPECT_LT(r.max_generalised_residual, 1e-6);
  EXPECT_LT(r.max_tendon_rate, 1e-6);
  const auto f = s.plant->outputs({"grf/total/y"});
  const auto pl = s.plant->pointLayout();
  std::vector<double> w(pl.size(), 0.0);
  for (int i = 0; i < pl.nx; ++i) w[pl.x(i)] = r.x[i];
  for (int j = 0; j < pl.nu; ++j) w[pl.u(j)] = r.u[j];
  double fy = 0.0;
  auto ws = f->createWorkspace();
  f->eval(ws.get(), w.data(), &fy);
  const double weight = s.plant->totalMass() * 9.80665;
  EXPECT_NEAR(fy, weight, 0.01 * weight);
}

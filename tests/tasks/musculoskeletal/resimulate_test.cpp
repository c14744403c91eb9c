// The dynamic-consistency check of a solved motion (tasks/musculoskeletal/resimulate.hpp): a
// CVODES simulation of the planar model, handed back as if it were a solution, is reproduced
// by resimulateSolution (also through the explicit dynamics of an implicit-multibody plant);
// a solution moved away from the physics by a known amount is found that far away; the
// Euclidean and per-state differences have known answers.
#include "tasks/musculoskeletal/resimulate.hpp"

#include <gtest/gtest.h>

#include "engine/core/names.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"
#include "tests/support/model_files.hpp"

using namespace dynopt;
using namespace dynopt::tasks;

namespace {

class ResimulateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_MODEL(dynopt::testing::kPlanarModel);
    setup = loadMusculoskeletalSetup(dynopt::testing::kPlanarModel.string(), {});
    implicit_options.implicit_multibody = true;
    implicit = loadMusculoskeletalSetup(dynopt::testing::kPlanarModel.string(), implicit_options);
    // a stance on both feet with the knee extensors excited: the body moves for 0.1 s
    const int nq = setup.plant->numCoordinates(), nm = setup.plant->numMuscles();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
    for (const char* s : {"_r", "_l"}) {
      q[setup.skeleton.coordinateIndex(std::string("hip_flexion") + s)] = 0.5;
      q[setup.skeleton.coordinateIndex(std::string("knee_angle") + s)] = -0.8;
      q[setup.skeleton.coordinateIndex(std::string("ankle_angle") + s)] = 0.3;
    }
    q = lowerToCarryWeight(setup, q);
    const Eigen::VectorXd x0 = restingState(setup, q, Eigen::VectorXd::Constant(nm, 0.05));
    PiecewiseLinearControl u = constantExcitation(nm, 0.05);
    const auto controls = setup.plant->controlNames();
    for (const char* m : {"e/vasti_r", "e/vasti_l"}) {
      const int c = indexOf(controls, m);
      ASSERT_GE(c, 0) << m;
      u.values.col(c).setConstant(0.8);
    }
    SimulationSettings ss;
    ss.duration = 0.1;
    ss.output_step = 0.002;
    const SimulationResult sim = simulate(setup, x0, u, ss);
    ASSERT_TRUE(sim.completed) << sim.failure;
    solution = sim.trajectory;
    for (double& t : solution.time) t += 0.3;  // a solution that does not start at 0
  }
  MusculoskeletalSetup setup, implicit;
  bodies::MusculoskeletalPlantOptions implicit_options;
  Trajectory solution;
};

TEST_F(ResimulateTest, ReproducesASimulatedMotion) {
  const Resimulation r = resimulateSolution(setup, {}, solution);
  ASSERT_TRUE(r.result.completed) << r.result.failure;
  EXPECT_FALSE(r.explicit_setup);
  EXPECT_DOUBLE_EQ(r.result.trajectory.time.front(), 0.3);
  EXPECT_NEAR(r.result.trajectory.time.back(), 0.4, 1e-12);
  const auto h = resimulationHeader(r);
  EXPECT_TRUE(h["completed"].get<bool>());
  EXPECT_FALSE(h.contains("failure"));
  EXPECT_EQ(h["rows"].get<int>(), r.result.trajectory.size());
  EXPECT_EQ(h["method"].get<std::string>(), r.method);
  EXPECT_GT(h["steps"].get<long>(), 0);
  const StateDifference d =
      largestDifference(r.result.trajectory, solution, {"q/pelvis_tx", "q/pelvis_ty"}, true);
  // the same integrator and tolerances from the same start; the controls are constant
  EXPECT_LT(d.value, 1e-5);
  // the motion is not trivial: the pelvis moved
  const int ty = indexOf(solution.state_names, "q/pelvis_ty");
  EXPECT_GT(std::abs(solution.states(solution.size() - 1, ty) - solution.states(0, ty)), 1e-3);
}

TEST_F(ResimulateTest, ImplicitPlantIsIntegratedThroughItsExplicitDynamics) {
  // the solution as an implicit-multibody run would hold it: the extra qdd/* controls are
  // ignored (here zero, which would freeze the motion if they were integrated)
  Trajectory tr = solution;
  tr.control_names = implicit.plant->controlNames();
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(tr.size(), tr.control_names.size());
  for (size_t j = 0; j < solution.control_names.size(); ++j)
    u.col(indexOf(tr.control_names, solution.control_names[j])) = solution.controls.col(j);
  tr.controls = u;
  Resimulation r = resimulateSolution(implicit, implicit_options, tr);
  ASSERT_TRUE(r.explicit_setup);
  EXPECT_EQ(r.setup, r.explicit_setup.get());
  EXPECT_EQ(indexOf(r.plant().controlNames(), "qdd/pelvis_ty"), -1);  // no acceleration controls
  EXPECT_GE(indexOf(implicit.plant->controlNames(), "qdd/pelvis_ty"), 0);
  EXPECT_NE(r.method.find("explicit forward dynamics"), std::string::npos);
  ASSERT_TRUE(r.result.completed);
  const Resimulation moved = std::move(r);  // its setup pointer stays valid
  EXPECT_EQ(moved.plant().numStates(), setup.plant->numStates());
  const auto names = setup.plant->stateNames();
  const std::vector<std::string> coords(names.begin(),
                                        names.begin() + setup.plant->numCoordinates());
  EXPECT_LT(largestDifference(moved.result.trajectory, tr, coords).value, 1e-5);
}

TEST_F(ResimulateTest, FindsASolutionThatLeftThePhysics) {
  // the "solution" drifts up by 1 cm per 0.1 s and forward by 0.75 cm: not what the
  // excitations do; the largest distance is at the last row
  Trajectory tr = solution;
  const int tx = indexOf(tr.state_names, "q/pelvis_tx"), ty = indexOf(tr.state_names, "q/pelvis_ty");
  for (int k = 0; k < tr.size(); ++k) {
    const double s = (tr.time[k] - tr.time.front()) / 0.1;
    tr.states(k, ty) += 0.01 * s;
    tr.states(k, tx) += 0.0075 * s;
  }
  const Resimulation r = resimulateSolution(setup, {}, tr);
  const StateDifference d =
      largestDifference(r.result.trajectory, tr, {"q/pelvis_tx", "q/pelvis_ty"}, true);
  EXPECT_NEAR(d.value, 0.0125, 1e-5);  // sqrt(0.75^2 + 1^2) cm
  EXPECT_NEAR(d.time, 0.4, 1e-9);
  EXPECT_EQ(d.at, "q/pelvis_tx");
  const StateDifference each =
      largestDifference(r.result.trajectory, tr, {"q/pelvis_tx", "q/pelvis_ty"});
  EXPECT_NEAR(each.value, 0.01, 1e-5);
  EXPECT_EQ(each.at, "q/pelvis_ty");
  EXPECT_EQ(largestDifference(r.result.trajectory, tr, {}).value, 0.0);
  EXPECT_THROW(largestDifference(r.result.trajectory, tr, {"q/nothing"}), InternalError);
}

TEST_F(ResimulateTest, ASolutionWithoutAPlantStateIsAnInternalError) {
  Trajectory tr = solution;
  tr.state_names[0] = "q/renamed";
  EXPECT_THROW(resimulateSolution(setup, {}, tr), InternalError);
}

}  // namespace

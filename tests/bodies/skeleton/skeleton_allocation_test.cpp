/// The hot path does not touch the heap once the workspace exists. Allocations (Eigen and
/// operator new both end in malloc) are counted while `g_counting` is set:
/// - in a normal build, glibc's malloc family is interposed for this test executable;
/// - under AddressSanitizer (scripts/test.sh --sanitize), whose allocator replaces glibc's, an
///   interposed malloc would run before the sanitizer's own start-up and bypass its allocator, so
///   the count comes from the sanitizer's allocation hook instead.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "bodies/skeleton/skeleton_derivatives.hpp"
#include "tests/bodies/skeleton/skeleton_test_utils.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// libasan's public interface (GCC ships no <sanitizer/allocator_interface.h>)
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, std::size_t), void (*free_hook)(const volatile void*));

namespace {
void countAllocation(const volatile void*, std::size_t) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
}
void ignoreFree(const volatile void*) {}
[[maybe_unused]] const int g_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);

void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_realloc(p, n);
}
}
#endif

namespace dynopt::bodies::test {
namespace {

template <class T>
long allocationsOfHotPath(const SkeletonModel& m, const State& s) {
  const int n = m.numCoordinates();
  SkeletonWorkspace<T> ws(m);
  BodyForces<T> ext(m);
  const VectorX<T> q = s.q.cast<T>(), qd = s.qd.cast<T>(), tau = s.tau.cast<T>();
  VectorX<T> out = VectorX<T>::Zero(n), Q = VectorX<T>::Zero(n);
  VectorX<T> x = VectorX<T>::Zero(3 * n);
  x << q, qd, tau;
  MatrixX<T> M = MatrixX<T>::Zero(n, n), Jp = MatrixX<T>::Zero(3, n);
  const Vector3<T> p = Vector3<T>::Zero(), F = Vector3<T>::Ones();
  g_allocations = 0;
  g_counting = true;
  for (int rep = 0; rep < 3; ++rep) {
    ext.setZero();
    ext.addForceAtPoint(3, p, F);
    forwardDynamics(m, ws, q, qd, tau, out, &ext);
    forwardDynamics(m, ws, x.segment(0, n), x.segment(n, n), x.segment(2 * n, n), out);
    solveMassMatrix(m, ws, out);
    inverseDynamics(m, ws, q, qd, out, out, &ext);
    massMatrix(m, ws, q, M);
    biasForces(m, ws, q, qd, out);
    forwardKinematics(m, ws, q, qd);
    pointJacobian(m, ws, 4, p, Jp);
    generalizedForceFromPointForce(m, ws, 4, p, F, Q);
    volatile double sink = value(kineticEnergy(m, ws) + potentialEnergy(m, ws)) +
                           value(centerOfMassPosition(m, ws)(0) + centerOfMassVelocity(m, ws)(1)) +
                           value(pointVelocity(ws, 2, p)(0) + pointPosition(ws, 2, p)(1));
    (void)sink;
  }
  g_counting = false;
  return g_allocations;
}

TEST(SkeletonAllocation, HotPathDoesNotAllocate) {
  const SkeletonModel m = makeGaitModel({.spline_knees = true});
  std::mt19937 rng(61);
  const State s = randomState(m, rng);
  // the counter must see allocations at all
  g_allocations = 0;
  g_counting = true;
  { VectorXd tmp(100); tmp.setZero(); }
  g_counting = false;
  ASSERT_GT(g_allocations, 0);
  EXPECT_EQ(allocationsOfHotPath<double>(m, s), 0);
  EXPECT_EQ(allocationsOfHotPath<Dual>(m, s), 0);
  EXPECT_EQ(allocationsOfHotPath<Dual2>(m, s), 0);
}

TEST(SkeletonAllocation, DerivativeHelperDoesNotAllocateAfterConstruction) {
  const SkeletonModel m = makeGaitModel();
  std::mt19937 rng(67);
  const State s = randomState(m, rng);
  ForwardDynamicsDerivatives d(m);
  d.compute(s.q, s.qd, s.tau);
  g_allocations = 0;
  g_counting = true;
  d.compute(s.q, s.qd, s.tau);
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
}

}  // namespace
}  // namespace dynopt::bodies::test

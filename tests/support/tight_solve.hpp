#pragma once
/// \file tight_solve.hpp
/// A transcription's NLP solved by Ipopt to 1e-10 with no bound relaxation, its convergence
/// expected, for tests that compare optima of small problems.
#include <gtest/gtest.h>

#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/transcription.hpp"

namespace dynopt::testing {

struct TightSolve {
  NlpResult r;
  Trajectory traj;
  int variables = 0;
};

inline TightSolve solveTight(Transcription& t, HessianMode hessian = HessianMode::Exact) {
  IpoptOptions o;
  o.hessian = hessian;
  o.tolerance = 1e-10;
  o.bound_relax_factor = 0.0;
  o.progress = false;
  TightSolve s;
  s.r = IpoptSolver(o).solve(t.nlp());
  EXPECT_TRUE(s.r.converged()) << s.r.ipopt_message;
  s.traj = t.unpack(s.r.z.data());
  s.variables = t.nlp().numVariables();
  return s;
}

}  // namespace dynopt::testing

#pragma once
/// \file nlp_point_io.hpp
/// `nlp_point.csv`: a run's final primal-dual NLP point (engine/solver/ipopt_solver.hpp
/// NlpPoint), named, so that a later run of the same NLP can warm-start Ipopt from it
/// (`problem.guess.nlp_point`).
///
/// Format (text, numbers with 17 significant digits, so a point reads back bit for bit):
/// ```
/// # dynopt NLP point of task NAME: N variables, M constraints
/// kind,value,z_lower,z_upper,name
/// x,<x_j>,<z_lower_j>,<z_upper_j>,<variable name>      (N rows, in NLP order)
/// g,<lambda_i>,,,<constraint name>                     (M rows, in NLP order)
/// ```
/// The name is the rest of the line (it may hold commas). Values are in the solver's (scaled)
/// variables: the point belongs to one transcription of one task, and is used only when every
/// variable name matches the NLP it is loaded into. Constraints are matched by name: a
/// constraint of the NLP that the point lacks starts with multiplier 0, one that the NLP lacks
/// is dropped (e.g. a continuation step that removes a prescribed speed).
#include <filesystem>
#include <string>
#include <vector>

#include "engine/solver/ipopt_solver.hpp"

namespace dynopt {

struct NamedNlpPoint {
  std::vector<std::string> variables, constraints;  ///< names, in NLP order
  NlpPoint point;
};

/// The file's text (format above).
std::string nlpPointCsv(const NamedNlpPoint& p, const std::string& task_name);

/// Reads a file written by nlpPointCsv. \throws InputError "FILE:LINE: what" for anything
/// else (unknown kind, a non-finite or missing number, negative bound multipliers, x rows after
/// g rows, no rows).
NamedNlpPoint readNlpPoint(const std::filesystem::path& file);

/// Why `p` cannot start `nlp` ("" when every variable name matches, in order).
std::string nlpPointMismatch(const NamedNlpPoint& p, const Nlp& nlp);

/// Reorders p's constraint multipliers onto nlp's constraints by name (0 for a constraint p
/// lacks; p's constraints that nlp lacks are dropped); returns how many names matched.
int alignConstraints(NamedNlpPoint& p, const Nlp& nlp);

}  // namespace dynopt

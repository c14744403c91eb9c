#pragma once
/// \file fuzz_inputs.hpp
/// One entry point per input format for the fuzz harnesses (tests/fuzz/fuzz_target.cpp, built
/// with clang's libFuzzer by `scripts/fuzz.sh`) and for the replay of their regression corpus in
/// the normal test suite (tests/app/fuzz_corpus_test.cpp): both call the same code.
///
/// Targets and what one input is:
/// - `task`: a task file, optionally followed by fragments and overrides, separated by lines
///   `%%file NAME` (the text after it, up to the next such line, is written to NAME beside the
///   task, so `include: NAME` finds it) and `%%set KEY.PATH=VALUE` (one `--set`). The task is
///   loaded with its includes and overrides, read strictly and, when that succeeds, built
///   (plant, problem, transcription, initial guess) and described, as `dynopt check` does; a
///   task with more than 500 mesh intervals (`transcription.intervals`) is read, not built, as
///   building is work in proportion to the mesh (fuzz_inputs.cpp).
/// - `model`: a model YAML file, read strictly without path fitting and summarised
///   (`dynopt check MODEL.yaml`).
/// - `osim`: an OpenSim 4 `.osim` XML file, imported (`dynopt import-osim`, without writing).
/// - `guess`: a guess table (CSV or `.sto`), read and turned into a trajectory of the columns
///   it names after time (every second one a state, the others controls).
/// - `sweep`: a sweep file whose `task:` may name `task.yaml`, a double-integrator task placed
///   beside it; read strictly, then the task is read with the overrides of every corner of the
///   grid (`dynopt check SWEEP.yaml`, without building the task).
///
/// Files are written only inside the scratch folder `dir` (emptied first), under fixed or
/// checked names (`%%file` names are relative: letters, digits, `_-./`, no `..`, 3 levels). Reads
/// are confined to `dir` too, for the task, sweep, fragment, guess-table, NLP-point and model
/// files (engine/io/read_root.hpp: an `include:`, sweep `task:`, `problem.guess.file` or
/// `plant.model` naming a file elsewhere is refused as bad input, "... lies outside the folder
/// reads are confined to"; the model readers in bodies/models check it too).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dynopt::app {

/// The target names, in the order above.
const std::vector<std::string>& fuzzTargets();

/// Feeds `data` to `target` inside `dir`. Returns 0 when the input was accepted, 2 when it was
/// rejected with an InputError (its text, what `dynopt` would print with exit 2, goes to
/// `message` when given). Any other exception escapes: for input files that is a bug (exit 1,
/// "internal error").
/// \throws InputError for an unknown target name
int fuzzOne(std::string_view target, std::string_view data, const std::filesystem::path& dir,
            std::string* message = nullptr);

}  // namespace dynopt::app

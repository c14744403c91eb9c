// libFuzzer harness of one input format (app/fuzz_inputs.hpp): compiled once per target with
// DYNOPT_FUZZ_TARGET="task" (model, osim, guess, sweep) by the DYNOPT_FUZZ build of
// scripts/fuzz.sh (clang, -fsanitize=fuzzer,address,undefined). The normal suite replays the
// committed corpus through the same fuzzOne (tests/app/fuzz_corpus_test.cpp).
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include "app/fuzz_inputs.hpp"

#ifndef DYNOPT_FUZZ_TARGET
#error "compile with -DDYNOPT_FUZZ_TARGET=\"<target>\""
#endif

namespace {

/// This process's scratch folder under $TMPDIR (removed at exit); every input is written there.
const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    std::string t =
        (std::filesystem::temp_directory_path() / "dynopt_fuzz_XXXXXX").string();
    std::filesystem::path p = mkdtemp(t.data());
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch(), ec);
    });
    return p;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // DYNOPT_FUZZ_VERBOSE=1 prints why an input was rejected (when replaying single files)
  static const bool verbose = std::getenv("DYNOPT_FUZZ_VERBOSE") != nullptr;
  std::string why;
  if (dynopt::app::fuzzOne(DYNOPT_FUZZ_TARGET, text, scratch() / "in", &why) != 0 && verbose)
    std::fprintf(stderr, "rejected: %s\n", why.c_str());
  return 0;
}

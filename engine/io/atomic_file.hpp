#pragma once
/// \file atomic_file.hpp
/// Writing one file atomically: the text goes to a hidden temporary sibling
/// `.NAME.tmp-PID-N`, is flushed to disk, then renamed onto NAME (rename(2) replaces an existing
/// file atomically). Readers see the old file or the complete new one, never a partial one; on
/// failure the temporary file is removed and the old file is untouched.
#include <filesystem>
#include <string>

namespace dynopt {

/// \throws InputError when the folder is missing or the file cannot be written
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

}  // namespace dynopt

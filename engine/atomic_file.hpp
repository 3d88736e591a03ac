// Writes an output file atomically: the content goes to a temporary file beside
// the target, which is renamed over it only once complete, so a failed or killed
// run never leaves a half-written output.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace regolith {

/// Calls write(stream) on a temporary file, then renames it to `target`.
/// Throws std::runtime_error naming the file if anything fails.
void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

}  // namespace regolith

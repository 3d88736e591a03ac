// Writes an output file atomically: the content goes to a temporary file beside
// the target, which is renamed over it only once complete, so a failed or killed
// run never leaves a half-written output.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace regolith {

/// A temporary path beside `target` (same directory, so a rename is atomic),
/// for writers that need a file name (libtiff, HDF5). Creates the directory.
std::filesystem::path temporary_sibling(const std::filesystem::path& target);

/// Renames a finished temporary file onto `target`; removes it and throws on failure.
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& target);

/// Calls write(stream) on a temporary file, then renames it to `target`.
/// Throws std::runtime_error naming the file if anything fails.
void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

}  // namespace regolith

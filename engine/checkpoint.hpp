// Checkpoint files: a simulation's full dynamic state (positions, orientations,
// velocities, forces, contact list with its history, walls, clock) plus the
// caller's own bookkeeping (named numbers and a text block, e.g. the resolved
// scenario), in one binary file written atomically. Restoring it into a
// simulation built from the same set-up continues bitwise identically. The
// format is native-endian and versioned; a file from another version, machine
// byte order or set-up is refused with a message naming the file.
#pragma once

#include "engine/simulation.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace regolith {

struct Checkpoint {
  std::string text;                       // caller's text (e.g. the resolved scenario)
  std::map<std::string, double> numbers;  // caller's bookkeeping
  DynamicState state;
};

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
/// Throws std::runtime_error naming the file on any problem.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace regolith

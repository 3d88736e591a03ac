// The bridge from the preprocessing module's grain library (LIBRARY.h5, one
// fitted clump per segmented grain) to the engine's ClumpTemplate: the spheres
// already sit in the grain's principal body frame and the mass and principal
// moments come from the grain's voxels, so the conversion copies them without
// re-diagonalising anything. SI units.
#pragma once

#include "engine/clump_template.hpp"

#include <filesystem>
#include <vector>

namespace regolith {
namespace prep {
struct GrainTemplate;
struct GrainLibrary;
}  // namespace prep

/// One library entry as an engine template (input frame = the source CT volume,
/// so centre_of_mass_input and input_to_body say where the grain sat in the scan).
ClumpTemplate clump_template_from_grain(const prep::GrainTemplate& grain);

/// Every entry of a library, in order.
std::vector<ClumpTemplate> clump_templates_from_library(const prep::GrainLibrary& library);

/// Reads LIBRARY.h5 and converts it.
std::vector<ClumpTemplate> load_grain_library_templates(const std::filesystem::path& path);

}  // namespace regolith

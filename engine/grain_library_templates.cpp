#include "engine/grain_library_templates.hpp"

#include "preprocessing/grain_library.hpp"

#include <stdexcept>
#include <string>

namespace regolith {

ClumpTemplate clump_template_from_grain(const prep::GrainTemplate& g) {
  if (g.radii.empty() || g.radii.size() != g.centres.size())
    throw std::invalid_argument("grain library: grain " + std::to_string(g.label) + " has no spheres");
  if (!(g.mass.mass > 0.0) || !(g.mass.principal_moments.minCoeff() > 0.0))
    throw std::invalid_argument("grain library: grain " + std::to_string(g.label) + " has no valid mass properties");
  ClumpTemplate t;
  t.offsets = g.centres;
  t.radii = g.radii;
  t.mass = g.mass.mass;
  t.inertia = g.mass.principal_moments;
  t.centre_of_mass_input = g.mass.centre_of_mass;
  t.input_to_body = Quat(Mat3(g.mass.principal_axes.transpose())).normalized();
  return t;
}

std::vector<ClumpTemplate> clump_templates_from_library(const prep::GrainLibrary& library) {
  std::vector<ClumpTemplate> out;
  out.reserve(library.grains.size());
  for (const auto& g : library.grains) out.push_back(clump_template_from_grain(g));
  return out;
}

std::vector<ClumpTemplate> load_grain_library_templates(const std::filesystem::path& path) {
  return clump_templates_from_library(prep::read_grain_library(path));
}

}  // namespace regolith

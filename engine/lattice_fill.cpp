#include "engine/lattice_fill.hpp"

#include "engine/random.hpp"

#include <algorithm>
#include <cmath>

namespace regolith {

std::vector<ClumpInit> fill_lattice(const LatticeFill& fill, std::span<const double> bounding_radius) {
  double r_max = 0.0;
  for (double r : bounding_radius) r_max = std::max(r_max, r);
  const double spacing = 2.0 * r_max * (1.0 + fill.gap);
  const int nx = static_cast<int>(std::floor((fill.hi.x() - fill.lo.x()) / spacing));
  const int ny = static_cast<int>(std::floor((fill.hi.y() - fill.lo.y()) / spacing));
  if (nx < 1 || ny < 1)
    throw SetupError("lattice fill: the footprint is smaller than one grain (spacing " + std::to_string(spacing) +
                     " m)");
  Random rng(fill.seed);
  const double slack = 0.5 * (spacing - 2.0 * r_max);
  std::vector<ClumpInit> out;
  out.reserve(bounding_radius.size());
  for (std::size_t k = 0; k < bounding_radius.size(); ++k) {
    const int ix = static_cast<int>(k % nx);
    const int iy = static_cast<int>((k / nx) % ny);
    const int iz = static_cast<int>(k / (static_cast<std::size_t>(nx) * ny));
    ClumpInit c;
    // Smaller grains get room to jitter inside their site.
    const double play = slack + (r_max - bounding_radius[k]);
    c.position = fill.lo + spacing * Vec3(ix + 0.5, iy + 0.5, iz + 0.5) +
                 Vec3(rng.uniform(-play, play), rng.uniform(-play, play), rng.uniform(-play, play));
    c.orientation = rng.orientation();
    out.push_back(c);
  }
  return out;
}

}  // namespace regolith

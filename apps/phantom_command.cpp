// `regolith phantom`: writes a synthetic micro-CT volume of angular grains in a
// vessel with its exact ground-truth labels, the built-in test dataset.
#include "apps/phantom_command.hpp"

#include "preprocessing/volume_io.hpp"

#include <chrono>
#include <cstdio>

namespace regolith {

int phantom_command(const PhantomCommandOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const prep::Phantom p = prep::make_phantom(o.spec);
  prep::write_metaimage(o.out, p.gray);
  if (!o.truth.empty()) prep::write_labels(o.truth, p.truth);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t necked = 0, border = 0;
  for (const auto& g : p.grains) necked += g.necked, border += g.touches_border;
  if (!o.quiet)
    std::printf(
        "regolith phantom: %zu x %zu x %zu voxels of %.3g m, %zu grains (%zu necked, %zu cut by the border)\n"
        "  wrote %s%s%s in %.2f s\n",
        o.spec.dims.nx, o.spec.dims.ny, o.spec.dims.nz, o.spec.voxel_size, p.grains.size(), necked, border,
        o.out.string().c_str(), o.truth.empty() ? "" : " and ", o.truth.string().c_str(), wall);
  return 0;
}

}  // namespace regolith

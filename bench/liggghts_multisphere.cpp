#include "bench/liggghts_multisphere.hpp"

#include "engine/atomic_file.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace regolith::bench {

namespace {

constexpr double kDensity = 2700.0;  // the cases' grain density, kg/m^3 (bench/columns.hpp)

bool is_prime(long n) {
  for (long d = 2; d * d <= n; ++d)
    if (n % d == 0) return false;
  return n > 1;
}

}  // namespace

std::size_t write_liggghts_multisphere(const Column& column, const std::filesystem::path& dir) {
  const Simulation& sim = *column.sim;
  const auto& templates = sim.templates();
  const ClumpStore& cl = sim.clumps();
  if (cl.size() == sim.elements().size()) throw std::invalid_argument("LIGGGHTS multisphere: clumps only (B2)");
  std::vector<std::size_t> count(templates.size(), 0);
  for (TemplateId t : cl.shape) ++count[t];
  auto sphere_file = [&](std::size_t t) { return dir / ("template" + std::to_string(t + 1) + ".txt"); };
  std::filesystem::create_directories(dir);
  for (std::size_t t = 0; t < templates.size(); ++t)
    write_file_atomically(sphere_file(t), [&](std::ostream& out) {
      out.precision(17);
      for (std::size_t k = 0; k < templates[t].size(); ++k) {
        const Vec3& x = templates[t].offsets[k];
        out << x.x() << " " << x.y() << " " << x.z() << " " << templates[t].radii[k] << "\n";
      }
    });
  // LIGGGHTS asks for distinct prime seeds above 10,000: one per template, the
  // distribution's and the insertion's.
  std::vector<long> seeds;
  for (long n = 15485863; seeds.size() < templates.size() + 2; n += 2)
    if (is_prime(n)) seeds.push_back(n);
  write_file_atomically(dir / "templates.in", [&](std::ostream& out) {
    out.precision(17);
    out << "# regolith peer case B2: " << templates.size() << " clump shapes, " << cl.size() << " clumps\n";
    for (std::size_t t = 0; t < templates.size(); ++t) {
      const ClumpTemplate& tp = templates[t];
      // `use_density`: the volume follows from regolith's mass and the density, and the
      // spheres are taken as given about the centre of mass, with no Monte Carlo.
      out << "fix pt" << t + 1 << " all particletemplate/multisphere " << seeds[t]
          << " atom_type 1 volume_limit 1e-18 density constant " << kDensity << " nspheres " << tp.size()
          << " ntry 100000 spheres file " << sphere_file(t).string() << " scale 1.0 type " << t + 1 << " mass "
          << tp.mass << " inertia_tensor " << tp.inertia.x() << " 0 0 " << tp.inertia.y() << " 0 " << tp.inertia.z()
          << " use_density\n";
    }
    out << "fix pdd all particledistribution/discrete/numberbased " << seeds[templates.size()] << " "
        << templates.size();
    for (std::size_t t = 0; t < templates.size(); ++t)
      out << " pt" << t + 1 << " " << static_cast<double>(count[t]) / static_cast<double>(cl.size());
    out << "\nvariable insert_seed equal " << seeds[templates.size() + 1] << "\n";
  });
  return templates.size();
}

}  // namespace regolith::bench

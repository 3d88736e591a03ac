#include "bench/beds.hpp"

#include "engine/atomic_file.hpp"
#include "engine/lattice_fill.hpp"
#include "engine/random.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace regolith::bench {
namespace {

constexpr double kDensity = 2700.0;
constexpr double kBlockWidth = 2.0e-3;  // x period of one block, m
constexpr double kDepth = 0.4e-3;       // y period, m
constexpr std::size_t kBlockSpheres = 3000;
constexpr std::size_t kBlockClumps = 300;
constexpr double kSettleTime = 0.06;  // s

}  // namespace

ClumpTemplate ten_sphere_clump(double scale) {
  const double a = 0.075e-3 * scale, b = 0.72 * a, c = 0.69 * b;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  for (int row = 0; row < 2; ++row)
    for (int k = 0; k < 5; ++k) {
      const double x = a * (-0.6 + 0.3 * k);
      const double y = (row == 0 ? -0.35 : 0.35) * b;
      const double room = std::sqrt(std::max(0.05, 1.0 - (x * x) / (a * a) - (y * y) / (b * b)));
      centres.emplace_back(x, y, 0.0);
      radii.push_back(std::max(0.45 * c, c * room));
    }
  return ClumpTemplate::from_spheres(centres, radii, kDensity, 12);
}

namespace {

Simulation new_bed(int threads, double width) {
  SimulationParams p;  // Table 3 in SI
  p.threads = threads;
  // A quick (CI smoke) specimen is caught mid-fall, with collisions under way.
  if (quick_specimens()) p.max_initial_overlap = 0.5;
  Simulation sim(p);
  sim.add_wall(Wall{"floor", Vec3::Zero(), Vec3::UnitZ()});
  sim.set_periodic(0, 0.0, width);
  sim.set_periodic(1, 0.0, kDepth);
  sim.set_warning_handler([](const std::string&) {});
  return sim;
}

Block random_block(BedKind kind) {
  Random rng(kind == BedKind::spheres ? 11 : 12);
  Block b;
  const std::size_t count = kind == BedKind::spheres ? kBlockSpheres : kBlockClumps;
  if (kind == BedKind::spheres) {
    for (std::size_t k = 0; k < count; ++k)
      b.templates.push_back(ClumpTemplate::sphere(0.5 * rng.uniform(0.06e-3, 0.10e-3), kDensity));
  } else {
    for (int k = 0; k < 10; ++k) b.templates.push_back(ten_sphere_clump(0.85 + 0.03 * k));
  }
  std::vector<double> bounding;
  for (std::size_t k = 0; k < count; ++k) bounding.push_back(b.templates[k % b.templates.size()].bounding_radius());
  const auto placed = fill_lattice(LatticeFill{Vec3::Zero(), Vec3(kBlockWidth, kDepth, 0), 5}, bounding);
  for (std::size_t k = 0; k < count; ++k)
    b.clumps.push_back({static_cast<TemplateId>(k % b.templates.size()), placed[k].position, placed[k].orientation});
  return b;
}

}  // namespace

void save_block(const std::filesystem::path& file, const Block& b, const Simulation& sim) {
  write_file_atomically(file, [&](std::ostream& out) {
    out.precision(17);
    out << b.templates.size() << "\n";
    for (const auto& t : b.templates) {
      out << t.size() << " " << t.mass << " " << t.inertia.transpose() << "\n";
      for (std::size_t k = 0; k < t.size(); ++k) out << t.offsets[k].transpose() << " " << t.radii[k] << "\n";
    }
    out << sim.clumps().size() << "\n";
    for (std::size_t c = 0; c < sim.clumps().size(); ++c) {
      const Quat& q = sim.clumps().orientation[c];
      const Vec3 x =
          sim.clumps().position[c] - sim.periodic_box().offset(sim.periodic_box().wrap_count(sim.clumps().position[c]));
      out << sim.clumps().shape[c] << " " << x.transpose() << " " << q.w() << " " << q.x() << " " << q.y() << " "
          << q.z() << "\n";
    }
  });
}

bool load_block(const std::filesystem::path& file, Block& b) {
  std::ifstream in(file);
  if (!in) return false;
  std::size_t nt = 0;
  in >> nt;
  for (std::size_t t = 0; t < nt && in; ++t) {
    ClumpTemplate tpl;
    std::size_t n = 0;
    in >> n >> tpl.mass >> tpl.inertia.x() >> tpl.inertia.y() >> tpl.inertia.z();
    for (std::size_t k = 0; k < n; ++k) {
      Vec3 o;
      double r;
      in >> o.x() >> o.y() >> o.z() >> r;
      tpl.offsets.push_back(o);
      tpl.radii.push_back(r);
    }
    b.templates.push_back(tpl);
  }
  std::size_t nc = 0;
  in >> nc;
  for (std::size_t c = 0; c < nc && in; ++c) {
    BlockClump bc;
    double w, x, y, z;
    in >> bc.shape >> bc.position.x() >> bc.position.y() >> bc.position.z() >> w >> x >> y >> z;
    bc.orientation = Quat(w, x, y, z);
    b.clumps.push_back(bc);
  }
  return static_cast<bool>(in) && b.clumps.size() == nc && nc > 0;
}

namespace {

Block settled_block(BedKind kind, const std::filesystem::path& cache) {
  const auto file = cache / (std::string(kind == BedKind::spheres ? "bed-spheres-v1" : "bed-clumps10-v1") +
                             (quick_specimens() ? "-quick.txt" : ".txt"));
  Block b;
  if (load_block(file, b)) return b;
  b = random_block(kind);
  std::fprintf(stderr, "settling the %s block (%zu clumps) once; cached in %s\n",
               kind == BedKind::spheres ? "sphere" : "clump", b.clumps.size(), file.string().c_str());
  Simulation sim = new_bed(0, kBlockWidth);
  for (const auto& t : b.templates) sim.add_template(t);
  for (const auto& c : b.clumps) sim.add_clump(c.shape, ClumpInit{c.position, c.orientation});
  sim.initialize();
  const auto steps = static_cast<std::size_t>((quick_specimens() ? 0.002 : kSettleTime) / sim.params().time_step);
  while (sim.steps_done() < steps) sim.step(1000);
  std::fprintf(stderr, "settled: kinetic energy %.3g J after %.3f s\n", sim.kinetic_energy(), sim.time());
  std::filesystem::create_directories(cache);
  save_block(file, b, sim);
  Block loaded;
  load_block(file, loaded);
  return loaded;
}

}  // namespace

bool quick_specimens() { return std::getenv("REGOLITH_BENCH_QUICK") != nullptr; }

std::size_t block_elements(BedKind kind) { return kind == BedKind::spheres ? kBlockSpheres : 10 * kBlockClumps; }

std::unique_ptr<Simulation> make_bed(const BedSpec& spec, const std::filesystem::path& cache) {
  const Block b = settled_block(spec.kind, cache);
  auto sim = std::make_unique<Simulation>(new_bed(spec.threads, kBlockWidth * static_cast<double>(spec.tiles)));
  for (const auto& t : b.templates) sim->add_template(t);
  for (std::size_t tile = 0; tile < spec.tiles; ++tile)
    for (const auto& c : b.clumps)
      sim->add_clump(c.shape,
                     ClumpInit{c.position + Vec3(kBlockWidth * static_cast<double>(tile), 0, 0), c.orientation});
  sim->initialize();
  return sim;
}

}  // namespace regolith::bench

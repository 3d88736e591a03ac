#include "bench/columns.hpp"

#include "engine/atomic_file.hpp"
#include "engine/lattice_fill.hpp"
#include "engine/random.hpp"
#include "engine/spatial_order.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace regolith::bench {
namespace {

constexpr double kDensity = 2700.0;
constexpr double kDepth = 0.4e-3;   // y period of the settled column, m
constexpr double kAspect = 1.3;     // settled height / width
constexpr double kPacking = 0.58;   // solid fraction assumed to size the width
constexpr double kFallSpeed = 0.3;  // m/s, initial downward speed (shortens the settling)
constexpr double kRestTime = 0.04;  // s after the top of the column has landed
constexpr std::size_t kLargestSettled = 30000;

std::size_t clumps_for(BedKind kind, std::size_t elements) {
  return kind == BedKind::spheres ? elements : elements / 10;
}

// Width W such that the settled column is about kAspect times as high as wide.
double column_width(const Block& b) {
  double solid = 0.0;
  for (const BlockClump& c : b.clumps) solid += b.templates[c.shape].mass / kDensity;
  return std::sqrt(solid / (kPacking * kDepth * kAspect));
}

Simulation column_sim(int threads, double width, double depth, double skin = 0.0) {
  SimulationParams p;  // Table 3 in SI, dt 1e-6 s, gravity 9.81
  p.threads = threads;
  p.skin = skin;
  // The engine's refusal of overlaps above 1% of the smaller radius guards
  // placements made by hand. A column this engine settled under gravity holds
  // deeper static overlaps at the foot of its force chains with Table 3's soft
  // kn = 10 N/m: 1.34% (4.0e-7 m) in the 30,000-sphere B1 column, which then
  // could not be reloaded from its own cache. 5% admits such a bed and still
  // refuses a placement error. A quick (CI smoke) specimen is caught mid-fall,
  // with collisions under way.
  p.max_initial_overlap = quick_specimens() ? 0.5 : 0.05;
  Simulation sim(p);
  sim.add_wall(Wall{"floor", Vec3::Zero(), Vec3::UnitZ()});
  sim.add_wall(Wall{"back", Vec3::Zero(), Vec3::UnitX()});
  sim.add_wall(Wall{"gate", Vec3(width, 0, 0), -Vec3::UnitX()});
  sim.set_periodic(1, 0.0, depth);
  sim.set_warning_handler([](const std::string&) {});
  return sim;
}

Block random_column(BedKind kind, std::size_t elements) {
  Random rng(kind == BedKind::spheres ? 21 : 22);
  Block b;
  const std::size_t count = clumps_for(kind, elements);
  if (kind == BedKind::spheres) {
    for (std::size_t k = 0; k < count; ++k)
      b.templates.push_back(ClumpTemplate::sphere(0.5 * rng.uniform(0.06e-3, 0.10e-3), kDensity));
  } else {
    for (int k = 0; k < 10; ++k) b.templates.push_back(ten_sphere_clump(0.85 + 0.03 * k));
  }
  for (std::size_t k = 0; k < count; ++k)
    b.clumps.push_back({static_cast<TemplateId>(k % b.templates.size()), Vec3::Zero(), Quat::Identity()});
  const double width = column_width(b);
  std::vector<double> bounding;
  for (const BlockClump& c : b.clumps) bounding.push_back(b.templates[c.shape].bounding_radius());
  const auto placed = fill_lattice(LatticeFill{Vec3::Zero(), Vec3(width, kDepth, 0), 7}, bounding);
  for (std::size_t k = 0; k < count; ++k) {
    b.clumps[k].position = placed[k].position;
    b.clumps[k].orientation = placed[k].orientation;
  }
  return b;
}

Block settled_column(BedKind kind, std::size_t elements, const std::filesystem::path& cache) {
  const auto file = cache / ("column-" + std::string(kind == BedKind::spheres ? "spheres" : "clumps10") + "-" +
                             std::to_string(elements) + (quick_specimens() ? "-v1-quick.txt" : "-v1.txt"));
  Block b;
  if (load_block(file, b)) return b;
  b = random_column(kind, elements);
  const double width = column_width(b);
  Simulation sim = column_sim(0, width, kDepth);
  for (const auto& t : b.templates) sim.add_template(t);
  double top = 0.0;
  for (const auto& c : b.clumps) {
    sim.add_clump(c.shape, ClumpInit{c.position, c.orientation, Vec3(0, 0, -kFallSpeed)});
    top = std::max(top, c.position.z());
  }
  sim.initialize();
  // Time for the top layer to reach the floor in free fall from kFallSpeed.
  const double g = 9.81;
  const double landing = (-kFallSpeed + std::sqrt(kFallSpeed * kFallSpeed + 2.0 * g * top)) / g;
  const double end = quick_specimens() ? 0.002 : landing + kRestTime;
  std::fprintf(stderr, "settling the %s column (%zu clumps, %zu elements, W = %.3g mm) for %.3f s once; cached in %s\n",
               kind == BedKind::spheres ? "sphere" : "clump", b.clumps.size(), sim.elements().size(), width * 1e3, end,
               file.string().c_str());
  while (sim.time() < end) {
    sim.step(5000);
    std::fprintf(stderr, "  t = %.3f s, kinetic energy %.3g J\n", sim.time(), sim.kinetic_energy());
  }
  std::filesystem::create_directories(cache);
  save_block(file, b, sim);
  Block loaded;
  if (!load_block(file, loaded)) throw std::runtime_error("cannot read back " + file.string());
  return loaded;
}

}  // namespace

BedKind parse_kind(const std::string& name) {
  if (name == "spheres" || name == "B1") return BedKind::spheres;
  if (name == "clumps10" || name == "B2") return BedKind::clumps10;
  throw std::invalid_argument("unknown kind '" + name + "' (spheres|clumps10)");
}

Phase parse_phase(const std::string& name) {
  if (name == "settled") return Phase::settled;
  if (name == "flowing") return Phase::flowing;
  throw std::invalid_argument("unknown phase '" + name + "' (settled|flowing)");
}

Column make_column(const ColumnSpec& spec, const std::filesystem::path& cache) {
  const std::size_t settled_elements = std::min(spec.elements, kLargestSettled);
  if (spec.elements % settled_elements != 0 || (spec.kind == BedKind::clumps10 && settled_elements % 10 != 0))
    throw std::invalid_argument("column sizes: 3,000, 30,000 or multiples of 30,000 elements");
  const std::size_t tiles = spec.elements / settled_elements;
  const Block b = settled_column(spec.kind, settled_elements, cache);
  Column col;
  col.width = column_width(b);
  col.depth = kDepth * static_cast<double>(tiles);
  col.sim = std::make_unique<Simulation>(column_sim(spec.threads, col.width, col.depth, spec.skin));
  for (const auto& t : b.templates) col.sim->add_template(t);
  // The grains of all tiles in space-filling-curve order, as a program that
  // embeds the engine should add them (engine/spatial_order.hpp): a grain's
  // neighbours then sit near it in memory, across tiles too.
  std::vector<BlockClump> all;
  for (std::size_t tile = 0; tile < tiles; ++tile)
    for (const auto& c : b.clumps)
      all.push_back({c.shape, c.position + Vec3(0, kDepth * static_cast<double>(tile), 0), c.orientation});
  std::vector<Vec3> centres;
  double bounding_sum = 0.0;
  for (const BlockClump& c : all) {
    centres.push_back(c.position);
    bounding_sum += b.templates[c.shape].bounding_radius();
  }
  for (std::size_t k : spatial_order(centres, 2.0 * bounding_sum / static_cast<double>(all.size())))
    col.sim->add_clump(all[k].shape, ClumpInit{all[k].position, all[k].orientation});
  if (spec.phase == Phase::flowing) col.sim->remove_wall_at(2, 0.0);
  col.sim->initialize();
  return col;
}

std::size_t write_liggghts_data(const Column& column, const std::filesystem::path& file) {
  const Simulation& sim = *column.sim;
  const ElementStore& el = sim.elements();
  if (sim.clumps().size() != el.size()) throw std::invalid_argument("LIGGGHTS data: spheres only (B1)");
  double zmax = 0.0, rmax = 0.0;
  for (std::size_t e = 0; e < el.size(); ++e) {
    zmax = std::max(zmax, el.position[e].z());
    rmax = std::max(rmax, el.radius[e]);
  }
  write_file_atomically(file, [&](std::ostream& out) {
    out.precision(17);
    out << "LIGGGHTS data file: regolith peer case B1, " << el.size() << " spheres\n\n"
        << el.size() << " atoms\n1 atom types\n\n"
        << -2.0 * rmax << " " << column.width + 2.0 * rmax << " xlo xhi\n"
        << 0.0 << " " << column.depth << " ylo yhi\n"
        << -2.0 * rmax << " " << zmax + 2.0 * rmax << " zlo zhi\n\nAtoms\n\n";
    for (std::size_t e = 0; e < el.size(); ++e) {
      Vec3 x = el.position[e];
      x.y() -= column.depth * std::floor(x.y() / column.depth);
      out << e + 1 << " 1 " << 2.0 * el.radius[e] << " " << kDensity << " " << x.x() << " " << x.y() << " " << x.z()
          << "\n";
    }
  });
  return el.size();
}

std::size_t write_lammps_data(const Column& column, const std::filesystem::path& file,
                              const std::filesystem::path& rigid_file) {
  const Simulation& sim = *column.sim;
  const ElementStore& el = sim.elements();
  const ClumpStore& cl = sim.clumps();
  const double depth = column.depth;
  auto wrap = [depth](double y) { return static_cast<int>(std::floor(y / depth)); };
  // A clump's centre of mass moved into the period; its spheres follow it unwrapped.
  auto centre_in_period = [&](ClumpId c) {
    Vec3 x = cl.position[c];
    x.y() -= depth * wrap(x.y());
    return x;
  };
  double zmax = 0.0, rmax = 0.0;
  for (std::size_t e = 0; e < el.size(); ++e) {
    zmax = std::max(zmax, el.position[e].z());
    rmax = std::max(rmax, el.radius[e]);
  }
  const bool rigid = cl.size() != el.size();
  write_file_atomically(file, [&](std::ostream& out) {
    out.precision(17);
    out << "LAMMPS data file: regolith peer case " << (rigid ? "B2, " : "B1, ") << el.size() << " spheres in "
        << cl.size() << " clumps\n\n"
        << el.size() << " atoms\n1 atom types\n\n"
        << -2.0 * rmax << " " << column.width + 2.0 * rmax << " xlo xhi\n"
        << 0.0 << " " << depth << " ylo yhi\n"
        << -2.0 * rmax << " " << zmax + 2.0 * rmax << " zlo zhi\n\nAtoms # sphere\n\n";
    for (ClumpId c = 0; c < cl.size(); ++c) {
      // Each sphere where the rigid body puts it, then into the period with its image flag.
      const Vec3 centre = centre_in_period(c);
      const Mat3 rotation = cl.orientation[c].toRotationMatrix();
      for (std::uint32_t k = 0; k < cl.element_count[c]; ++k) {
        const ElementId e = cl.first_element[c] + k;
        Vec3 x = centre + rotation * el.body_offset[e];
        const int image = wrap(x.y());
        x.y() -= depth * image;
        out << e + 1 << " 1 " << 2.0 * el.radius[e] << " " << kDensity << " " << x.x() << " " << x.y() << " " << x.z()
            << " 0 " << image << " 0\n";
      }
    }
    out << "\nMolecules\n\n";
    for (ClumpId c = 0; c < cl.size(); ++c)
      for (std::uint32_t k = 0; k < cl.element_count[c]; ++k)
        out << cl.first_element[c] + k + 1 << " " << c + 1 << "\n";
  });
  if (rigid)
    write_file_atomically(rigid_file, [&](std::ostream& out) {
      out.precision(17);
      out << "# regolith peer case B2: mass, centre of mass, inertia tensor (world frame), velocity, angular "
             "momentum, image of each clump\n"
          << cl.size() << "\n";
      for (ClumpId c = 0; c < cl.size(); ++c) {
        const Vec3 centre = centre_in_period(c);
        const Mat3 rotation = cl.orientation[c].toRotationMatrix();
        const Mat3 inertia = rotation * cl.inertia[c].asDiagonal() * rotation.transpose();
        out << c + 1 << " " << cl.mass[c] << " " << centre.x() << " " << centre.y() << " " << centre.z() << " "
            << inertia(0, 0) << " " << inertia(1, 1) << " " << inertia(2, 2) << " " << inertia(0, 1) << " "
            << inertia(0, 2) << " " << inertia(1, 2) << " 0 0 0 0 0 0 0 0 0\n";
      }
    });
  return el.size();
}

}  // namespace regolith::bench

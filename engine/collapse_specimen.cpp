#include "engine/collapse_specimen.hpp"

#include "engine/grain_library_templates.hpp"
#include "engine/random.hpp"
#include "engine/random_placement.hpp"
#include "engine/scenario_keys.hpp"
#include "engine/spatial_order.hpp"
#include "engine/stability.hpp"
#include "preprocessing/default_library.hpp"
#include "preprocessing/grain_library.hpp"
#include "preprocessing/hdf5_file.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>

namespace regolith {
namespace {

// The paper's 600-grain specimen; other counts keep its aspect and depth.
constexpr double kPaperWidth = 1.0e-3, kPaperHeight = 1.3e-3, kPaperDepth = 0.2e-3, kPaperGrains = 600.0;

prep::GrainLibrary load_library(const CollapseScenario& s, std::string& source) {
  const std::lock_guard lock(prep::hdf5_mutex());
  if (s.library.empty()) {
    prep::DefaultLibrarySpec spec;
    spec.spheres = s.elements == 1 ? spec.spheres : s.elements;
    source = "builtin (synthetic FJS-1-like phantom, " + std::to_string(spec.spheres) + " spheres per grain)";
    return prep::default_grain_library(default_cache_directory(), Executor(0), spec);
  }
  source = s.library.string();
  prep::GrainLibrary lib;
  try {
    lib = prep::read_grain_library(s.library);
  } catch (const std::exception& e) {
    throw ScenarioError(std::string("library: ") + e.what());
  }
  if (lib.grains.empty()) throw ScenarioError("library: " + source + " holds no grains");
  if (s.elements != 1 && lib.spheres_per_grain != s.elements)
    throw ScenarioError("elements: " + std::to_string(s.elements) + " spheres per grain asked, but " + source +
                        " holds " + std::to_string(lib.spheres_per_grain) +
                        "-sphere clumps (fit one with `regolith clump --spheres " + std::to_string(s.elements) +
                        "`, or set elements = 1 for spheres)");
  return lib;
}

// Cycles through random permutations of the library, so every entry is used
// about equally often.
std::vector<std::size_t> draw_grains(std::size_t count, std::size_t library_size, Random& rng) {
  std::vector<std::size_t> out;
  std::vector<std::size_t> perm(library_size);
  while (out.size() < count) {
    for (std::size_t k = 0; k < library_size; ++k) perm[k] = k;
    for (std::size_t k = library_size; k > 1; --k)
      std::swap(perm[k - 1], perm[static_cast<std::size_t>(rng.uniform() * static_cast<double>(k))]);
    for (std::size_t k = 0; k < library_size && out.size() < count; ++k) out.push_back(perm[k]);
  }
  return out;
}

// Eq. 2 of the paper inverted: the damping ratio h for restitution e, then cn.
double normal_damping_for_restitution(double e, double kn, double mass) {
  const double l = std::log(e);
  const double h = -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  return 2.0 * h * std::sqrt(kn * mass);
}

}  // namespace

std::filesystem::path default_cache_directory() {
  if (const char* d = std::getenv("REGOLITH_CACHE"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::filesystem::path(d) / "regolith";
  if (const char* d = std::getenv("HOME"); d && *d) return std::filesystem::path(d) / ".cache" / "regolith";
  return std::filesystem::temp_directory_path() / "regolith-cache";
}

CollapseSpecimen build_collapse_specimen(const CollapseScenario& s, int threads) {
  CollapseSpecimen out;
  const prep::GrainLibrary lib = load_library(s, out.library_source);
  Random rng(s.seed);
  out.library_index = draw_grains(s.grains, lib.grains.size(), rng);
  out.grains = s.grains;

  const double f = std::sqrt(static_cast<double>(s.grains) / kPaperGrains);
  const double width = s.width > 0.0 ? s.width : kPaperWidth * f;
  const double height = s.height > 0.0 ? s.height : kPaperHeight * f;
  const double depth = s.depth > 0.0 ? s.depth : kPaperDepth;
  double drawn_volume = 0.0;
  for (std::size_t k : out.library_index) drawn_volume += lib.grains[k].mass.volume;
  // Grain sizes chosen so the grains fill the nominal specimen at the solid fraction.
  const double fit = std::cbrt(s.solid_fraction * width * height * depth / drawn_volume);
  const double scale = fit * s.size_scale;
  out.grain_scale = scale;
  out.width = width * s.size_scale;
  out.height = height * s.size_scale;
  out.depth = depth * s.size_scale;

  // One engine template per library entry, scaled; spheres of the equivalent
  // diameter when elements = 1.
  const double density_ratio = s.density / lib.density;
  std::vector<ClumpTemplate> shapes;
  std::vector<double> equivalent_diameter;
  for (const auto& g : lib.grains) {
    const double r_eq = std::cbrt(3.0 * g.mass.volume / (4.0 * std::numbers::pi)) * scale;
    equivalent_diameter.push_back(2.0 * r_eq);
    if (s.elements == 1) {
      shapes.push_back(ClumpTemplate::sphere(r_eq, s.density));
      continue;
    }
    ClumpTemplate t = clump_template_from_grain(g);
    for (auto& o : t.offsets) o *= scale;
    for (auto& r : t.radii) r *= scale;
    t.mass *= scale * scale * scale * density_ratio;
    t.inertia *= scale * scale * scale * scale * scale * density_ratio;
    shapes.push_back(std::move(t));
  }

  double mass_sum = 0.0, diameter_sum = 0.0, es_sum = 0.0;
  for (std::size_t k : out.library_index) {
    mass_sum += shapes[k].mass;
    diameter_sum += equivalent_diameter[k];
    es_sum += lib.grains[k].surface_error;
    const double v = lib.grains[k].mass.volume * scale * scale * scale;
    out.solid_volume += v;
    out.clump_volume += s.elements == 1 ? v : v * lib.grains[k].volume_ratio;
    out.energy_scale += shapes[k].mass * std::max(s.gravity, 1e-3) * equivalent_diameter[k];
  }
  const double n = static_cast<double>(s.grains);
  out.mean_mass = mass_sum / n;
  out.mean_diameter = diameter_sum / n;
  out.library_mean_surface_error = s.elements == 1 ? 0.0 : es_sum / n;

  SimulationParams params = s.params;
  params.contact.kn *= s.stiffness_scale;
  params.contact.kt *= s.stiffness_scale;
  params.threads = threads;
  params.gravity = Vec3(0.0, 0.0, -s.gravity);
  if (s.restitution > 0.0)
    params.contact.cn = normal_damping_for_restitution(s.restitution, params.contact.kn, out.mean_mass);
  if (params.time_step == 0.0) {
    // "auto": the paper's 1e-6 s where it is stable, else just under half of the
    // single-contact limit of the templates drawn (where the engine would warn).
    std::vector<ClumpTemplate> used;
    std::vector<std::uint8_t> seen(shapes.size(), 0);
    for (std::size_t k : out.library_index)
      if (!seen[k]) {
        seen[k] = 1;
        used.push_back(shapes[k]);
      }
    params.time_step = std::min(1.0e-6, 0.45 * time_step_limit(used, params.contact).time_step);
  }
  if (params.skin == 0.0) {
    // The engine's default skin follows the smallest element, which in a clump
    // library can be a tenth of the typical one; rebuilding the contact list for
    // it would dominate the run. A tenth of the mean element radius instead:
    // moving grains get margins for their speed anyway, and a thinner skin
    // leaves fewer apart pairs for the pair pass and the sums (C's settling
    // and flow 11-13% faster than with a fifth, docs/benchmark-history.md, twelfth
    // round). The skin changes no result, only the run time.
    double radius_sum = 0.0;
    std::size_t count = 0;
    for (std::size_t k : out.library_index)
      for (double r : shapes[k].radii) {
        radius_sum += r;
        ++count;
      }
    params.skin = 0.1 * radius_sum / static_cast<double>(count);
  }
  auto sim = std::make_unique<Simulation>(params);
  std::vector<TemplateId> ids;
  for (auto& t : shapes) ids.push_back(sim->add_template(std::move(t)));

  // The fixed floor layer of "full": touching spheres of the mean equivalent
  // diameter on a square lattice, from the back wall to floor.length.
  std::vector<Vec3> floor_centres;
  const double floor_r = 0.5 * out.mean_diameter;
  out.floor_length = s.floor_length > 0.0 ? s.floor_length * s.size_scale : 4.0 * out.width;
  if (s.floor == FloorKind::full) {
    const double length = out.floor_length;
    const int nx = std::max(1, static_cast<int>(std::floor(length / (2.0 * floor_r))));
    const int ny = std::max(1, static_cast<int>(std::floor(out.depth / (2.0 * floor_r))));
    const double dy = out.depth / ny;
    for (int ix = 0; ix < nx; ++ix)
      for (int iy = 0; iy < ny; ++iy)
        floor_centres.emplace_back((2 * ix + 1) * floor_r, (iy + 0.5 + 0.5 * (ix % 2)) * dy, floor_r);
  }

  std::vector<double> bounding;
  for (std::size_t k : out.library_index) bounding.push_back(sim->templates()[ids[k]].bounding_radius());
  PlacementBox box;
  box.width = out.width;
  box.depth = out.depth;
  box.floor = floor_centres.empty() ? 0.0 : 2.0 * floor_r;
  // Bounding spheres fill about a third of the box they are dropped into.
  double bounding_volume = 0.0;
  for (double r : bounding) bounding_volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  box.height = box.floor + bounding_volume / (0.3 * out.width * out.depth);
  box.seed = s.seed + 1;
  const std::vector<Vec3> centres = place_spheres(box, bounding);
  // Grains are added along a space-filling curve, not in the random order they
  // were placed in, so that neighbours are near in memory (a grain's diameter per
  // cell); library_index follows, so that it stays indexed by clump.
  double bounding_sum = 0.0;
  for (double r : bounding) bounding_sum += r;
  const std::vector<std::size_t> order =
      spatial_order(centres, 2.0 * bounding_sum / static_cast<double>(bounding.size()));
  std::vector<std::size_t> drawn(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    drawn[k] = out.library_index[order[k]];
    ClumpInit init;
    init.position = centres[order[k]];
    init.orientation = rng.orientation();
    sim->add_clump(ids[drawn[k]], init);
  }
  out.library_index = std::move(drawn);
  if (!floor_centres.empty()) {
    const TemplateId floor_sphere = sim->add_template(ClumpTemplate::sphere(floor_r, s.density));
    for (const Vec3& c : floor_centres) {
      ClumpInit init;
      init.position = c;
      init.fixed = true;
      sim->add_clump(floor_sphere, init);
    }
    out.floor_spheres = floor_centres.size();
  }

  sim->add_wall(Wall{"floor", Vec3::Zero(), Vec3::UnitZ()});
  sim->add_wall(Wall{"back wall", Vec3::Zero(), Vec3::UnitX()});
  Wall gate{"gate", Vec3(out.width, 0, 0), -Vec3::UnitX()};
  // A plate spanning the column's height and depth (and far beyond): it only
  // has to hold the column until it is removed.
  // With a fixed floor layer the gate stands on it rather than cutting through it.
  gate.lo = Vec3(out.width, -1.0, box.floor);
  gate.hi = Vec3(out.width, 1.0, 1.0);
  out.gate_wall = sim->add_wall(gate);
  sim->set_periodic(1, 0.0, out.depth);
  sim->initialize();
  out.sim = std::move(sim);
  return out;
}

}  // namespace regolith

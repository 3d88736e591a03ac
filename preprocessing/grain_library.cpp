#include "preprocessing/grain_library.hpp"

#include "engine/atomic_file.hpp"
#include "preprocessing/hdf5_file.hpp"

#include <iomanip>
#include <ostream>

#include <optional>
#include <stdexcept>

namespace regolith::prep {
namespace {

constexpr const char* kFormat = "regolith grain library";
constexpr double kVersion = 1.0;

struct Slot {
  std::optional<GrainTemplate> fitted;
  std::string skipped;
};

Slot fit_one(const LabelVolume& labels, const GrainMeasure& m, const VoxelBox& box, const LibraryBuildSettings& s,
             const ClumpMethod& method) {
  Slot slot;
  if (m.touches_border && !s.include_border_grains) {
    slot.skipped = "cut by the field of view";
    return slot;
  }
  if (box.voxels == 0) {
    slot.skipped = "not in the label volume";
    return slot;
  }
  const GrainVoxels g = extract_grain(labels, m.label, box.lo, box.hi);
  if (auto why = degenerate_reason(g, s.fit.min_voxels)) {
    slot.skipped = *why;
    return slot;
  }
  const SurfacePoints surface = surface_points(g);
  const ClumpFit fit = method.fit(g, surface, s.fit);
  GrainTemplate t;
  t.label = m.label;
  t.mass = mass_properties(g, s.density);
  const double h = labels.voxel_size;
  for (const auto& sp : fit.spheres) {
    const Eigen::Vector3d p = voxel_to_metres(sp.centre, h);
    t.centres_source.push_back(p);
    t.centres.push_back(to_body_frame(t.mass, p));
    t.radii.push_back(sp.radius * h);
  }
  t.equivalent_radius = equivalent_radius(g.voxels) * h;
  t.surface_error = fit.surface_error;
  t.volume_ratio = clump_volume_ratio(g, fit.spheres);
  t.b_over_a = m.b_over_a;
  t.c_over_b = m.c_over_b;
  t.iterations = fit.iterations;
  t.converged = fit.converged;
  slot.fitted = std::move(t);
  return slot;
}

template <class T, class F>
std::vector<T> column(const GrainLibrary& lib, F f) {
  std::vector<T> out;
  for (const auto& g : lib.grains) f(g, out);
  return out;
}

void put(Hdf5File& f, const std::string& name, const std::vector<double>& v, std::vector<std::size_t> shape,
         const char* units) {
  f.write<double>(name, std::span<const double>(v), shape);
  f.write_attribute(name, "units", units);
}

void push3(std::vector<double>& out, const Eigen::Vector3d& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }
void push33(std::vector<double>& out, const Eigen::Matrix3d& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
}

}  // namespace

LibraryBuild build_grain_library(const LabelVolume& labels, std::span<const GrainMeasure> grains,
                                 const LibraryBuildSettings& s, const Executor& exec) {
  const ClumpMethod* method = find_clump_method(s.method);
  if (!method) throw std::invalid_argument("clump: unknown method '" + s.method + "'");
  if (s.fit.spheres < 1) throw std::invalid_argument("clump: the number of spheres must be at least 1");
  if (!(s.density > 0.0)) throw std::invalid_argument("clump: density must be > 0");
  if (!(labels.voxel_size > 0.0)) throw std::invalid_argument("clump: the label volume has no voxel size");
  const std::vector<VoxelBox> boxes = label_boxes(labels);
  std::vector<Slot> slots(grains.size());
  exec.for_each(grains.size(), 1, [&](std::size_t i) {
    const VoxelBox box = grains[i].label < boxes.size() ? boxes[grains[i].label] : VoxelBox{};
    slots[i] = fit_one(labels, grains[i], box, s, *method);
  });
  LibraryBuild out;
  out.library.method = s.method;
  out.library.spheres_per_grain = s.fit.spheres;
  out.library.density = s.density;
  out.library.voxel_size = labels.voxel_size;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    if (slots[i].fitted)
      out.library.grains.push_back(std::move(*slots[i].fitted));
    else
      out.skipped.push_back({grains[i].label, slots[i].skipped});
  }
  return out;
}

void write_grain_library(const std::filesystem::path& path, const GrainLibrary& lib) {
  if (lib.grains.empty()) throw std::runtime_error(path.string() + ": no grains to write (every grain was skipped)");
  Hdf5File f = Hdf5File::create(path);
  f.write_attribute("/", "format", kFormat);
  f.write_attribute("/", "version", kVersion);
  f.write_attribute("/", "method", lib.method);
  f.write_attribute("/", "spheres_per_grain", double(lib.spheres_per_grain));
  f.write_attribute("/", "density", lib.density);
  f.write_attribute("/", "density_units", "kg/m^3");
  f.write_attribute("/", "voxel_size", lib.voxel_size);
  f.write_attribute("/", "voxel_size_units", "m");
  f.write_attribute("/", "source", lib.source);
  const std::size_t n = lib.grains.size();
  std::vector<std::uint32_t> label;
  std::vector<std::uint64_t> first{0};
  std::vector<std::int32_t> iterations;
  std::vector<std::uint8_t> converged;
  std::vector<double> body, source, radius;
  for (const auto& g : lib.grains) {
    label.push_back(g.label);
    first.push_back(first.back() + g.radii.size());
    iterations.push_back(g.iterations);
    converged.push_back(g.converged ? 1 : 0);
    for (std::size_t k = 0; k < g.radii.size(); ++k) {
      push3(body, g.centres[k]);
      push3(source, g.centres_source[k]);
      radius.push_back(g.radii[k]);
    }
  }
  f.write<std::uint32_t>("/grains/label", label);
  f.write_attribute("/grains/label", "units", "grain id in the source GRAINS.h5");
  f.write<std::uint64_t>("/grains/first_sphere", first);
  f.write_attribute("/grains/first_sphere", "units", "index into /spheres");
  f.write<std::int32_t>("/grains/iterations", iterations);
  f.write_attribute("/grains/iterations", "units", "pseudo-time steps of the fit");
  f.write<std::uint8_t>("/grains/converged", converged);
  f.write_attribute("/grains/converged", "units", "1: the fit met its convergence criterion");
  auto scalar = [&](const char* name, const char* units, auto get) {
    put(f, name, column<double>(lib, [&](const GrainTemplate& g, auto& o) { o.push_back(get(g)); }), {n}, units);
  };
  scalar("/grains/mass", "kg", [](const GrainTemplate& g) { return g.mass.mass; });
  scalar("/grains/volume", "m^3", [](const GrainTemplate& g) { return g.mass.volume; });
  scalar("/grains/equivalent_radius", "m", [](const GrainTemplate& g) { return g.equivalent_radius; });
  scalar("/grains/surface_error", "1", [](const GrainTemplate& g) { return g.surface_error; });
  scalar("/grains/volume_ratio", "1", [](const GrainTemplate& g) { return g.volume_ratio; });
  scalar("/grains/b_over_a", "1", [](const GrainTemplate& g) { return g.b_over_a; });
  scalar("/grains/c_over_b", "1", [](const GrainTemplate& g) { return g.c_over_b; });
  put(f, "/grains/centre_of_mass",
      column<double>(lib, [](const GrainTemplate& g, auto& o) { push3(o, g.mass.centre_of_mass); }), {n, 3}, "m");
  put(f, "/grains/inertia", column<double>(lib, [](const GrainTemplate& g, auto& o) { push33(o, g.mass.inertia); }),
      {n, 3, 3}, "kg m^2");
  put(f, "/grains/principal_moments",
      column<double>(lib, [](const GrainTemplate& g, auto& o) { push3(o, g.mass.principal_moments); }), {n, 3},
      "kg m^2");
  put(f, "/grains/principal_axes",
      column<double>(lib, [](const GrainTemplate& g, auto& o) { push33(o, g.mass.principal_axes); }), {n, 3, 3},
      "1 (columns are the axes)");
  const std::size_t m = radius.size();
  put(f, "/spheres/centre_body", body, {m, 3}, "m");
  put(f, "/spheres/centre_source", source, {m, 3}, "m");
  put(f, "/spheres/radius", radius, {m}, "m");
  f.commit();
}

GrainLibrary read_grain_library(const std::filesystem::path& path) {
  const Hdf5File f = Hdf5File::open(path);
  const std::string where = path.string() + ": ";
  if (f.read_string_attribute("/", "format").value_or("") != kFormat)
    throw InputError(where + "not a regolith grain library (no format attribute '" + kFormat + "')");
  GrainLibrary lib;
  lib.method = f.read_string_attribute("/", "method").value_or("");
  lib.source = f.read_string_attribute("/", "source").value_or("");
  auto number = [&](const char* name) {
    const auto v = f.read_double_attribute("/", name);
    if (!v || v->empty()) throw InputError(where + "no attribute " + name);
    return (*v)[0];
  };
  lib.spheres_per_grain = int(number("spheres_per_grain"));
  lib.density = number("density");
  lib.voxel_size = number("voxel_size");
  const auto label = f.read<std::uint32_t>("/grains/label");
  const auto first = f.read<std::uint64_t>("/grains/first_sphere");
  const auto iterations = f.read<std::int32_t>("/grains/iterations");
  const auto converged = f.read<std::uint8_t>("/grains/converged");
  const auto mass = f.read<double>("/grains/mass"), volume = f.read<double>("/grains/volume");
  const auto req = f.read<double>("/grains/equivalent_radius"), es = f.read<double>("/grains/surface_error");
  const auto ratio = f.read<double>("/grains/volume_ratio"), ba = f.read<double>("/grains/b_over_a");
  const auto cb = f.read<double>("/grains/c_over_b"), com = f.read<double>("/grains/centre_of_mass");
  const auto inertia = f.read<double>("/grains/inertia"), moments = f.read<double>("/grains/principal_moments");
  const auto axes = f.read<double>("/grains/principal_axes");
  const auto body = f.read<double>("/spheres/centre_body"), source = f.read<double>("/spheres/centre_source");
  const auto radius = f.read<double>("/spheres/radius");
  const std::size_t n = label.size(), m = radius.size();
  for (const std::size_t size : {iterations.size(), converged.size(), mass.size(), volume.size(), req.size(), es.size(),
                                 ratio.size(), ba.size(), cb.size()})
    if (size != n) throw InputError(where + "/grains datasets have different lengths");
  if (first.size() != n + 1 || first.front() != 0 || first.back() != m || com.size() != 3 * n ||
      moments.size() != 3 * n || inertia.size() != 9 * n || axes.size() != 9 * n || body.size() != 3 * m ||
      source.size() != 3 * m)
    throw InputError(where + "/grains or /spheres datasets have inconsistent shapes");
  auto vec = [](const std::vector<double>& v, std::size_t k) {
    return Eigen::Vector3d(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
  };
  auto mat = [](const std::vector<double>& v, std::size_t k) {
    Eigen::Matrix3d out;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out(r, c) = v[9 * k + 3 * r + c];
    return out;
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (first[k] > first[k + 1] || first[k] == first[k + 1])
      throw InputError(where + "grain " + std::to_string(label[k]) + " has no spheres");
    GrainTemplate g;
    g.label = label[k];
    for (std::size_t s = first[k]; s < first[k + 1]; ++s) {
      g.centres.push_back(vec(body, s));
      g.centres_source.push_back(vec(source, s));
      g.radii.push_back(radius[s]);
    }
    g.mass = {mass[k], volume[k], vec(com, k), mat(inertia, k), vec(moments, k), mat(axes, k)};
    g.equivalent_radius = req[k];
    g.surface_error = es[k];
    g.volume_ratio = ratio[k];
    g.b_over_a = ba[k];
    g.c_over_b = cb[k];
    g.iterations = iterations[k];
    g.converged = converged[k] != 0;
    lib.grains.push_back(std::move(g));
  }
  return lib;
}

void write_clumps_csv(const std::filesystem::path& path, const GrainLibrary& lib) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "label,x,y,z,r\n" << std::setprecision(9);
    const double h = lib.voxel_size;
    for (const auto& g : lib.grains)
      for (std::size_t k = 0; k < g.radii.size(); ++k) {
        const Eigen::Vector3d p = g.centres_source[k] / h - Eigen::Vector3d::Constant(0.5);
        out << g.label << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << g.radii[k] / h << '\n';
      }
  });
}

}  // namespace regolith::prep

#include "preprocessing/grain_file.hpp"

#include "preprocessing/hdf5_file.hpp"

namespace regolith::prep {
namespace {

template <class T, class F>
std::vector<T> column(const std::vector<GrainMeasure>& grains, F&& value) {
  std::vector<T> out;
  out.reserve(grains.size());
  for (const GrainMeasure& g : grains) out.push_back(static_cast<T>(value(g)));
  return out;
}

template <class T>
void put(Hdf5File& f, const std::string& name, const std::vector<T>& data, std::vector<std::size_t> shape,
         const char* units, const char* meaning) {
  f.write<T>(name, std::span<const T>(data), shape);
  f.write_attribute(name, "units", units);
  f.write_attribute(name, "description", meaning);
}

}  // namespace

void write_grain_file(const std::filesystem::path& path, const SegmentResult& r, const GrainFileInfo& info) {
  Hdf5File f = Hdf5File::create(path);
  const Dims d = r.labels.dims;
  f.write<std::uint32_t>("/labels", std::span<const std::uint32_t>(r.labels.data), {d.nz, d.ny, d.nx},
                         Hdf5Storage{4, {}});
  f.write_attribute("/labels", "voxel_size", r.labels.voxel_size);
  f.write_attribute("/labels", "units", "grain id (0 = void or outside the vessel)");
  f.write_attribute("/labels", "axes", "shape (nz, ny, nx): x fastest, then y, then z");
  f.write_attribute("/", "voxel_size", r.labels.voxel_size);
  f.write_attribute("/", "voxel_size_units", "m");
  f.write_attribute("/", "source", info.source);
  f.write_attribute("/", "method", info.method);
  f.write_attribute("/", "threshold", static_cast<double>(r.threshold.used));

  const auto& g = r.grains;
  const std::size_t n = g.size();
  f.create_group("/grains");
  put(f, "/grains/label", column<std::uint32_t>(g, [](auto& x) { return x.label; }), {n}, "1", "grain id in /labels");
  put(f, "/grains/voxels", column<std::uint64_t>(g, [](auto& x) { return x.voxels; }), {n}, "1", "voxel count");
  put(f, "/grains/volume", column<double>(g, [](auto& x) { return x.volume; }), {n}, "m^3", "voxel volume");
  put(f, "/grains/equivalent_diameter", column<double>(g, [](auto& x) { return x.equivalent_diameter; }), {n}, "m",
      "diameter of the sphere of equal volume");
  std::vector<double> centroid, semi, axes;
  for (const GrainMeasure& m : g) {
    for (int k = 0; k < 3; ++k) centroid.push_back(m.centroid[k]), semi.push_back(m.semi_axes[k]);
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) axes.push_back(m.axes(row, col));
  }
  put(f, "/grains/centroid", centroid, {n, 3}, "m", "centre of the voxels (x, y, z) from the volume corner");
  put(f, "/grains/semi_axes", semi, {n, 3}, "m", "equivalent-ellipsoid semi-axes a >= b >= c");
  put(f, "/grains/axes", axes, {n, 3, 3}, "1", "columns: unit directions of a, b, c");
  put(f, "/grains/b_over_a", column<double>(g, [](auto& x) { return x.b_over_a; }), {n}, "1", "elongation ratio");
  put(f, "/grains/c_over_b", column<double>(g, [](auto& x) { return x.c_over_b; }), {n}, "1", "flatness ratio");
  put(f, "/grains/zingg_class", column<std::uint8_t>(g, [](auto& x) { return static_cast<int>(x.zingg); }), {n}, "1",
      "0 equidimensional, 1 disc, 2 rod, 3 blade (boundaries at 2/3)");
  put(f, "/grains/surface_area", column<double>(g, [](auto& x) { return x.surface_area; }), {n}, "m^2",
      "exposed voxel faces x 2/3");
  put(f, "/grains/sphericity", column<double>(g, [](auto& x) { return x.sphericity; }), {n}, "1",
      "Wadell sphericity from surface_area");
  put(f, "/grains/touches_border", column<std::uint8_t>(g, [](auto& x) { return x.touches_border; }), {n}, "1",
      "1: cut by the edge of the field of view");
  std::vector<std::uint8_t> in_stats(r.in_stats.begin(), r.in_stats.end());
  put(f, "/grains/in_stats", in_stats, {n}, "1", "1: counted in the population statistics");
  f.commit();
}

GrainFile read_grain_file(const std::filesystem::path& path) {
  const Hdf5File f = Hdf5File::open(path);
  GrainFile out;
  const Hdf5DatasetInfo info = f.dataset_info("/labels");
  if (info.shape.size() != 3) throw InputError(path.string() + ": /labels is not a 3D dataset");
  const auto voxel = f.read_double_attribute("/", "voxel_size");
  if (!voxel || voxel->empty() || !((*voxel)[0] > 0)) throw InputError(path.string() + ": no voxel_size attribute");
  out.labels.dims = {info.shape[2], info.shape[1], info.shape[0]};
  out.labels.voxel_size = (*voxel)[0];
  out.labels.data = f.read<std::uint32_t>("/labels");
  const auto label = f.read<std::uint32_t>("/grains/label");
  const auto voxels = f.read<std::uint64_t>("/grains/voxels");
  const auto volume = f.read<double>("/grains/volume");
  const auto diameter = f.read<double>("/grains/equivalent_diameter");
  const auto centroid = f.read<double>("/grains/centroid");
  const auto semi = f.read<double>("/grains/semi_axes");
  const auto axes = f.read<double>("/grains/axes");
  const auto ba = f.read<double>("/grains/b_over_a");
  const auto cb = f.read<double>("/grains/c_over_b");
  const auto zingg = f.read<std::uint8_t>("/grains/zingg_class");
  const auto area = f.read<double>("/grains/surface_area");
  const auto sph = f.read<double>("/grains/sphericity");
  const auto border = f.read<std::uint8_t>("/grains/touches_border");
  const auto stats = f.read<std::uint8_t>("/grains/in_stats");
  const std::size_t n = label.size();
  for (const std::size_t size : {voxels.size(), volume.size(), diameter.size(), ba.size(), cb.size(), zingg.size(),
                                 area.size(), sph.size(), border.size(), stats.size()})
    if (size != n) throw InputError(path.string() + ": /grains datasets have different lengths");
  if (centroid.size() != 3 * n || semi.size() != 3 * n || axes.size() != 9 * n)
    throw InputError(path.string() + ": /grains/centroid, semi_axes or axes has the wrong shape");
  for (std::size_t k = 0; k < n; ++k) {
    GrainMeasure m;
    m.label = label[k];
    m.voxels = voxels[k];
    m.volume = volume[k];
    m.equivalent_diameter = diameter[k];
    m.centroid = {centroid[3 * k], centroid[3 * k + 1], centroid[3 * k + 2]};
    m.semi_axes = {semi[3 * k], semi[3 * k + 1], semi[3 * k + 2]};
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) m.axes(row, col) = axes[9 * k + 3 * row + col];
    m.b_over_a = ba[k];
    m.c_over_b = cb[k];
    m.zingg = static_cast<ZinggClass>(zingg[k] & 3);
    m.surface_area = area[k];
    m.sphericity = sph[k];
    m.touches_border = border[k] != 0;
    out.grains.push_back(m);
    out.in_stats.push_back(stats[k] != 0);
  }
  return out;
}

}  // namespace regolith::prep

// HDF5 volumes, the choice of reader and label writer by file name, and the
// conversion of samples of any element type to gray levels that every reader uses.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "preprocessing/hdf5_file.hpp"
#include "preprocessing/volume_io.hpp"

namespace regolith::prep {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Maps samples onto gray.data: exact shifts where the range allows, else linear min..max -> 0..65535.
template <class T, class Load>
void map_levels(GrayVolume& gray, const Load& load, const std::string& source) {
  const std::size_t n = gray.data.size();
  T lo = load(0), hi = lo;
  for (std::size_t i = 0; i < n; ++i) {
    const T v = load(i);
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) throw InputError(source + ": the volume contains NaN or infinite values");
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if constexpr (std::is_integral_v<T>) {
    if constexpr (sizeof(T) <= 2) {  // int8, int16: exact shift when negative values occur
      const int shift = std::cmp_less(lo, 0) ? (sizeof(T) == 1 ? 128 : 32768) : 0;
      gray.value_offset = -shift;
      for (std::size_t i = 0; i < n; ++i) gray.data[i] = static_cast<std::uint16_t>(load(i) + shift);
      return;
    } else {
      const auto span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);  // exact, modular
      if (span <= 65535) {
        const bool keep = !std::cmp_less(lo, 0) && std::cmp_less_equal(hi, 65535);
        const auto base = keep ? std::uint64_t{0} : static_cast<std::uint64_t>(lo);
        gray.value_offset = static_cast<double>(keep ? T{0} : lo);
        for (std::size_t i = 0; i < n; ++i)
          gray.data[i] = static_cast<std::uint16_t>(static_cast<std::uint64_t>(load(i)) - base);
        return;
      }
    }
  }
  const double dlo = static_cast<double>(lo);
  double scale = static_cast<double>(hi) / 65535.0 - dlo / 65535.0;
  if (!(scale > 0.0)) scale = 1.0;  // constant volume
  gray.value_offset = dlo;
  gray.value_scale = scale;
  for (std::size_t i = 0; i < n; ++i) {
    const double level = std::round((static_cast<double>(load(i)) - dlo) / scale);
    gray.data[i] = static_cast<std::uint16_t>(std::clamp(level, 0.0, 65535.0));
  }
}

template <class T>
GrayVolume convert(Dims dims, double voxel_size, const unsigned char* bytes, const std::string& source) {
  GrayVolume gray;
  gray.dims = dims;
  gray.voxel_size = voxel_size;
  const std::size_t n = dims.count();
  gray.data.resize(n);
  gray.bits = sizeof(T) == 1 ? 8 : 16;
  auto load = [bytes](std::size_t i) {
    T v;
    std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
    return v;
  };
  if constexpr (std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::uint16_t>) {
    for (std::size_t i = 0; i < n; ++i) gray.data[i] = load(i);
  } else if (n > 0) {
    map_levels<T>(gray, load, source);
  }
  return gray;
}

template <class T>
GrayVolume read_as(const Hdf5File& file, const std::string& dataset, Dims dims, double voxel, SampleType type) {
  const std::vector<T> samples = file.read<T>(dataset);
  return gray_from_samples(dims, voxel, type, samples.data(), file.path().string() + ":" + dataset);
}

// Voxel size (m) from `voxel_size` (m) or `element_size_um` (µm) on the dataset, else on the file; 0 if none.
double hdf5_voxel_size(const Hdf5File& file, const std::string& dataset) {
  for (const std::string& object : {dataset, std::string("/")}) {
    for (const auto& [name, metres] : {std::pair<const char*, double>{"voxel_size", 1.0}, {"element_size_um", 1e-6}}) {
      const auto values = file.read_double_attribute(object, name);
      if (!values) continue;
      if (values->empty())
        throw InputError(file.path().string() + ": attribute " + name + " of " + object + " is empty");
      for (double v : *values) {
        if (!(v > 0.0) || !std::isfinite(v))
          throw InputError(file.path().string() + ": attribute " + name + " of " + object + " is not positive");
        if (std::abs(v - values->front()) > 1e-6 * values->front())
          throw InputError(file.path().string() + ": anisotropic voxels (" + name + " of " + object +
                           " differ): only cubic voxels are supported; resample the volume first");
      }
      return values->front() * metres;
    }
  }
  return 0.0;
}

}  // namespace

std::size_t sample_bytes(SampleType type) {
  switch (type) {
    case SampleType::u8:
    case SampleType::i8:
      return 1;
    case SampleType::u16:
    case SampleType::i16:
      return 2;
    case SampleType::u32:
    case SampleType::i32:
    case SampleType::f32:
      return 4;
    default:
      return 8;
  }
}

GrayVolume gray_from_samples(Dims dims, double voxel_size, SampleType type, const void* samples,
                             const std::string& source) {
  const auto* b = static_cast<const unsigned char*>(samples);
  switch (type) {
    case SampleType::u8:
      return convert<std::uint8_t>(dims, voxel_size, b, source);
    case SampleType::i8:
      return convert<std::int8_t>(dims, voxel_size, b, source);
    case SampleType::u16:
      return convert<std::uint16_t>(dims, voxel_size, b, source);
    case SampleType::i16:
      return convert<std::int16_t>(dims, voxel_size, b, source);
    case SampleType::u32:
      return convert<std::uint32_t>(dims, voxel_size, b, source);
    case SampleType::i32:
      return convert<std::int32_t>(dims, voxel_size, b, source);
    case SampleType::u64:
      return convert<std::uint64_t>(dims, voxel_size, b, source);
    case SampleType::i64:
      return convert<std::int64_t>(dims, voxel_size, b, source);
    case SampleType::f32:
      return convert<float>(dims, voxel_size, b, source);
    case SampleType::f64:
      return convert<double>(dims, voxel_size, b, source);
  }
  throw std::invalid_argument(source + ": unknown sample type");
}

namespace {
GrayVolume read_hdf5_unguarded(const fs::path& path, const std::string& dataset) {
  const Hdf5File file = Hdf5File::open(path);
  const std::string where = path.string() + ":" + dataset;
  if (!file.exists(dataset)) throw InputError(where + ": no such dataset in the file");
  const Hdf5DatasetInfo info = file.dataset_info(dataset);
  if (info.shape.size() != 3) {
    std::string shape;
    for (std::size_t s : info.shape) shape += (shape.empty() ? "" : " x ") + std::to_string(s);
    throw InputError(where + ": the dataset has " + std::to_string(info.shape.size()) + " dimensions (" + shape +
                     "); a volume needs 3, (nz, ny, nx)");
  }
  const Dims dims{info.shape[2], info.shape[1], info.shape[0]};
  if (dims.count() == 0) throw InputError(where + ": zero-size dataset");
  for (std::size_t s : info.shape)
    if (s > (std::size_t{1} << 32) || dims.count() > (std::size_t{1} << 38))
      throw InputError(where + ": the dataset is too large");
  const double voxel = hdf5_voxel_size(file, dataset);
  using K = Hdf5DatasetInfo::Kind;
  const std::size_t b = info.element_bytes;
  if (info.kind == K::floating) {
    if (b <= 4) return read_as<float>(file, dataset, dims, voxel, SampleType::f32);
    return read_as<double>(file, dataset, dims, voxel, SampleType::f64);
  }
  if (info.kind != K::integer) throw InputError(where + ": the dataset is not of an integer or float type");
  if (info.is_signed) {
    if (b == 1) return read_as<std::int8_t>(file, dataset, dims, voxel, SampleType::i8);
    if (b == 2) return read_as<std::int16_t>(file, dataset, dims, voxel, SampleType::i16);
    if (b <= 4) return read_as<std::int32_t>(file, dataset, dims, voxel, SampleType::i32);
    return read_as<std::int64_t>(file, dataset, dims, voxel, SampleType::i64);
  }
  if (b == 1) return read_as<std::uint8_t>(file, dataset, dims, voxel, SampleType::u8);
  if (b == 2) return read_as<std::uint16_t>(file, dataset, dims, voxel, SampleType::u16);
  if (b <= 4) return read_as<std::uint32_t>(file, dataset, dims, voxel, SampleType::u32);
  return read_as<std::uint64_t>(file, dataset, dims, voxel, SampleType::u64);
}
}  // namespace

GrayVolume read_hdf5_volume(const fs::path& path, const std::string& dataset) {
  try {
    return read_hdf5_unguarded(path, dataset);
  } catch (const std::bad_alloc&) {
    throw InputError(path.string() + ":" + dataset + ": the volume does not fit in memory");
  }
}

GrayVolume read_volume(const std::string& spec) {
  const std::string name = lower(spec);
  for (const std::string ext : {".h5:", ".hdf5:"}) {
    if (const auto at = name.find(ext); at != std::string::npos) {
      const std::string file = spec.substr(0, at + ext.size() - 1), dataset = spec.substr(at + ext.size());
      if (dataset.empty()) throw InputError(file + ": name the dataset, as " + file + ":/path/to/dataset");
      return read_hdf5_volume(file, dataset);
    }
  }
  const std::string ext = lower(fs::path(spec).extension().string());
  if (ext == ".tif" || ext == ".tiff") return read_tiff_stack(spec);
  if (ext == ".mhd" || ext == ".mha") return read_metaimage(spec);
  if (ext == ".h5" || ext == ".hdf5") throw InputError(spec + ": name the dataset, as " + spec + ":/path/to/dataset");
  throw InputError(spec + ": unknown volume format '" + ext +
                   "' (expected .tif, .tiff, .mhd, .mha or FILE.h5:/path/to/dataset)");
}

void write_labels(const fs::path& path, const LabelVolume& labels) {
  const std::uint32_t top = labels.data.empty() ? 0 : *std::max_element(labels.data.begin(), labels.data.end());
  const int bits = top <= 65535 ? 16 : 32;
  const std::string ext = lower(path.extension().string());
  if (ext == ".mhd" || ext == ".mha") return write_metaimage(path, labels, bits);
  if (ext == ".tif" || ext == ".tiff") return write_tiff_stack(path, labels, bits);
  throw std::invalid_argument(path.string() + ": unknown label volume format '" + ext +
                              "' (expected .mhd, .mha, .tif or .tiff)");
}

}  // namespace regolith::prep

// A 3D voxel volume, the currency of the preprocessing pipeline. Axis
// convention everywhere in regolith: x fastest, then y, then z (a TIFF stack is
// column, row, page; an HDF5 dataset of shape (nz, ny, nx)). Voxels are cubes of
// side voxel_size metres; coordinates of voxel (x, y, z) are its centre,
// ((x, y, z) + 0.5) * voxel_size, with the origin at the volume's corner.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith::prep {

struct Dims {
  std::size_t nx = 0, ny = 0, nz = 0;
  std::size_t count() const { return nx * ny * nz; }
  std::size_t index(std::size_t x, std::size_t y, std::size_t z) const { return (z * ny + y) * nx + x; }
  bool operator==(const Dims&) const = default;
};

template <class T>
struct Volume {
  Dims dims;
  double voxel_size = 0.0;  // m; 0 when unknown
  std::vector<T> data;

  Volume() = default;
  Volume(Dims d, double voxel, T fill = T{}) : dims(d), voxel_size(voxel), data(d.count(), fill) {}

  T& at(std::size_t x, std::size_t y, std::size_t z) { return data[dims.index(x, y, z)]; }
  const T& at(std::size_t x, std::size_t y, std::size_t z) const { return data[dims.index(x, y, z)]; }
  std::size_t size() const { return data.size(); }
};

/// CT gray levels. 8- and 16-bit data keep their values; other element types
/// are mapped linearly onto 0..65535 (value = offset + scale * level).
struct GrayVolume : Volume<std::uint16_t> {
  int bits = 8;               // significant bits: 8 or 16
  double value_offset = 0.0;  // original value of level 0
  double value_scale = 1.0;   // original value per level
};

using LabelVolume = Volume<std::uint32_t>;  // 0 = background
using MaskVolume = Volume<std::uint8_t>;    // 0 or 1

/// Thrown for unreadable or inconsistent input; the message names the file.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace regolith::prep

// A small RAII wrapper over the HDF5 C API for what the preprocessing module
// stores and reads: volumes (GRAINS.h5 label volumes, CT datasets), per-grain
// tables and grain libraries as 1D/2D/3D numeric datasets in groups, with
// string and double attributes (units = "m"). A file created for writing lives
// under a temporary name beside its target until commit() renames it into
// place, so a failed or interrupted write never leaves a half-written file.
// Every failure throws with a message that begins with the file name (InputError
// when reading, std::runtime_error when writing); HDF5's own error-stack printing
// is switched off. The header does not include <hdf5.h>. HDF5 (serial build) is
// not thread-safe: use one file from one thread at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace regolith::prep {

/// Shape and stored element type of a dataset.
struct Hdf5DatasetInfo {
  enum class Kind { integer, floating, other };
  std::vector<std::size_t> shape;  // slowest-varying first (C order): (nz, ny, nx) for a volume
  Kind kind = Kind::other;
  std::size_t element_bytes = 0;
  bool is_signed = false;
};

/// Storage of a dataset being written.
struct Hdf5Storage {
  int deflate_level = 0;           // 0: contiguous and uncompressed; 1..9: chunked, shuffle + deflate
  std::vector<std::size_t> chunk;  // chunk shape when compressed; empty: automatic (about 1 MiB)
};

/// Serial HDF5 is not thread-safe: code that may touch HDF5 files from several
/// threads at once (a sweep's concurrent runs) holds this lock around each file.
std::mutex& hdf5_mutex();

class Hdf5File {
 public:
  /// Creates `path` for writing (replacing it on commit()). The directory is created if needed.
  static Hdf5File create(const std::filesystem::path& path);
  /// Opens an existing file read-only.
  static Hdf5File open(const std::filesystem::path& path);

  Hdf5File(Hdf5File&& other) noexcept;
  Hdf5File& operator=(Hdf5File&& other) noexcept;
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;
  /// Closes the file; a file created for writing and never committed is removed.
  ~Hdf5File();

  /// Closes a file created for writing and renames it onto its target.
  void commit();
  const std::filesystem::path& path() const { return path_; }

  /// Creates a group and any missing parents ("/grains/table"); no-op if it exists.
  void create_group(const std::string& name);
  /// Whether a group or dataset of that name exists ("/" always does).
  bool exists(const std::string& name) const;

  /// Writes a dataset of the given shape (C order, product = data.size()), creating
  /// missing parent groups. T: uint8, int8, uint16, int16, uint32, int32, uint64,
  /// int64, float, double. An existing dataset of that name is an error.
  template <class T>
  void write(const std::string& name, std::span<const T> data, const std::vector<std::size_t>& shape,
             const Hdf5Storage& storage = {});
  template <class T>
  void write(const std::string& name, const std::vector<T>& data) {
    write<T>(name, std::span<const T>(data), {data.size()});
  }

  /// Attributes of a group or dataset (`object` "/" for the file), replacing any of that name.
  void write_attribute(const std::string& object, const std::string& name, const std::string& value);
  void write_attribute(const std::string& object, const std::string& name, const char* value) {
    write_attribute(object, name, std::string(value));
  }
  void write_attribute(const std::string& object, const std::string& name, double value);
  void write_attribute(const std::string& object, const std::string& name, std::span<const double> values);

  /// Shape and type of a dataset; InputError if there is none of that name.
  Hdf5DatasetInfo dataset_info(const std::string& name) const;
  /// Reads a whole numeric dataset converted to T (same types as write), C order.
  template <class T>
  std::vector<T> read(const std::string& name) const;

  bool has_attribute(const std::string& object, const std::string& name) const;
  /// A string attribute (fixed or variable length); nullopt if absent, error if not a string.
  std::optional<std::string> read_string_attribute(const std::string& object, const std::string& name) const;
  /// A numeric attribute (scalar or 1D) as doubles; nullopt if absent, error if not numeric.
  std::optional<std::vector<double>> read_double_attribute(const std::string& object, const std::string& name) const;

 private:
  Hdf5File(std::int64_t id, std::filesystem::path path, std::filesystem::path temporary);
  [[noreturn]] void fail(const std::string& what) const;
  std::int64_t open_object(const std::string& name) const;
  void close() noexcept;

  std::int64_t id_ = -1;             // hid_t
  std::filesystem::path path_;       // the target
  std::filesystem::path temporary_;  // where a file being written lives until commit(); empty when read-only
};

}  // namespace regolith::prep

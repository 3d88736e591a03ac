#include "preprocessing/hdf5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "engine/atomic_file.hpp"
#include "preprocessing/volume.hpp"

static_assert(std::is_same_v<hid_t, std::int64_t>, "hdf5_file.hpp stores hid_t as std::int64_t (HDF5 >= 1.10)");

namespace regolith::prep {

std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

namespace fs = std::filesystem;

namespace {

// Owns an HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void silence_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// The most specific message on HDF5's error stack (then cleared), or "".
std::string hdf5_message() {
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(data) = e->desc;
        return 0;
      },
      &message);
  H5Eclear2(H5E_DEFAULT);
  return message;
}

template <class T>
hid_t memory_type() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  if constexpr (std::is_same_v<T, std::int8_t>) return H5T_NATIVE_INT8;
  if constexpr (std::is_same_v<T, std::uint16_t>) return H5T_NATIVE_UINT16;
  if constexpr (std::is_same_v<T, std::int16_t>) return H5T_NATIVE_INT16;
  if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
}

template <class T>
hid_t file_type() {  // little endian on disk whatever the host
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_STD_U8LE;
  if constexpr (std::is_same_v<T, std::int8_t>) return H5T_STD_I8LE;
  if constexpr (std::is_same_v<T, std::uint16_t>) return H5T_STD_U16LE;
  if constexpr (std::is_same_v<T, std::int16_t>) return H5T_STD_I16LE;
  if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_STD_U32LE;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_STD_I32LE;
  if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_STD_U64LE;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_STD_I64LE;
  if constexpr (std::is_same_v<T, float>) return H5T_IEEE_F32LE;
  if constexpr (std::is_same_v<T, double>) return H5T_IEEE_F64LE;
}

// Halves the largest extent until a chunk holds at most 1 MiB.
std::vector<hsize_t> automatic_chunk(const std::vector<std::size_t>& shape, std::size_t bytes) {
  std::vector<hsize_t> c(shape.begin(), shape.end());
  auto total = [&] { return std::accumulate(c.begin(), c.end(), hsize_t{bytes}, std::multiplies<>()); };
  while (total() > (hsize_t{1} << 20)) {
    auto& largest = *std::max_element(c.begin(), c.end());
    largest = (largest + 1) / 2;
  }
  return c;
}

hid_t link_properties() {  // creating missing parent groups
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  return lcpl;
}

}  // namespace

Hdf5File::Hdf5File(std::int64_t id, fs::path path, fs::path temporary)
    : id_(id), path_(std::move(path)), temporary_(std::move(temporary)) {}

Hdf5File Hdf5File::create(const fs::path& path) {
  silence_hdf5();
  const fs::path tmp = temporary_sibling(path);
  const hid_t id = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) throw std::runtime_error(path.string() + ": cannot create the HDF5 file: " + hdf5_message());
  return Hdf5File(id, path, tmp);
}

Hdf5File Hdf5File::open(const fs::path& path) {
  silence_hdf5();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string() + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw InputError(path.string() + ": not an HDF5 file");
  }
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw InputError(path.string() + ": cannot open the HDF5 file (corrupt?): " + hdf5_message());
  return Hdf5File(id, path, {});
}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept
    : id_(std::exchange(other.id_, -1)),
      path_(std::move(other.path_)),
      temporary_(std::exchange(other.temporary_, {})) {}

Hdf5File& Hdf5File::operator=(Hdf5File&& other) noexcept {
  if (this != &other) {
    close();
    id_ = std::exchange(other.id_, -1);
    path_ = std::move(other.path_);
    temporary_ = std::exchange(other.temporary_, {});
  }
  return *this;
}

Hdf5File::~Hdf5File() { close(); }

void Hdf5File::close() noexcept {
  if (id_ >= 0) H5Fclose(id_);
  id_ = -1;
  std::error_code ec;
  if (!temporary_.empty()) fs::remove(temporary_, ec);
  temporary_.clear();
}

void Hdf5File::commit() {
  if (temporary_.empty() || id_ < 0) throw std::logic_error(path_.string() + ": not an HDF5 file open for writing");
  const herr_t rc = H5Fclose(std::exchange(id_, -1));
  if (rc < 0) {
    const std::string message = hdf5_message();
    close();
    throw std::runtime_error(path_.string() + ": cannot finish the HDF5 file: " + message);
  }
  commit_temporary(std::exchange(temporary_, {}), path_);
}

void Hdf5File::fail(const std::string& what) const {
  std::string message = path_.string() + ": " + what;
  if (const std::string detail = hdf5_message(); !detail.empty()) message += " (" + detail + ")";
  if (temporary_.empty()) throw InputError(message);
  throw std::runtime_error(message);
}

bool Hdf5File::exists(const std::string& name) const {
  std::string prefix;
  for (std::size_t begin = 0; begin < name.size();) {
    std::size_t end = name.find('/', begin);
    if (end == std::string::npos) end = name.size();
    if (end > begin) {
      prefix.append(1, '/').append(name, begin, end - begin);
      if (H5Lexists(id_, prefix.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    begin = end + 1;
  }
  return true;
}

std::int64_t Hdf5File::open_object(const std::string& name) const {
  if (!exists(name)) fail("no group or dataset " + name);
  const hid_t id = H5Oopen(id_, name.c_str(), H5P_DEFAULT);
  if (id < 0) fail("cannot open " + name);
  return id;
}

void Hdf5File::create_group(const std::string& name) {
  if (exists(name)) return;
  Handle lcpl(link_properties(), H5Pclose);
  Handle group(H5Gcreate2(id_, name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!group.ok()) fail("cannot create group " + name);
}

template <class T>
void Hdf5File::write(const std::string& name, std::span<const T> data, const std::vector<std::size_t>& shape,
                     const Hdf5Storage& storage) {
  const std::size_t count = std::accumulate(shape.begin(), shape.end(), std::size_t{1}, std::multiplies<>());
  if (shape.empty() || count != data.size())
    throw std::invalid_argument(path_.string() + ": dataset " + name + ": the shape does not match " +
                                std::to_string(data.size()) + " values");
  if (exists(name)) fail("dataset " + name + " already exists");
  const std::vector<hsize_t> dims(shape.begin(), shape.end());
  const int rank = static_cast<int>(dims.size());
  Handle space(H5Screate_simple(rank, dims.data(), nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (storage.deflate_level > 0 && count > 0) {
    std::vector<hsize_t> chunk = automatic_chunk(shape, sizeof(T));
    if (storage.chunk.size() == shape.size())
      for (std::size_t i = 0; i < shape.size(); ++i) chunk[i] = std::clamp<hsize_t>(storage.chunk[i], 1, dims[i]);
    H5Pset_chunk(dcpl.get(), rank, chunk.data());
    if (sizeof(T) > 1) H5Pset_shuffle(dcpl.get());
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(dcpl.get(), std::min(storage.deflate_level, 9));
  }
  Handle lcpl(link_properties(), H5Pclose);
  Handle set(H5Dcreate2(id_, name.c_str(), file_type<T>(), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) fail("cannot create dataset " + name);
  if (count > 0 && H5Dwrite(set.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    fail("cannot write dataset " + name + " (disk full?)");
}

namespace {
void put_attribute(hid_t object, const std::string& name, hid_t type, hid_t space, hid_t memory, const void* value,
                   const std::function<void(const std::string&)>& fail) {
  if (H5Aexists(object, name.c_str()) > 0 && H5Adelete(object, name.c_str()) < 0)
    fail("cannot replace attribute " + name);
  Handle attribute(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attribute.ok() || H5Awrite(attribute.get(), memory, value) < 0) fail("cannot write attribute " + name);
}
}  // namespace

void Hdf5File::write_attribute(const std::string& object, const std::string& name, const std::string& value) {
  Handle target(open_object(object), H5Oclose);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const char* text = value.c_str();
  put_attribute(target.get(), name, type.get(), space.get(), type.get(), &text,
                [&](const std::string& what) { fail(object + ": " + what); });
}

void Hdf5File::write_attribute(const std::string& object, const std::string& name, double value) {
  Handle target(open_object(object), H5Oclose);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  put_attribute(target.get(), name, H5T_IEEE_F64LE, space.get(), H5T_NATIVE_DOUBLE, &value,
                [&](const std::string& what) { fail(object + ": " + what); });
}

void Hdf5File::write_attribute(const std::string& object, const std::string& name, std::span<const double> values) {
  Handle target(open_object(object), H5Oclose);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  put_attribute(target.get(), name, H5T_IEEE_F64LE, space.get(), H5T_NATIVE_DOUBLE, values.data(),
                [&](const std::string& what) { fail(object + ": " + what); });
}

Hdf5DatasetInfo Hdf5File::dataset_info(const std::string& name) const {
  if (!exists(name)) fail("dataset " + name + " not found");
  Handle set(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) fail(name + " is not a dataset");
  Handle type(H5Dget_type(set.get()), H5Tclose);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (!type.ok() || rank < 0) fail("cannot read the type and shape of dataset " + name);
  Hdf5DatasetInfo info;
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  info.shape.assign(dims.begin(), dims.end());
  const H5T_class_t cls = H5Tget_class(type.get());
  info.kind = cls == H5T_INTEGER ? Hdf5DatasetInfo::Kind::integer
              : cls == H5T_FLOAT ? Hdf5DatasetInfo::Kind::floating
                                 : Hdf5DatasetInfo::Kind::other;
  info.element_bytes = H5Tget_size(type.get());
  info.is_signed = cls == H5T_FLOAT || (cls == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_2);
  return info;
}

template <class T>
std::vector<T> Hdf5File::read(const std::string& name) const {
  const Hdf5DatasetInfo info = dataset_info(name);
  if (info.kind == Hdf5DatasetInfo::Kind::other) fail("dataset " + name + " is not numeric");
  std::vector<T> out(std::accumulate(info.shape.begin(), info.shape.end(), std::size_t{1}, std::multiplies<>()));
  Handle set(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!out.empty() && H5Dread(set.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail("cannot read dataset " + name + " (corrupt or truncated file?)");
  return out;
}

bool Hdf5File::has_attribute(const std::string& object, const std::string& name) const {
  if (!exists(object)) return false;
  const htri_t found = H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT);
  H5Eclear2(H5E_DEFAULT);
  return found > 0;
}

std::optional<std::string> Hdf5File::read_string_attribute(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) return std::nullopt;
  Handle attribute(H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attribute.get()), H5Tclose);
  Handle space(H5Aget_space(attribute.get()), H5Sclose);
  if (!type.ok() || H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1)
    fail("attribute " + name + " of " + object + " is not a string");
  std::string value;
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory.get(), H5T_VARIABLE);
    H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
    char* text = nullptr;
    if (H5Aread(attribute.get(), memory.get(), &text) < 0) fail("cannot read attribute " + name + " of " + object);
    if (text) value = text;
    H5free_memory(text);
  } else {
    std::string buffer(H5Tget_size(type.get()) + 1, '\0');
    if (H5Aread(attribute.get(), type.get(), buffer.data()) < 0)
      fail("cannot read attribute " + name + " of " + object);
    value = buffer.substr(0, buffer.find('\0'));
    value.erase(value.find_last_not_of(' ') + 1);
  }
  return value;
}

std::optional<std::vector<double>> Hdf5File::read_double_attribute(const std::string& object,
                                                                   const std::string& name) const {
  if (!has_attribute(object, name)) return std::nullopt;
  Handle attribute(H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attribute.get()), H5Tclose);
  Handle space(H5Aget_space(attribute.get()), H5Sclose);
  const H5T_class_t cls = type.ok() ? H5Tget_class(type.get()) : H5T_NO_CLASS;
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || n < 0)
    fail("attribute " + name + " of " + object + " is not numeric");
  std::vector<double> values(static_cast<std::size_t>(n));
  if (n > 0 && H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, values.data()) < 0)
    fail("cannot read attribute " + name + " of " + object);
  return values;
}

#define REGOLITH_HDF5_TYPE(T)                                                                               \
  template void Hdf5File::write<T>(const std::string&, std::span<const T>, const std::vector<std::size_t>&, \
                                   const Hdf5Storage&);                                                     \
  template std::vector<T> Hdf5File::read<T>(const std::string&) const;
REGOLITH_HDF5_TYPE(std::uint8_t)
REGOLITH_HDF5_TYPE(std::int8_t)
REGOLITH_HDF5_TYPE(std::uint16_t)
REGOLITH_HDF5_TYPE(std::int16_t)
REGOLITH_HDF5_TYPE(std::uint32_t)
REGOLITH_HDF5_TYPE(std::int32_t)
REGOLITH_HDF5_TYPE(std::uint64_t)
REGOLITH_HDF5_TYPE(std::int64_t)
REGOLITH_HDF5_TYPE(float)
REGOLITH_HDF5_TYPE(double)
#undef REGOLITH_HDF5_TYPE

}  // namespace regolith::prep

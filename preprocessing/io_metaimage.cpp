// MetaImage (.mhd + .raw, .mha) reading and writing.
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <span>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "engine/atomic_file.hpp"
#include "preprocessing/volume_io.hpp"

#if __has_include(<zlib.h>)
#include <zlib.h>
#define REGOLITH_HAVE_ZLIB 1
#endif

namespace regolith::prep {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& what) { throw InputError(file.string() + ": " + what); }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

struct Header {
  std::map<std::string, std::string> fields;  // keys lower-cased
  std::uint64_t data_offset = 0;              // bytes before the data in the header file (LOCAL)
  std::vector<std::string> list;              // file names after ElementDataFile = LIST
  const std::string* get(const std::string& key) const {
    const auto it = fields.find(key);
    return it == fields.end() ? nullptr : &it->second;
  }
};

Header parse_header(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in) fail(path, fs::exists(path, ec) ? "cannot open the file" : "no such file");
  Header h;
  std::string line;
  for (int number = 1;; ++number) {
    line.clear();
    char c;
    bool got = false;
    while (in.get(c) && c != '\n') {
      got = true;
      if ((static_cast<unsigned char>(c) < 32 && c != '\t' && c != '\r') || line.size() > 4096)
        fail(path, "not a MetaImage header (line " + std::to_string(number) + " is not text)");
      line.push_back(c);
    }
    if (!got && !in) break;
    const std::string text = trim(line);
    if (text.empty()) continue;
    const auto eq = text.find('=');
    if (eq == std::string::npos) {
      if (h.get("elementdatafile")) {
        h.list.push_back(text);
        continue;
      }
      fail(path, "not a MetaImage header (line " + std::to_string(number) + " is not 'Key = Value')");
    }
    const std::string key = lower(trim(text.substr(0, eq)));
    h.fields[key] = trim(text.substr(eq + 1));
    if (key == "elementdatafile") {
      in.clear();
      h.data_offset = static_cast<std::uint64_t>(in.tellg());
      if (!lower(h.fields[key]).starts_with("list")) break;
    }
  }
  if (h.fields.empty()) fail(path, "empty MetaImage header");
  return h;
}

template <class T>
std::vector<T> numbers(const fs::path& path, const std::string& key, const std::string& value) {
  std::istringstream in(value);
  in.imbue(std::locale::classic());
  std::vector<T> out;
  T v;
  while (in >> v) out.push_back(v);
  if (!in.eof() || out.empty()) fail(path, "cannot read " + key + " = " + value);
  return out;
}

bool boolean(const fs::path& path, const std::string& key, const std::string& value) {
  const std::string v = lower(value);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  fail(path, key + " must be True or False, not " + value);
}

struct ElementInfo {
  const char* name;
  SampleType type;
};
constexpr ElementInfo kElements[] = {
    {"MET_UCHAR", SampleType::u8},      {"MET_CHAR", SampleType::i8},   {"MET_USHORT", SampleType::u16},
    {"MET_SHORT", SampleType::i16},     {"MET_UINT", SampleType::u32},  {"MET_INT", SampleType::i32},
    {"MET_ULONG", SampleType::u32},     {"MET_LONG", SampleType::i32},  {"MET_ULONG_LONG", SampleType::u64},
    {"MET_LONG_LONG", SampleType::i64}, {"MET_FLOAT", SampleType::f32}, {"MET_DOUBLE", SampleType::f64},
};

void byte_swap(std::vector<unsigned char>& bytes, std::size_t width) {
  if (width > 1)
    for (std::size_t i = 0; i + width <= bytes.size(); i += width) std::reverse(&bytes[i], &bytes[i] + width);
}

std::uint64_t file_size(const fs::path& header, const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) fail(header, "data file " + file.string() + ": " + (fs::exists(file, ec) ? ec.message() : "no such file"));
  return size;
}

// The first data byte of `file` holding `want` bytes from `start` (or its last bytes when start < 0);
// the file must hold exactly that.
std::uint64_t locate(const fs::path& header, const fs::path& file, std::int64_t start, std::uint64_t want) {
  const std::uint64_t size = file_size(header, file);
  const std::uint64_t from = start < 0 ? (size >= want ? size - want : 0) : static_cast<std::uint64_t>(start);
  const std::uint64_t have = size > from ? size - from : 0;
  const std::string counts = "expected " + std::to_string(want) + " bytes, found " + std::to_string(have);
  if (have < want) fail(header, "truncated data in " + file.string() + ": " + counts);
  if (have > want)
    fail(header, "the data size disagrees with the header (DimSize, ElementType) in " + file.string() + ": " + counts);
  return from;
}

void read_at(const fs::path& header, const fs::path& file, std::uint64_t from, std::span<unsigned char> out) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(from));
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size()));
  if (!in || static_cast<std::uint64_t>(in.gcount()) != out.size())
    fail(header, "cannot read the data in " + file.string());
}

void read_compressed(const fs::path& header, const fs::path& file, std::uint64_t start, std::span<unsigned char> out) {
#ifdef REGOLITH_HAVE_ZLIB
  const std::uint64_t size = file_size(header, file);
  if (size <= start) fail(header, "no compressed data in " + file.string());
  std::vector<unsigned char> packed(size - start);
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(start));
  in.read(reinterpret_cast<char*>(packed.data()), static_cast<std::streamsize>(packed.size()));
  if (!in) fail(header, "cannot read the data in " + file.string());
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) fail(header, "zlib initialisation failed");
  std::uint64_t done_in = 0, done_out = 0;
  int rc = Z_OK;
  unsigned char spare[64];
  while (rc == Z_OK) {
    const std::uint64_t chunk = 1u << 30;
    z.next_in = packed.data() + done_in;
    z.avail_in = static_cast<uInt>(std::min<std::uint64_t>(chunk, packed.size() - done_in));
    const bool full = done_out >= out.size();  // past the end: decode into `spare` to detect excess data
    z.next_out = full ? spare : out.data() + done_out;
    z.avail_out = static_cast<uInt>(full ? sizeof spare : std::min<std::uint64_t>(chunk, out.size() - done_out));
    const uInt before_in = z.avail_in, before_out = z.avail_out;
    rc = inflate(&z, Z_NO_FLUSH);
    done_in += before_in - z.avail_in;
    done_out += before_out - z.avail_out;
    if (rc == Z_OK && before_in == z.avail_in && before_out == z.avail_out) rc = Z_BUF_ERROR;
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) fail(header, "corrupt or truncated compressed data in " + file.string());
  if (done_out != out.size())
    fail(header, "compressed data in " + file.string() + " expand to " + std::to_string(done_out) +
                     " bytes, but the header expects " + std::to_string(out.size()));
#else
  (void)start;
  (void)out;
  fail(header, "compressed MetaImage not supported (regolith was built without zlib): " + file.string());
#endif
}

template <class Out, class In>
void write_samples(std::ostream& out, const std::vector<In>& data) {
  constexpr std::size_t kChunk = 1 << 16;
  std::vector<Out> buffer(kChunk);
  for (std::size_t begin = 0; begin < data.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, data.size() - begin);
    for (std::size_t i = 0; i < n; ++i) {
      Out v = static_cast<Out>(data[begin + i]);
      if constexpr (std::endian::native == std::endian::big) {
        auto* b = reinterpret_cast<unsigned char*>(&v);
        std::reverse(b, b + sizeof(Out));
      }
      buffer[i] = v;
    }
    out.write(reinterpret_cast<const char*>(buffer.data()), static_cast<std::streamsize>(n * sizeof(Out)));
  }
}

template <class Out, class In>
void write_mhd(const fs::path& path, const Volume<In>& vol, const char* element_type) {
  const std::string ext = lower(path.extension().string());
  if (ext != ".mhd" && ext != ".mha")
    throw std::invalid_argument(path.string() + ": MetaImage names end in .mhd or .mha");
  if (vol.dims.count() == 0 || vol.data.size() != vol.dims.count())
    throw std::invalid_argument(path.string() + ": empty volume, or data that disagree with its dimensions");
  std::ostringstream h;
  h.imbue(std::locale::classic());
  h.precision(15);
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\n"
    << "TransformMatrix = 1 0 0 0 1 0 0 0 1\n";
  if (vol.voxel_size > 0) {
    const double mm = vol.voxel_size * 1000.0;  // ITK: millimetres; Offset is the centre of the first voxel
    h << "Offset = " << mm / 2 << ' ' << mm / 2 << ' ' << mm / 2 << "\nElementSpacing = " << mm << ' ' << mm << ' '
      << mm << '\n';
  }
  h << "DimSize = " << vol.dims.nx << ' ' << vol.dims.ny << ' ' << vol.dims.nz << "\nElementType = " << element_type
    << '\n';
  if (ext == ".mha") {
    h << "ElementDataFile = LOCAL\n";
    write_file_atomically(path, [&](std::ostream& out) {
      out << h.str();
      write_samples<Out>(out, vol.data);
    });
    return;
  }
  const fs::path raw = fs::path(path).replace_extension(".raw");
  h << "ElementDataFile = " << raw.filename().string() << '\n';
  write_file_atomically(raw, [&](std::ostream& out) { write_samples<Out>(out, vol.data); });
  write_file_atomically(path, [&](std::ostream& out) { out << h.str(); });
}

GrayVolume read_metaimage_unguarded(const fs::path& path) {
  const Header h = parse_header(path);
  if (const auto* t = h.get("objecttype"); t && lower(*t) != "image")
    fail(path, "ObjectType " + *t + " is not an image");
  const auto* dim_text = h.get("dimsize");
  if (!dim_text) fail(path, "missing DimSize");
  const auto size = numbers<long long>(path, "DimSize", *dim_text);
  const std::size_t ndims = h.get("ndims") ? numbers<std::size_t>(path, "NDims", *h.get("ndims")).front() : size.size();
  if (ndims < 1 || ndims > 3) fail(path, "NDims = " + std::to_string(ndims) + " is not supported (1 to 3)");
  if (size.size() != ndims)
    fail(path, "DimSize = " + *dim_text + " does not have NDims = " + std::to_string(ndims) + " values");
  for (long long s : size)
    if (s <= 0 || s > (1ll << 32)) fail(path, "zero-size or impossible dimension in DimSize = " + *dim_text);
  const Dims dims{static_cast<std::size_t>(size[0]), ndims > 1 ? static_cast<std::size_t>(size[1]) : 1,
                  ndims > 2 ? static_cast<std::size_t>(size[2]) : 1};
  if (const auto* c = h.get("elementnumberofchannels"); c && *c != "1")
    fail(path, "ElementNumberOfChannels = " + *c + ": only single-channel (gray) volumes are supported");
  const auto* type_text = h.get("elementtype");
  if (!type_text) fail(path, "missing ElementType");
  const auto element = std::find_if(std::begin(kElements), std::end(kElements),
                                    [&](const ElementInfo& e) { return lower(*type_text) == lower(e.name); });
  if (element == std::end(kElements)) fail(path, "unknown or unsupported ElementType " + *type_text);
  if (const auto* b = h.get("binarydata"); b && !boolean(path, "BinaryData", *b))
    fail(path, "ASCII MetaImage data (BinaryData = False) not supported");
  bool msb = std::endian::native == std::endian::big;
  for (const char* key : {"binarydatabyteordermsb", "elementbyteordermsb"})
    if (const auto* v = h.get(key)) msb = boolean(path, key, *v);

  double voxel = 0.0;
  const auto* spacing_text = h.get("elementspacing") ? h.get("elementspacing") : h.get("elementsize");
  if (spacing_text) {
    const auto s = numbers<double>(path, "ElementSpacing", *spacing_text);
    if (s.size() < ndims) fail(path, "ElementSpacing = " + *spacing_text + " has fewer than NDims values");
    for (std::size_t i = 0; i < ndims; ++i) {
      if (!(s[i] > 0.0) || !std::isfinite(s[i])) fail(path, "ElementSpacing = " + *spacing_text + " is not positive");
      if (std::abs(s[i] - s[0]) > 1e-6 * s[0])
        fail(path, "anisotropic voxels (ElementSpacing = " + *spacing_text +
                       " mm): only cubic voxels are supported; resample the volume first");
    }
    voxel = s[0] / 1000.0;
  }

  const std::size_t width = sample_bytes(element->type);
  const std::uint64_t limit = (std::uint64_t{1} << 40) / width;  // 1 TiB
  if (dims.ny > limit / dims.nx || dims.nz > limit / (dims.nx * dims.ny))
    fail(path, "DimSize = " + *dim_text + " is too large");
  const std::uint64_t total = dims.count() * width;
  const auto* data_text = h.get("elementdatafile");
  if (!data_text) fail(path, "missing ElementDataFile");
  const auto header_size =
      h.get("headersize") ? numbers<long long>(path, "HeaderSize", *h.get("headersize")).front() : 0;
  if (header_size < -1) fail(path, "HeaderSize = " + std::to_string(header_size) + " is negative");
  const bool compressed = h.get("compresseddata") && boolean(path, "CompressedData", *h.get("compresseddata"));
  const fs::path dir = path.parent_path();
  const bool local = lower(*data_text) == "local";
  const fs::path file = local ? path : dir / *data_text;
  const std::int64_t start = header_size < 0 ? -1 : static_cast<std::int64_t>(local ? h.data_offset : 0) + header_size;
  std::vector<std::pair<fs::path, std::uint64_t>> pieces;  // each file and its first data byte, `part` bytes each
  std::uint64_t part = total;
  if (lower(*data_text).starts_with("list")) {
    if (h.list.empty() || total % h.list.size() != 0 || compressed || header_size != 0)
      fail(path, "ElementDataFile = LIST needs one uncompressed file per slice, without HeaderSize");
    part = total / h.list.size();
    for (const std::string& name : h.list) pieces.emplace_back(dir / name, locate(path, dir / name, 0, part));
  } else if (data_text->find('%') != std::string::npos) {
    fail(path, "ElementDataFile = " + *data_text + ": file-name patterns are not supported; use LIST");
  } else if (compressed) {
    if (total / 1100 > file_size(path, file))  // zlib expands at most ~1032:1
      fail(path, "corrupt header: DimSize = " + *dim_text + " is more than the compressed data can hold");
  } else {
    pieces.emplace_back(file, locate(path, file, start, total));
  }
  std::vector<unsigned char> bytes(total);
  if (compressed) read_compressed(path, file, static_cast<std::uint64_t>(std::max<std::int64_t>(start, 0)), bytes);
  for (std::size_t i = 0; i < pieces.size(); ++i)
    read_at(path, pieces[i].first, pieces[i].second, std::span(bytes).subspan(i * part, part));
  if (msb != (std::endian::native == std::endian::big)) byte_swap(bytes, width);
  return gray_from_samples(dims, voxel, element->type, bytes.data(), path.string());
}
}  // namespace

GrayVolume read_metaimage(const fs::path& path) {
  try {
    return read_metaimage_unguarded(path);
  } catch (const std::bad_alloc&) {
    fail(path, "the volume does not fit in memory");
  }
}

void write_metaimage(const fs::path& path, const LabelVolume& labels, int bits) {
  if (bits == 32) return write_mhd<std::uint32_t>(path, labels, "MET_UINT");
  if (bits != 16) throw std::invalid_argument(path.string() + ": label MetaImage bits must be 16 or 32");
  const auto top = std::max_element(labels.data.begin(), labels.data.end());
  if (top != labels.data.end() && *top > 65535)
    throw std::invalid_argument(path.string() + ": label " + std::to_string(*top) + " does not fit 16 bits");
  write_mhd<std::uint16_t>(path, labels, "MET_USHORT");
}

void write_metaimage(const fs::path& path, const GrayVolume& gray) {
  const bool eight = gray.bits == 8 && std::all_of(gray.data.begin(), gray.data.end(), [](auto v) { return v <= 255; });
  if (eight)
    write_mhd<std::uint8_t>(path, gray, "MET_UCHAR");
  else
    write_mhd<std::uint16_t>(path, gray, "MET_USHORT");
}

}  // namespace regolith::prep

// Multi-page TIFF stacks (one page per z slice) with libtiff. libtiff's error
// and warning messages are routed into the exception, never printed.
#include <tiffio.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/atomic_file.hpp"
#include "preprocessing/volume_io.hpp"

namespace regolith::prep {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& what) { throw InputError(file.string() + ": " + what); }

// The first libtiff error of an open file.
struct TiffLog {
  std::string error;
  void add(const char* module, const char* format, va_list args) {
    if (!error.empty()) return;
    char text[512];
    std::vsnprintf(text, sizeof text, format, args);
    error = module && *module ? std::string(module) + ": " + text : std::string(text);
  }
};

#if TIFFLIB_VERSION >= 20221213  // libtiff 4.5: per-file handlers
int on_error(TIFF*, void* log, const char* module, const char* format, va_list args) {
  static_cast<TiffLog*>(log)->add(module, format, args);
  return 1;
}
int on_warning(TIFF*, void*, const char*, const char*, va_list) { return 1; }
#else  // older libtiff: process-wide handlers writing to this thread's log
thread_local TiffLog* current_log = nullptr;
void on_error_global(const char* module, const char* format, va_list args) {
  if (current_log) current_log->add(module, format, args);
}
void on_warning_global(const char*, const char*, va_list) {}
#endif

// An open TIFF file that closes itself; log.error holds libtiff's complaint.
class Tiff {
 public:
  Tiff(const fs::path& path, const char* mode) {
#if TIFFLIB_VERSION >= 20221213
    TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(options, on_error, &log);
    TIFFOpenOptionsSetWarningHandlerExtR(options, on_warning, &log);
    tif_ = TIFFOpenExt(path.c_str(), mode, options);
    TIFFOpenOptionsFree(options);
#else
    TIFFSetErrorHandler(on_error_global);
    TIFFSetWarningHandler(on_warning_global);
    current_log = &log;
    tif_ = TIFFOpen(path.c_str(), mode);
#endif
  }
  ~Tiff() { close(); }
  Tiff(const Tiff&) = delete;
  Tiff& operator=(const Tiff&) = delete;
  TIFF* get() const { return tif_; }
  void close() {
    if (tif_) TIFFClose(tif_);
    tif_ = nullptr;
#if TIFFLIB_VERSION < 20221213
    current_log = nullptr;
#endif
  }
  std::string why() const { return log.error.empty() ? "corrupt or unsupported TIFF" : log.error; }
  TiffLog log;

 private:
  TIFF* tif_ = nullptr;
};

struct PageFormat {
  std::uint32_t width = 0, height = 0;
  std::uint16_t bits = 0, samples = 1, format = SAMPLEFORMAT_UINT;
  bool operator==(const PageFormat&) const = default;
  std::string describe() const {
    const char* kind = format == SAMPLEFORMAT_IEEEFP ? "float" : format == SAMPLEFORMAT_INT ? "signed" : "unsigned";
    return std::to_string(width) + "x" + std::to_string(height) + " " + std::to_string(bits) + "-bit " + kind +
           (samples == 1 ? "" : " with " + std::to_string(samples) + " samples per pixel");
  }
};

SampleType sample_type(const PageFormat& f) {
  if (f.samples == 1 && f.format == SAMPLEFORMAT_IEEEFP) {
    if (f.bits == 32) return SampleType::f32;
    if (f.bits == 64) return SampleType::f64;
  } else if (f.samples == 1 && (f.format == SAMPLEFORMAT_UINT || f.format == SAMPLEFORMAT_INT)) {
    const bool s = f.format == SAMPLEFORMAT_INT;
    if (f.bits == 8) return s ? SampleType::i8 : SampleType::u8;
    if (f.bits == 16) return s ? SampleType::i16 : SampleType::u16;
    if (f.bits == 32) return s ? SampleType::i32 : SampleType::u32;
  }
  throw std::invalid_argument(f.describe() + " pages are not supported (8/16/32-bit gray or 32/64-bit float)");
}

// Decodes the current page into `out` (width * height samples of `bytes` each, rows top to bottom).
void read_page(const fs::path& path, Tiff& t, std::size_t page, const PageFormat& f, unsigned char* out) {
  TIFF* tif = t.get();
  const std::size_t bytes = f.bits / 8, row = std::size_t{f.width} * bytes;
  auto bad = [&](const std::string& what) { fail(path, "page " + std::to_string(page + 1) + ": " + what); };
  if (TIFFIsTiled(tif)) {
    std::uint32_t tw = 0, th = 0;
    TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw);
    TIFFGetField(tif, TIFFTAG_TILELENGTH, &th);
    if (tw == 0 || th == 0 || std::uint64_t{tw} * th > (1u << 28)) bad("invalid tile size");
    std::vector<unsigned char> tile(static_cast<std::size_t>(tw) * th * bytes);
    for (std::uint32_t y = 0; y < f.height; y += th)
      for (std::uint32_t x = 0; x < f.width; x += tw) {
        t.log.error.clear();
        if (TIFFReadEncodedTile(tif, TIFFComputeTile(tif, x, y, 0, 0), tile.data(),
                                static_cast<tmsize_t>(tile.size())) < 0)
          bad(t.why());
        const std::size_t rows = std::min(th, f.height - y), cols = std::min(tw, f.width - x);
        for (std::size_t r = 0; r < rows; ++r)
          std::memcpy(out + (y + r) * row + x * bytes, tile.data() + r * tw * bytes, cols * bytes);
      }
    return;
  }
  std::uint32_t per_strip = 0;
  TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &per_strip);
  per_strip = std::clamp<std::uint32_t>(per_strip, 1, f.height);
  const std::uint32_t strips = (f.height + per_strip - 1) / per_strip;
  if (TIFFNumberOfStrips(tif) < strips) bad("fewer strips than the image height needs");
  for (std::uint32_t s = 0; s < strips; ++s) {
    const std::size_t rows = std::min(per_strip, f.height - s * per_strip), want = rows * row;
    t.log.error.clear();
    const tmsize_t got =
        TIFFReadEncodedStrip(tif, s, out + std::size_t{s} * per_strip * row, static_cast<tmsize_t>(want));
    if (got < 0 || static_cast<std::size_t>(got) < want)
      bad("strip " + std::to_string(s) + ": " + (got < 0 ? t.why() : "truncated data"));
  }
}

// Units of an ImageJ description per metre; 0 for "pixel" or unknown.
double per_metre(std::string unit) {
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (unit == "micron" || unit == "microns" || unit == "um" || unit == "\xc2\xb5m" || unit == "\\u00b5m") return 1e6;
  if (unit == "mm") return 1e3;
  if (unit == "nm") return 1e9;
  if (unit == "cm") return 1e2;
  if (unit == "m" || unit == "meter" || unit == "metre") return 1.0;
  if (unit == "inch") return 1.0 / 0.0254;
  return 0.0;
}

// Voxel size (m) from the first page's ImageJ description or resolution tags; 0 when unknown.
double tiff_voxel_size(const fs::path& path, TIFF* tif) {
  float xres = 0, yres = 0;
  std::uint16_t unit = RESUNIT_INCH;
  const bool has_x = TIFFGetField(tif, TIFFTAG_XRESOLUTION, &xres) == 1 && xres > 0 && std::isfinite(xres);
  const bool has_y = TIFFGetField(tif, TIFFTAG_YRESOLUTION, &yres) == 1 && yres > 0 && std::isfinite(yres);
  TIFFGetFieldDefaulted(tif, TIFFTAG_RESOLUTIONUNIT, &unit);
  auto check = [&](double a, double b, const std::string& what) {
    if (a > 0 && b > 0 && std::abs(a - b) > 1e-3 * std::max(a, b))
      fail(path, "anisotropic voxels (" + what + "): only cubic voxels are supported; resample the volume first");
  };
  if (has_x && has_y)
    check(1.0 / xres, 1.0 / yres, "XResolution " + std::to_string(xres) + " and YResolution " + std::to_string(yres));
  char* description = nullptr;
  double voxel = 0.0;
  if (TIFFGetField(tif, TIFFTAG_IMAGEDESCRIPTION, &description) == 1 && description &&
      std::strncmp(description, "ImageJ=", 7) == 0) {
    std::istringstream lines(description);
    lines.imbue(std::locale::classic());
    double units = 0.0, spacing = 0.0;
    for (std::string line; std::getline(lines, line);) {
      const auto eq = line.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
      if (key == "unit") units = per_metre(value);
      if (key == "spacing") spacing = std::strtod(value.c_str(), nullptr);
    }
    if (units > 0) {  // spacing= is exact where XResolution is a float
      const double xy = has_x ? 1.0 / xres / units : 0.0,
                   z = spacing > 0 && std::isfinite(spacing) ? spacing / units : 0.0;
      check(xy, z, "pixel width " + std::to_string(xy) + " m, spacing " + std::to_string(z) + " m");
      voxel = z > 0 ? z : xy;
    }
  } else if (has_x && (unit == RESUNIT_INCH || unit == RESUNIT_CENTIMETER)) {
    const bool screen_default = unit == RESUNIT_INCH && (xres == 72.0f || xres == 96.0f);
    if (!screen_default) voxel = (unit == RESUNIT_INCH ? 0.0254 : 0.01) / xres;
  }
  return voxel > 1e-10 && voxel < 1.0 ? voxel : 0.0;
}

template <class Out, class In>
void write_pages(const fs::path& path, const Volume<In>& vol, std::uint16_t bits) {
  const Dims d = vol.dims;
  if (d.count() == 0 || vol.data.size() != d.count())
    throw std::invalid_argument(path.string() + ": empty volume, or data that disagree with its dimensions");
  if (d.nx > std::numeric_limits<std::uint32_t>::max() || d.ny > std::numeric_limits<std::uint32_t>::max() ||
      d.nz > 65535)
    throw std::invalid_argument(path.string() + ": volume too large for a TIFF stack");
  const fs::path tmp = temporary_sibling(path);
  const bool big = d.count() * sizeof(Out) > (std::uint64_t{1} << 32) - (std::uint64_t{1} << 26);
  try {
    Tiff t(tmp, big ? "w8" : "w");
    TIFF* tif = t.get();
    if (!tif) throw std::runtime_error("cannot create the file: " + t.why());
    std::ostringstream description;
    description.imbue(std::locale::classic());
    description.precision(15);
    description << "ImageJ=1.54f\nimages=" << d.nz << "\nslices=" << d.nz << "\n";
    if (vol.voxel_size > 0) description << "unit=micron\nspacing=" << vol.voxel_size * 1e6 << "\n";
    description << "loop=false\n";
    std::vector<Out> line(d.nx);
    for (std::size_t z = 0; z < d.nz; ++z) {
      TIFFSetField(tif, TIFFTAG_SUBFILETYPE, FILETYPE_PAGE);
      TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(d.nx));
      TIFFSetField(tif, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(d.ny));
      TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, bits);
      TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, std::uint16_t{1});
      TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_UINT);
      TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
      TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
      TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_NONE);
      TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(tif, 0));
      TIFFSetField(tif, TIFFTAG_PAGENUMBER, static_cast<std::uint16_t>(z), static_cast<std::uint16_t>(d.nz));
      if (z == 0) TIFFSetField(tif, TIFFTAG_IMAGEDESCRIPTION, description.str().c_str());
      if (vol.voxel_size > 0) {
        const float per_micron = static_cast<float>(1.0 / (vol.voxel_size * 1e6));
        TIFFSetField(tif, TIFFTAG_XRESOLUTION, per_micron);
        TIFFSetField(tif, TIFFTAG_YRESOLUTION, per_micron);
        TIFFSetField(tif, TIFFTAG_RESOLUTIONUNIT, RESUNIT_NONE);
      }
      for (std::size_t y = 0; y < d.ny; ++y) {
        const In* src = &vol.data[d.index(0, y, z)];
        for (std::size_t x = 0; x < d.nx; ++x) line[x] = static_cast<Out>(src[x]);
        if (TIFFWriteScanline(tif, line.data(), static_cast<std::uint32_t>(y), 0) < 0)
          throw std::runtime_error("write failed (disk full?): " + t.why());
      }
      if (!TIFFWriteDirectory(tif)) throw std::runtime_error("write failed (disk full?): " + t.why());
    }
    if (!TIFFFlush(tif)) throw std::runtime_error("write failed (disk full?): " + t.why());
    t.close();
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  commit_temporary(tmp, path);
}

GrayVolume read_tiff_unguarded(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(path, fs::exists(path, ec) ? "not a regular file" : "no such file");
  Tiff t(path, "r");
  TIFF* tif = t.get();
  if (!tif) fail(path, "not a readable TIFF file: " + t.why());
  const tdir_t pages = TIFFNumberOfDirectories(tif);
  const std::uint64_t file_bytes = fs::file_size(path, ec);
  if (pages == 0) fail(path, "no pages");
  PageFormat first;
  SampleType type = SampleType::u8;
  double voxel = 0.0;
  std::vector<unsigned char> data;
  std::size_t page_bytes = 0, nz = 0;
  for (std::size_t page = 0;; ++page) {
    t.log.error.clear();
    std::uint32_t subfile = 0;
    TIFFGetField(tif, TIFFTAG_SUBFILETYPE, &subfile);
    if (!(subfile & FILETYPE_REDUCEDIMAGE)) {  // skip thumbnails
      PageFormat f;
      if (TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &f.width) != 1 ||
          TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &f.height) != 1)
        fail(path, "page " + std::to_string(page + 1) + ": no image size: " + t.why());
      TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &f.bits);
      TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &f.samples);
      TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &f.format);
      if (nz == 0) {
        try {
          type = sample_type(f);
        } catch (const std::invalid_argument& e) {
          fail(path, "page 1: " + std::string(e.what()));
        }
        if (f.width == 0 || f.height == 0) fail(path, "page 1 has zero size");
        if (std::uint64_t{f.width} * f.height > (std::uint64_t{1} << 36))
          fail(path, "corrupt TIFF: page 1 is " + f.describe());
        first = f;
        page_bytes = std::size_t{f.width} * f.height * sample_bytes(type);
        // Even deflate packs at most ~1000:1, so a page much larger than the file is corruption.
        if (page_bytes / 2000 > file_bytes + (1u << 20) || page_bytes > (std::size_t{1} << 40) / pages)
          fail(path, "corrupt TIFF: page 1 claims " + f.describe() + ", more than the file can hold");
        voxel = tiff_voxel_size(path, tif);
        if (page_bytes * pages / 2000 <= file_bytes + (1u << 20)) data.reserve(page_bytes * pages);
      } else if (!(f == first)) {
        fail(path, "page " + std::to_string(page + 1) + " is " + f.describe() + " but page 1 is " + first.describe() +
                       ": all pages must have the same size and type");
      }
      data.resize(data.size() + page_bytes);
      read_page(path, t, page, first, data.data() + nz * page_bytes);
      ++nz;
    }
    t.log.error.clear();
    if (!TIFFReadDirectory(tif)) {
      if (!t.log.error.empty()) fail(path, "after page " + std::to_string(page + 1) + ": " + t.why());
      break;
    }
  }
  const Dims dims{first.width, first.height, nz};
  return gray_from_samples(dims, voxel, type, data.data(), path.string());
}
}  // namespace

GrayVolume read_tiff_stack(const fs::path& path) {
  try {
    return read_tiff_unguarded(path);
  } catch (const std::bad_alloc&) {
    fail(path, "the volume does not fit in memory");
  }
}

void write_tiff_stack(const fs::path& path, const LabelVolume& labels, int bits) {
  if (bits == 32) return write_pages<std::uint32_t>(path, labels, 32);
  if (bits != 16) throw std::invalid_argument(path.string() + ": label TIFF bits must be 16 or 32");
  const auto top = std::max_element(labels.data.begin(), labels.data.end());
  if (top != labels.data.end() && *top > 65535)
    throw std::invalid_argument(path.string() + ": label " + std::to_string(*top) + " does not fit 16 bits");
  write_pages<std::uint16_t>(path, labels, 16);
}

void write_tiff_stack(const fs::path& path, const GrayVolume& gray) {
  const bool eight = gray.bits == 8 && std::all_of(gray.data.begin(), gray.data.end(), [](auto v) { return v <= 255; });
  if (eight)
    write_pages<std::uint8_t>(path, gray, 8);
  else
    write_pages<std::uint16_t>(path, gray, 16);
}

}  // namespace regolith::prep

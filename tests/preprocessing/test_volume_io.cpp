// Volume input/output: round trips for every format and element type, files
// written byte by byte here (MetaImage in both byte orders, TIFF pages), the
// gray-level mapping of signed and float data, and the errors for missing,
// truncated, inconsistent and garbage files, which must never leave output.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "preprocessing/hdf5_file.hpp"
#include "preprocessing/volume_io.hpp"

namespace {

namespace fs = std::filesystem;
using namespace regolith::prep;

unsigned pattern(std::size_t x, std::size_t y, std::size_t z) { return (x + 3 * y + 7 * z) % 251; }

template <class V>
V patterned(Dims d, double voxel, unsigned scale = 1, unsigned base = 0) {
  V v;
  v.dims = d;
  v.voxel_size = voxel;
  v.data.assign(d.count(), 0);
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x)
        v.at(x, y, z) = static_cast<std::decay_t<decltype(v.at(x, y, z))>>(base + scale * pattern(x, y, z));
  return v;
}

// Every voxel of `g` (offset + scale * level) against value(x, y, z), exact or within `levels` gray levels.
void expect_levels(const GrayVolume& g, Dims d,
                   const std::function<double(std::size_t, std::size_t, std::size_t)>& value, double levels = 0.0) {
  ASSERT_EQ(g.dims, d);
  ASSERT_EQ(g.data.size(), d.count());
  std::size_t wrong = 0;
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x)
        wrong += std::abs(g.value_offset + g.value_scale * g.at(x, y, z) - value(x, y, z)) > levels * g.value_scale;
  EXPECT_EQ(wrong, 0u);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void spit(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

template <class T>
std::string bytes_of(const std::vector<T>& values, bool msb) {
  std::string out;
  for (T v : values) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (msb != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
    out.append(b, sizeof(T));
  }
  return out;
}

template <class T>
std::vector<T> values_of(Dims d, const std::function<T(std::size_t, std::size_t, std::size_t)>& f) {
  std::vector<T> out;
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x) out.push_back(f(x, y, z));
  return out;
}

// A minimal classic TIFF writer, independent of libtiff: one strip per page.
struct TiffPage {
  std::uint32_t width, height;
  std::uint16_t bits, format = 1;  // 1 unsigned, 3 float
  std::string pixels;              // samples already in the file's byte order
  std::string description;
  std::uint32_t xres = 0;  // pixels per unit, 0: no resolution tags
  std::uint16_t unit = 1;
};
std::string make_tiff(const std::vector<TiffPage>& pages, bool msb = false) {
  std::string out = msb ? std::string("MM\0*", 4) : std::string("II*\0", 4);
  auto put = [&](std::uint32_t v, int n) {
    for (int i = 0; i < n; ++i) out += static_cast<char>(v >> (8 * (msb ? n - 1 - i : i)));
  };
  auto patch = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out[at + i] = static_cast<char>(v >> (8 * (msb ? 3 - i : i)));
  };
  std::size_t link = out.size();
  put(0, 4);
  for (const TiffPage& p : pages) {
    const auto data_at = static_cast<std::uint32_t>(out.size());
    out += p.pixels;
    const auto text_at = static_cast<std::uint32_t>(out.size());
    if (!p.description.empty()) out += p.description + '\0';
    const auto res_at = static_cast<std::uint32_t>(out.size());
    if (p.xres) put(p.xres, 4), put(1, 4);
    if (out.size() % 2) out += '\0';
    patch(link, static_cast<std::uint32_t>(out.size()));
    struct Entry {
      std::uint16_t tag, type;
      std::uint32_t count, value;
    };
    std::vector<Entry> e;
    auto add = [&](std::uint16_t tag, std::uint16_t type, std::uint32_t count, std::uint32_t value) {
      e.push_back(Entry{tag, type, count, value});
    };
    add(256, 4, 1, p.width), add(257, 4, 1, p.height), add(258, 3, 1, p.bits), add(259, 3, 1, 1), add(262, 3, 1, 1);
    if (!p.description.empty()) add(270, 2, static_cast<std::uint32_t>(p.description.size() + 1), text_at);
    add(273, 4, 1, data_at), add(277, 3, 1, 1), add(278, 4, 1, p.height);
    add(279, 4, 1, static_cast<std::uint32_t>(p.pixels.size()));
    if (p.xres) add(282, 5, 1, res_at), add(283, 5, 1, res_at), add(296, 3, 1, p.unit);
    add(339, 3, 1, p.format);
    put(static_cast<std::uint32_t>(e.size()), 2);
    for (const Entry& x : e) {
      put(x.tag, 2), put(x.type, 2), put(x.count, 4);
      if (x.type == 3)
        put(x.value, 2), put(0, 2);
      else
        put(x.value, 4);
    }
    link = out.size();
    put(0, 4);
  }
  return out;
}

class VolumeIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("regolith_volume_io_" + name + "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path at(const std::string& name) const { return dir_ / name; }
  std::size_t files() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {})); }

  // `read` must throw InputError whose message starts with `file` and contains every piece of `parts`.
  static void expect_error(const std::function<void()>& read, const std::string& file, std::vector<std::string> parts) {
    try {
      read();
      ADD_FAILURE() << "no error for " << file;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(file, 0), 0u) << m;
      for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' not in: " << m;
    }
  }
  fs::path dir_;
};

constexpr Dims kDims{13, 7, 5};

TEST_F(VolumeIo, MetaImageLabelsRoundTripAndBytesOnDisk) {
  for (int bits : {16, 32}) {
    const auto labels = patterned<LabelVolume>(kDims, 12e-6, bits == 16 ? 257 : 100000, 3);
    const fs::path mhd = at("labels" + std::to_string(bits) + ".mhd");
    write_metaimage(mhd, labels, bits);
    const std::string header = slurp(mhd);
    EXPECT_NE(header.find(bits == 16 ? "ElementType = MET_USHORT" : "ElementType = MET_UINT"), std::string::npos);
    EXPECT_NE(header.find("ElementDataFile = labels" + std::to_string(bits) + ".raw"), std::string::npos);
    EXPECT_NE(header.find("ElementSpacing = 0.012"), std::string::npos) << header;  // millimetres
    const std::string raw = slurp(at("labels" + std::to_string(bits) + ".raw"));
    const auto expected = values_of<std::uint32_t>(kDims, [&](auto x, auto y, auto z) { return labels.at(x, y, z); });
    if (bits == 16) {
      std::vector<std::uint16_t> narrow(expected.begin(), expected.end());
      EXPECT_EQ(raw, bytes_of(narrow, false));
    } else {
      EXPECT_EQ(raw, bytes_of(expected, false));
    }
    const GrayVolume back = read_metaimage(mhd);
    EXPECT_DOUBLE_EQ(back.voxel_size, 12e-6);
    const double scale = bits == 16 ? 257 : 100000;  // 32 bits: a span > 65535, mapped linearly
    expect_levels(
        back, kDims, [&](auto x, auto y, auto z) { return 3 + scale * pattern(x, y, z); }, bits == 16 ? 0 : 0.5);
  }
  EXPECT_EQ(files(), 4u);  // two headers, two raws, no temporaries
}

TEST_F(VolumeIo, MetaImageGrayRoundTripAndInlineMha) {
  const auto gray8 = patterned<GrayVolume>(kDims, 5e-5);
  write_metaimage(at("g8.mhd"), gray8);
  EXPECT_EQ(fs::file_size(at("g8.raw")), kDims.count());  // MET_UCHAR
  const GrayVolume a = read_volume(at("g8.mhd").string());
  EXPECT_EQ(a.bits, 8);
  EXPECT_DOUBLE_EQ(a.voxel_size, 5e-5);
  expect_levels(a, kDims, [](auto x, auto y, auto z) { return pattern(x, y, z); });

  auto gray16 = patterned<GrayVolume>(kDims, 0.0, 261);
  gray16.bits = 16;
  write_metaimage(at("g16.mha"), gray16);
  EXPECT_FALSE(fs::exists(at("g16.raw")));
  fs::copy_file(at("g16.mha"), at("UPPER.MHA"));
  const GrayVolume b = read_volume(at("UPPER.MHA").string());
  EXPECT_EQ(b.bits, 16);
  EXPECT_EQ(b.voxel_size, 0.0);  // unknown stays unknown
  expect_levels(b, kDims, [](auto x, auto y, auto z) { return 261.0 * pattern(x, y, z); });
}

TEST_F(VolumeIo, MetaImageBothByteOrdersWrittenByHand) {
  const auto v = values_of<std::uint16_t>(kDims, [](auto x, auto y, auto z) { return 200 * pattern(x, y, z) + 7; });
  for (bool msb : {true, false}) {
    const std::string name = msb ? "msb" : "lsb";
    spit(at(name + ".raw"), bytes_of(v, msb));
    spit(at(name + ".mhd"),
         std::string("ObjectType = Image\nNDims = 3\nDimSize = 13 7 5\nElementSpacing = 0.05 0.05 0.05\n") +
             (msb ? "BinaryDataByteOrderMSB = True\n" : "ElementByteOrderMSB = False\n") +
             "ElementType = MET_USHORT\nElementDataFile = " + name + ".raw\n");
    const GrayVolume g = read_metaimage(at(name + ".mhd"));
    EXPECT_EQ(g.bits, 16);
    EXPECT_DOUBLE_EQ(g.voxel_size, 5e-5);
    expect_levels(g, kDims, [](auto x, auto y, auto z) { return 200.0 * pattern(x, y, z) + 7; });
  }
}

TEST_F(VolumeIo, MetaImageSignedAndFloatMapping) {
  auto header = [](const std::string& type, const std::string& raw, const std::string& extra = "") {
    return "NDims = 3\nDimSize = 13 7 5\nElementType = " + type + "\n" + extra + "ElementDataFile = " + raw + "\n";
  };
  // Signed 16-bit with negative values: shifted exactly by 32768.
  const auto s =
      values_of<std::int16_t>(kDims, [](auto x, auto y, auto z) { return 100 * int(pattern(x, y, z)) - 12000; });
  spit(at("s.raw"), bytes_of(s, false));
  spit(at("s.mhd"), header("MET_SHORT", "s.raw"));
  const GrayVolume gs = read_metaimage(at("s.mhd"));
  EXPECT_EQ(gs.value_offset, -32768.0);
  expect_levels(gs, kDims, [](auto x, auto y, auto z) { return 100.0 * pattern(x, y, z) - 12000; });

  // Float, and big-endian double: linear min..max -> 0..65535, within half a level.
  auto f = [](std::size_t x, std::size_t y, std::size_t z) { return -3.5 + 0.0123 * pattern(x, y, z) + 1e-4 * x * x; };
  spit(at("f.raw"),
       bytes_of(values_of<float>(kDims, [&](auto x, auto y, auto z) { return float(f(x, y, z)); }), false));
  spit(at("f.mhd"), header("MET_FLOAT", "f.raw"));
  spit(at("d.raw"), bytes_of(values_of<double>(kDims, f), true));
  spit(at("d.mhd"), header("MET_DOUBLE", "d.raw", "ElementByteOrderMSB = True\n"));
  for (const char* name : {"f.mhd", "d.mhd"}) {
    const GrayVolume g = read_metaimage(at(name));
    EXPECT_EQ(g.bits, 16);
    EXPECT_EQ(*std::min_element(g.data.begin(), g.data.end()), 0);
    EXPECT_EQ(*std::max_element(g.data.begin(), g.data.end()), 65535);
    double worst = 0;
    for (std::size_t z = 0; z < 5; ++z)
      for (std::size_t y = 0; y < 7; ++y)
        for (std::size_t x = 0; x < 13; ++x)
          worst = std::max(worst, std::abs(g.value_offset + g.value_scale * g.at(x, y, z) - f(x, y, z)));
    EXPECT_LE(worst, 0.5 * g.value_scale + 1e-6) << name;  // float rounding of the samples: 1e-6
  }

  // 32-bit integers spanning more than 65536 values: linear too; HeaderSize skips a preamble.
  const auto i =
      values_of<std::int32_t>(kDims, [](auto x, auto y, auto z) { return 1000 * int(pattern(x, y, z)) - 100000; });
  spit(at("i.raw"), std::string(16, 'h') + bytes_of(i, false));
  spit(at("i.mhd"), header("MET_INT", "i.raw", "HeaderSize = 16\n"));
  const GrayVolume gi = read_metaimage(at("i.mhd"));
  EXPECT_NEAR(gi.value_offset, -100000, 1e-9);
  EXPECT_NEAR(gi.value_offset + gi.value_scale * gi.at(12, 6, 4), 1000.0 * pattern(12, 6, 4) - 100000,
              0.5 * gi.value_scale);
  spit(at("i.mhd"), header("MET_INT", "i.raw", "HeaderSize = -1\n"));  // data at the end of the file
  EXPECT_EQ(read_metaimage(at("i.mhd")).data, gi.data);
}

TEST_F(VolumeIo, MetaImageInlineTwoDimensionalAndCompressed) {
  const Dims d{4, 3, 1};
  const auto v = values_of<std::uint8_t>(d, [](auto x, auto y, auto z) { return pattern(x, y, z); });
  spit(at("flat.mha"),
       "NDims = 2\nDimSize = 4 3\nElementSize = 0.002 0.002\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n" +
           bytes_of(v, false));
  const GrayVolume g = read_metaimage(at("flat.mha"));
  EXPECT_DOUBLE_EQ(g.voxel_size, 2e-6);
  expect_levels(g, d, [](auto x, auto y, auto z) { return pattern(x, y, z); });

  // zlib stream of pattern over 4 x 3 x 2 (made with Python's zlib.compress).
  const unsigned char z[] = {0x78, 0x9c, 0x63, 0x60, 0x64, 0x62, 0x66, 0x66, 0x61, 0x65, 0x63, 0x63, 0xe7, 0xe0, 0x04,
                             0x22, 0x2e, 0x2e, 0x6e, 0x1e, 0x5e, 0x5e, 0x3e, 0x7e, 0x01, 0x00, 0x06, 0xa2, 0x00, 0xc1};
  spit(at("z.raw"), std::string(reinterpret_cast<const char*>(z), sizeof z));
  spit(at("z.mhd"),
       "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\nCompressedData = True\nElementDataFile = z.raw\n");
  try {
    expect_levels(read_metaimage(at("z.mhd")), {4, 3, 2}, [](auto x, auto y, auto zz) { return pattern(x, y, zz); });
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("compressed MetaImage not supported"), std::string::npos) << e.what();
  }
}

TEST_F(VolumeIo, MetaImageErrors) {
  const std::string raw(13 * 7 * 5, 'x');
  auto mhd = [&](const std::string& name, const std::string& fields, const std::string& data) {
    spit(at(name + ".raw"), data);
    spit(at(name + ".mhd"), "ObjectType = Image\n" + fields + "ElementDataFile = " + name + ".raw\n");
    return at(name + ".mhd");
  };
  const std::string good = "NDims = 3\nDimSize = 13 7 5\nElementType = MET_UCHAR\n";
  const auto truncated = mhd("t", good, raw.substr(0, 300));
  expect_error([&] { read_metaimage(truncated); }, truncated.string(), {"truncated", "expected 455 bytes, found 300"});
  const auto larger = mhd("l", "NDims = 3\nDimSize = 13 7 10\nElementType = MET_UCHAR\n", raw);
  expect_error([&] { read_metaimage(larger); }, larger.string(), {"expected 910 bytes, found 455"});
  const auto smaller = mhd("s", "NDims = 3\nDimSize = 13 7 4\nElementType = MET_UCHAR\n", raw);
  expect_error([&] { read_metaimage(smaller); }, smaller.string(), {"disagrees", "expected 364 bytes, found 455"});
  const auto nodim = mhd("n", "NDims = 3\nElementType = MET_UCHAR\n", raw);
  expect_error([&] { read_metaimage(nodim); }, nodim.string(), {"missing DimSize"});
  const auto zero = mhd("z", "NDims = 3\nDimSize = 13 0 5\nElementType = MET_UCHAR\n", raw);
  expect_error([&] { read_metaimage(zero); }, zero.string(), {"zero-size"});
  const auto type = mhd("e", "NDims = 3\nDimSize = 13 7 5\nElementType = MET_FOO\n", raw);
  expect_error([&] { read_metaimage(type); }, type.string(), {"ElementType MET_FOO"});
  const auto aniso = mhd("a", good + "ElementSpacing = 0.01 0.01 0.02\n", raw);
  expect_error([&] { read_metaimage(aniso); }, aniso.string(), {"0.01 0.01 0.02", "cubic"});
  const auto noraw = mhd("m", good, raw);
  fs::remove(at("m.raw"));
  expect_error([&] { read_metaimage(noraw); }, noraw.string(), {"m.raw", "no such file"});
  expect_error([&] { read_metaimage(at("absent.mhd")); }, at("absent.mhd").string(), {"no such file"});
  std::string garbage(3000, '\0');
  std::mt19937 rng(7);
  for (char& c : garbage) c = static_cast<char>(rng());
  spit(at("garbage.mhd"), garbage);
  expect_error([&] { read_metaimage(at("garbage.mhd")); }, at("garbage.mhd").string(), {"not a MetaImage header"});
  // A valid .mha cut short or with one byte flipped: an InputError or a volume, never another exception.
  write_metaimage(at("ok.mha"), patterned<LabelVolume>(kDims, 1e-5, 200), 16);
  const std::string ok = slurp(at("ok.mha"));
  std::size_t errors = 0;
  for (std::size_t cut = 0; cut < ok.size(); cut += 7) {
    std::string bad = ok.substr(0, cut);
    if (cut % 2) bad = ok, bad[cut] = static_cast<char>(bad[cut] ^ (1 + rng() % 255));
    spit(at("bad.mha"), bad);
    try {
      read_metaimage(at("bad.mha"));
    } catch (const InputError&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, ok.size() / 14);  // at least every truncation
}

TEST_F(VolumeIo, TiffRoundTrips) {
  auto gray8 = patterned<GrayVolume>(kDims, 2.5e-6);
  write_tiff_stack(at("g8.tif"), gray8);
  const GrayVolume a = read_volume(at("g8.tif").string());
  EXPECT_EQ(a.bits, 8);
  EXPECT_NEAR(a.voxel_size, 2.5e-6, 1e-12);  // ImageJ description, microns
  expect_levels(a, kDims, [](auto x, auto y, auto z) { return pattern(x, y, z); });

  auto gray16 = patterned<GrayVolume>(kDims, 0.0, 259);
  gray16.bits = 16;
  write_tiff_stack(at("g16.tiff"), gray16);
  const GrayVolume b = read_tiff_stack(at("g16.tiff"));
  EXPECT_EQ(b.bits, 16);
  EXPECT_EQ(b.voxel_size, 0.0);
  expect_levels(b, kDims, [](auto x, auto y, auto z) { return 259.0 * pattern(x, y, z); });

  const auto l16 = patterned<LabelVolume>(kDims, 1e-5, 261);
  write_labels(at("l16.tif"), l16);  // max 65511: 16 bits
  const GrayVolume c = read_tiff_stack(at("l16.tif"));
  EXPECT_EQ(c.bits, 16);
  expect_levels(c, kDims, [](auto x, auto y, auto z) { return 261.0 * pattern(x, y, z); });

  const auto l32 = patterned<LabelVolume>(kDims, 1e-5, 1, 100000);
  write_labels(at("l32.tif"), l32);  // labels > 65535: 32 bits, read back exactly as offset + level
  const GrayVolume d = read_tiff_stack(at("l32.tif"));
  EXPECT_EQ(d.value_offset, 100000.0);
  expect_levels(d, kDims, [](auto x, auto y, auto z) { return 100000.0 + pattern(x, y, z); });
  write_labels(at("l32.mhd"), l32);
  EXPECT_NE(slurp(at("l32.mhd")).find("MET_UINT"), std::string::npos);
  expect_levels(read_metaimage(at("l32.mhd")), kDims,
                [](auto x, auto y, auto z) { return 100000.0 + pattern(x, y, z); });
}

TEST_F(VolumeIo, TiffWrittenByHand) {
  const Dims d{6, 4, 3};
  auto pages = [&](int bits, bool msb, std::uint32_t xres, std::uint16_t unit, const std::string& text) {
    std::vector<TiffPage> out;
    for (std::size_t z = 0; z < d.nz; ++z) {
      const Dims one{d.nx, d.ny, 1};
      auto f = [&](std::size_t x, std::size_t y, std::size_t) { return 250 * pattern(x, y, z); };
      TiffPage p{6, 4, static_cast<std::uint16_t>(bits), 1, "", z == 0 ? text : "", xres, unit};
      p.pixels =
          bits == 8
              ? bytes_of(values_of<std::uint8_t>(one, [&](auto x, auto y, auto) { return pattern(x, y, z); }), msb)
              : bytes_of(values_of<std::uint16_t>(one, f), msb);
      out.push_back(p);
    }
    return out;
  };
  spit(at("cm.tif"), make_tiff(pages(8, false, 1000, 3, "")));  // 1000 pixels per cm: 10 µm
  const GrayVolume a = read_tiff_stack(at("cm.tif"));
  EXPECT_NEAR(a.voxel_size, 1e-5, 1e-15);
  expect_levels(a, d, [](auto x, auto y, auto z) { return pattern(x, y, z); });
  spit(at("mm.tif"), make_tiff(pages(16, true, 0, 1, ""), true));  // big-endian file
  const GrayVolume b = read_tiff_stack(at("mm.tif"));
  EXPECT_EQ(b.voxel_size, 0.0);
  expect_levels(b, d, [](auto x, auto y, auto z) { return 250.0 * pattern(x, y, z); });
  spit(at("ij.tif"), make_tiff(pages(16, false, 2, 1, "ImageJ=1.53t\nimages=3\nunit=mm\nspacing=0.5\n")));
  EXPECT_NEAR(read_tiff_stack(at("ij.tif")).voxel_size, 5e-4, 1e-15);
  spit(at("ija.tif"), make_tiff(pages(16, false, 2, 1, "ImageJ=1.53t\nimages=3\nunit=mm\nspacing=0.7\n")));
  expect_error([&] { read_tiff_stack(at("ija.tif")); }, at("ija.tif").string(), {"cubic"});

  const std::vector<float> fl = {-1.5f, 0.25f, 2.0f, 7.75f};
  spit(at("float.tif"), make_tiff({TiffPage{2, 2, 32, 3, bytes_of(fl, false), "", 0, 1}}));
  const GrayVolume g = read_tiff_stack(at("float.tif"));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(g.value_offset + g.value_scale * g.data[i], fl[i], 0.5 * g.value_scale);

  auto sizes = pages(8, false, 0, 1, "");
  sizes[1] = TiffPage{5, 4, 8, 1, std::string(20, 'a'), "", 0, 1};
  spit(at("sizes.tif"), make_tiff(sizes));
  expect_error([&] { read_tiff_stack(at("sizes.tif")); }, at("sizes.tif").string(), {"page 2", "5x4", "6x4"});
}

TEST_F(VolumeIo, TiffCorruptFilesAreErrorsNeverCrashesOrStderr) {
  std::string garbage(5000, '\0');
  std::mt19937 rng(11);
  for (char& c : garbage) c = static_cast<char>(rng());
  spit(at("garbage.tif"), garbage);
  ::testing::internal::CaptureStderr();
  expect_error([&] { read_volume(at("garbage.tif").string()); }, at("garbage.tif").string(), {"TIFF"});
  write_tiff_stack(at("good.tif"), patterned<LabelVolume>({40, 30, 6}, 1e-5, 1), 16);
  const std::string good = slurp(at("good.tif"));
  spit(at("cut.tif"), good.substr(0, good.size() / 2));
  expect_error([&] { read_tiff_stack(at("cut.tif")); }, at("cut.tif").string(), {});
  std::size_t errors = 0;
  for (std::size_t cut = 0; cut < good.size(); cut += 97) {  // every truncation and some flipped bytes
    std::string bad = good.substr(0, cut);
    if (cut % 2) bad = good, bad[cut] = static_cast<char>(bad[cut] ^ (1 + rng() % 255));
    spit(at("bad.tif"), bad);
    try {
      read_tiff_stack(at("bad.tif"));
    } catch (const InputError&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 0u);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  expect_error([&] { read_tiff_stack(at("absent.tif")); }, at("absent.tif").string(), {"no such file"});
}

TEST_F(VolumeIo, Hdf5VolumesAndAttributes) {
  const Dims d{9, 6, 4};
  {
    Hdf5File f = Hdf5File::create(at("scan.h5"));
    const auto v = values_of<std::uint16_t>(d, [](auto x, auto y, auto z) { return 260 * pattern(x, y, z); });
    f.write<std::uint16_t>("/scan/volume", v, {d.nz, d.ny, d.nx}, Hdf5Storage{4, {2, 3, 4}});
    f.write_attribute("/scan/volume", "voxel_size", 2e-5);
    const auto s = values_of<float>(d, [](auto x, auto y, auto z) { return -2.0f + 0.5f * float(pattern(x, y, z)); });
    f.write<float>("float", s, {d.nz, d.ny, d.nx});
    f.write_attribute("/", "element_size_um", std::vector<double>{3, 3, 3});
    f.write<std::int32_t>("/flat", std::vector<std::int32_t>(54, 1), {9, 6});
    f.write_attribute("/flat", "units", "m");
    EXPECT_FALSE(fs::exists(at("scan.h5")));  // not before commit
    f.commit();
  }
  const GrayVolume a = read_volume(at("scan.h5").string() + ":/scan/volume");
  EXPECT_DOUBLE_EQ(a.voxel_size, 2e-5);
  expect_levels(a, d, [](auto x, auto y, auto z) { return 260.0 * pattern(x, y, z); });
  const GrayVolume b = read_hdf5_volume(at("scan.h5"), "float");
  EXPECT_DOUBLE_EQ(b.voxel_size, 3e-6);  // file attribute, micrometres
  for (std::size_t i : {0u, 100u, 215u}) {
    const std::size_t x = i % 9, y = i / 9 % 6, z = i / 54;
    EXPECT_NEAR(b.value_offset + b.value_scale * b.data[i], -2.0 + 0.5 * pattern(x, y, z), 0.5 * b.value_scale);
  }
  const std::string whole = slurp(at("scan.h5"));
  for (std::size_t cut : {std::size_t{0}, whole.size() / 3, whole.size() - 100}) {
    spit(at("cut.h5"), whole.substr(0, cut));
    expect_error([&] { read_volume(at("cut.h5").string() + ":/scan/volume"); }, at("cut.h5").string(), {});
  }
  const Hdf5File f = Hdf5File::open(at("scan.h5"));
  EXPECT_EQ(f.read_string_attribute("/flat", "units").value(), "m");
  EXPECT_FALSE(f.read_string_attribute("/flat", "absent").has_value());
  EXPECT_EQ(f.dataset_info("/flat").shape, (std::vector<std::size_t>{9, 6}));
  EXPECT_EQ(f.read<double>("/flat"), std::vector<double>(54, 1.0));
  const std::string h5 = at("scan.h5").string();
  expect_error([&] { read_volume(h5 + ":/nothing"); }, h5, {"/nothing", "no such dataset"});
  expect_error([&] { read_volume(h5 + ":/flat"); }, h5, {"2 dimensions", "9 x 6"});
  expect_error([&] { read_volume(h5); }, h5, {"name the dataset"});
  spit(at("fake.h5"), "not hdf5 at all");
  expect_error([&] { read_volume(at("fake.h5").string() + ":/x"); }, at("fake.h5").string(), {"not an HDF5 file"});
  expect_error([&] { read_volume(at("none.h5").string() + ":/x"); }, at("none.h5").string(), {"no such file"});
}

TEST_F(VolumeIo, Hdf5FileNotCommittedLeavesNothing) {
  {
    Hdf5File f = Hdf5File::create(at("half.h5"));
    f.write<double>("/a", std::vector<double>{1, 2, 3});
  }
  EXPECT_EQ(files(), 0u);
}

TEST_F(VolumeIo, FailedWritesLeaveNoFileAndUnknownFormats) {
  auto big = patterned<LabelVolume>(kDims, 1e-5);
  big.at(3, 2, 1) = 70000;
  EXPECT_THROW(write_metaimage(at("big.mhd"), big, 16), std::invalid_argument);
  EXPECT_THROW(write_metaimage(at("big.mha"), big, 16), std::invalid_argument);
  EXPECT_THROW(write_tiff_stack(at("big.tif"), big, 16), std::invalid_argument);
  EXPECT_THROW(write_labels(at("big.png"), big), std::invalid_argument);
  EXPECT_EQ(files(), 0u);
  spit(at("keep.mhd"), "old");
  EXPECT_THROW(write_metaimage(at("keep.mhd"), big, 16), std::invalid_argument);
  EXPECT_EQ(slurp(at("keep.mhd")), "old");
  EXPECT_EQ(files(), 1u);
  spit(at("scan.png"), "png");
  expect_error([&] { read_volume(at("scan.png").string()); }, at("scan.png").string(),
               {"unknown volume format", ".png"});
}

}  // namespace

#include "engine/checkpoint.hpp"

#include "engine/atomic_file.hpp"

#include <cstring>
#include <fstream>
#include <stdexcept>
// Eigen vectors and quaternions are plain arrays of doubles (ints for Image) in
// memory; they are written as bytes.

namespace regolith {
namespace {

constexpr char kMagic[8] = {'R', 'G', 'L', 'C', 'K', 'P', 'T', '5'};
// Versions 3 and 4 are read too. They have arrays since dropped: the pairs'
// image keys (before 5; derived from the shifts and the clumps' image counts)
// and their torques on their first elements' clumps (before 4; the pair pass
// sums those without a slot).
constexpr char kOldestVersion = '3';
constexpr std::uint32_t kByteOrderMark = 0x01020304u;

struct Writer {
  std::ostream& out;
  template <class T>
  void raw(const T& v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    raw<std::uint64_t>(v.size());
    if (!v.empty())
      out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(sizeof(T) * v.size()));
  }
  void str(const std::string& s) {
    raw<std::uint64_t>(s.size());
    out.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  /// An array that versions before `since` carried: not written.
  template <class T>
  void retired(char /*since*/) {}
  /// History columns as whole ContactHistory records (see each_array).
  void history(const std::vector<Vec3>& spring, const std::vector<Vec3>& rolling) {
    std::vector<ContactHistory> whole(spring.size());
    for (std::size_t k = 0; k < whole.size(); ++k)
      whole[k] = {spring[k], k < rolling.size() ? rolling[k] : Vec3(Vec3::Zero())};
    vec(whole);
  }
};

struct Reader {
  std::istream& in;
  const std::string& file;
  char version = kMagic[sizeof kMagic - 1];
  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(file + ": checkpoint: " + what); }
  template <class T>
  T raw() {
    T v{};
    if (!in.read(reinterpret_cast<char*>(&v), sizeof(T))) fail("truncated");
    return v;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    const auto n = raw<std::uint64_t>();
    if (n > (std::uint64_t(1) << 34) / sizeof(T)) fail("implausible array length");
    v.resize(n);
    if (n && !in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(sizeof(T) * n)))
      fail("truncated");
  }
  /// An array that versions before `since` carried: read and dropped.
  template <class T>
  void retired(char since) {
    if (version >= since) return;
    std::vector<T> dropped;
    vec(dropped);
  }
  std::string str() {
    const auto n = raw<std::uint64_t>();
    if (n > (std::uint64_t(1) << 30)) fail("implausible text length");
    std::string s(n, '\0');
    if (n && !in.read(s.data(), static_cast<std::streamsize>(n))) fail("truncated");
    return s;
  }
  void history(std::vector<Vec3>& spring, std::vector<Vec3>& rolling) {
    std::vector<ContactHistory> whole;
    vec(whole);
    spring.resize(whole.size());
    rolling.resize(whole.size());
    for (std::size_t k = 0; k < whole.size(); ++k) {
      spring[k] = whole[k].tangential_spring;
      rolling[k] = whole[k].rolling_torque;
    }
  }
};

// One list of every array of the state, so writing and reading cannot drift apart.
// Histories are stored as whole ContactHistory records, with a zero rolling
// torque where the model keeps none, so a file reads the same for any model.
template <class Io, class State>
void each_array(Io& io, State& s) {
  io.vec(s.clump_position);
  io.vec(s.clump_velocity);
  io.vec(s.clump_angular_velocity);
  io.vec(s.clump_force);
  io.vec(s.clump_torque);
  io.vec(s.clump_orientation);
  io.vec(s.clump_fixed);
  io.vec(s.clump_image);
  io.vec(s.element_position);
  io.vec(s.element_force);
  io.vec(s.element_torque);
  io.vec(s.position_at_rebuild);
  io.vec(s.clump_margin);
  io.vec(s.contacts.first);
  io.vec(s.contacts.second);
  io.vec(s.contacts.image_shift);
  io.template retired<Image>('5');
  io.history(s.contacts.tangential_spring, s.contacts.rolling_torque);
  io.vec(s.contacts.row_start);
  io.vec(s.contacts.column_start);
  io.vec(s.contacts.column_pairs);
  io.vec(s.contacts.force_on_first);
  io.template retired<Vec3>('4');
  io.vec(s.contacts.torque_on_second);
  io.vec(s.wall_force);
  io.vec(s.wall_torque);
  io.history(s.wall_spring, s.wall_rolling);
  io.vec(s.wall_active);
  io.vec(s.wall_remove_at);
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  write_file_atomically(file, [&](std::ostream& out) {
    Writer w{out};
    out.write(kMagic, sizeof kMagic);
    w.raw(kByteOrderMark);
    w.raw<std::uint32_t>(sizeof(Vec3));
    w.raw<std::uint32_t>(sizeof(ContactHistory));
    w.str(c.text);
    w.raw<std::uint64_t>(c.numbers.size());
    for (const auto& [k, v] : c.numbers) {
      w.str(k);
      w.raw(v);
    }
    w.raw(c.state.time);
    w.raw(c.state.steps);
    w.raw(c.state.rebuilds);
    each_array(w, c.state);
  });
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  Reader r{in, name};
  if (!in) r.fail("cannot open");
  char magic[sizeof kMagic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic - 1) != 0)
    r.fail("not a regolith checkpoint");
  r.version = magic[sizeof magic - 1];
  if (r.version < kOldestVersion || r.version > kMagic[sizeof kMagic - 1])
    r.fail(std::string("a checkpoint of version ") + r.version + "; this build reads versions " + kOldestVersion +
           " to " + kMagic[sizeof kMagic - 1] + " (rerun the scenario from the start)");
  if (r.raw<std::uint32_t>() != kByteOrderMark) r.fail("written on a machine of another byte order");
  if (r.raw<std::uint32_t>() != sizeof(Vec3) || r.raw<std::uint32_t>() != sizeof(ContactHistory))
    r.fail("written by a build with another data layout");
  Checkpoint c;
  c.text = r.str();
  const auto n = r.raw<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    std::string key = r.str();
    c.numbers[key] = r.raw<double>();
  }
  c.state.time = r.raw<double>();
  c.state.steps = r.raw<std::uint64_t>();
  c.state.rebuilds = r.raw<std::uint64_t>();
  each_array(r, c.state);
  if (in.peek() != std::char_traits<char>::eof()) r.fail("trailing bytes");
  return c;
}

}  // namespace regolith

#include "engine/particle_csv.hpp"

#include "engine/atomic_file.hpp"
#include "engine/simulation.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace regolith {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::vector<SphereRecord> read_sphere_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the particle file");
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") != std::string::npos && line[line.find_first_not_of(" \t\r")] != '#') break;
  }
  const auto header = split_csv_line(line);
  static const std::array<const char*, 10> known{"x", "y", "z", "radius", "vx", "vy", "vz", "wx", "wy", "wz"};
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < header.size(); ++k) {
    bool ok = false;
    for (const char* name : known) ok = ok || header[k] == name;
    if (!ok)
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": unknown column '" + header[k] +
                               "' (expected x,y,z,radius,vx,vy,vz and optionally wx,wy,wz)");
    if (!column.emplace(header[k], k).second)
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": column '" + header[k] +
                               "' appears twice");
  }
  for (const char* required : {"x", "y", "z", "radius", "vx", "vy", "vz"})
    if (!column.count(required))
      throw std::runtime_error(file.string() + ": missing required column '" + std::string(required) + "'");

  std::vector<SphereRecord> spheres;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto cells = split_csv_line(line);
    if (cells.size() != header.size())
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                               " fields, header has " + std::to_string(header.size()));
    auto value = [&](const char* name) {
      const auto it = column.find(name);
      if (it == column.end()) return 0.0;
      const std::string& text = cells[it->second];
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
        throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": column '" + name +
                                 "': not a finite number: '" + text + "'");
      return v;
    };
    SphereRecord s;
    s.position = {value("x"), value("y"), value("z")};
    s.radius = value("radius");
    if (!(s.radius > 0.0))
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": column 'radius' must be > 0");
    s.velocity = {value("vx"), value("vy"), value("vz")};
    s.angular_velocity = {value("wx"), value("wy"), value("wz")};
    spheres.push_back(s);
  }
  if (spheres.empty()) throw std::runtime_error(file.string() + ": no particles");
  return spheres;
}

void write_state_csv(const std::filesystem::path& file, const Simulation& sim) {
  write_file_atomically(file, [&](std::ostream& out) {
    const ElementStore& e = sim.elements();
    const ClumpStore& c = sim.clumps();
    const PeriodicBox& box = sim.periodic_box();
    out << "id,x,y,z,radius,vx,vy,vz,wx,wy,wz\n";
    char buf[512];
    for (std::size_t k = 0; k < e.size(); ++k) {
      const ClumpId o = e.owner[k];
      // Positions wrapped into the periodic box, as a user expects to read them.
      const Vec3 x = e.position[k] - box.offset(box.wrap_count(e.position[k]));
      const Vec3 arm = e.position[k] - c.position[o];
      const Vec3 v = c.velocity[o] + c.angular_velocity[o].cross(arm);
      const Vec3& w = c.angular_velocity[o];
      std::snprintf(buf, sizeof buf, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", k, x.x(),
                    x.y(), x.z(), e.radius[k], v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
      out << buf;
    }
  });
}

}  // namespace regolith

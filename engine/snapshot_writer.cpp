#include "engine/snapshot_writer.hpp"

#include "engine/atomic_file.hpp"
#include "preprocessing/hdf5_file.hpp"

#include <cstdio>

namespace regolith {

SnapshotEntry write_snapshot(const std::filesystem::path& dir, const std::string& name, const Simulation& sim) {
  const ElementStore& e = sim.elements();
  const ClumpStore& c = sim.clumps();
  const std::size_t n = e.size();
  std::vector<double> position(3 * n), velocity(3 * n);
  std::vector<std::uint32_t> clump(n);
  std::vector<std::uint8_t> fixed(n);
  const PeriodicBox& box = sim.periodic_box();
  for (std::size_t k = 0; k < n; ++k) {
    const ClumpId owner = e.owner[k];
    const Vec3 v = c.velocity[owner] + c.angular_velocity[owner].cross(e.position[k] - c.position[owner]);
    // The engine keeps positions unwrapped; the snapshot shows each clump, whole,
    // at the image of its centre inside the periodic box.
    const Vec3 x = e.position[k] - box.offset(box.wrap_count(c.position[owner]));
    for (int a = 0; a < 3; ++a) {
      position[3 * k + a] = x[a];
      velocity[3 * k + a] = v[a];
    }
    clump[k] = owner;
    fixed[k] = c.fixed[owner];
  }
  const std::string file = name + ".h5";
  const std::lock_guard lock(prep::hdf5_mutex());
  auto h5 = prep::Hdf5File::create(dir / file);
  h5.write<double>("/position", position, {n, 3});
  h5.write<double>("/velocity", velocity, {n, 3});
  h5.write<double>("/radius", e.radius);
  h5.write<std::uint32_t>("/clump", clump);
  h5.write<std::uint8_t>("/fixed", fixed);
  h5.write_attribute("/", "time", sim.time());
  h5.write_attribute("/position", "units", "m");
  h5.write_attribute("/velocity", "units", "m/s");
  h5.write_attribute("/radius", "units", "m");
  h5.commit();
  return {file, sim.time(), n};
}

void write_snapshot_series(const std::filesystem::path& xdmf_file, const std::vector<SnapshotEntry>& entries) {
  write_file_atomically(xdmf_file, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
        << "  <Grid Name=\"elements\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const SnapshotEntry& s : entries) {
      char time[32];
      std::snprintf(time, sizeof time, "%.9g", s.time);
      const std::string n = std::to_string(s.elements);
      auto item = [&](const char* what, const char* type, int precision, const std::string& dims) {
        out << "     <DataItem Format=\"HDF\" NumberType=\"" << type << "\" Precision=\"" << precision
            << "\" Dimensions=\"" << dims << "\">" << s.file << ":/" << what << "</DataItem>\n";
      };
      out << "   <Grid Name=\"t" << time << "\" GridType=\"Uniform\">\n    <Time Value=\"" << time << "\"/>\n"
          << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
          << "    <Geometry GeometryType=\"XYZ\">\n";
      item("position", "Float", 8, n + " 3");
      out << "    </Geometry>\n    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      item("radius", "Float", 8, n);
      out << "    </Attribute>\n    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
      item("velocity", "Float", 8, n + " 3");
      out << "    </Attribute>\n    <Attribute Name=\"clump\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      item("clump", "UInt", 4, n);
      out << "    </Attribute>\n    <Attribute Name=\"fixed\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      item("fixed", "UChar", 1, n);
      out << "    </Attribute>\n   </Grid>\n";
    }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
  });
}

}  // namespace regolith

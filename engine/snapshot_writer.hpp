// ParaView-readable snapshots: one HDF5 file per snapshot with the elements'
// positions, radii, clump ids, velocities and a fixed flag, and an XDMF file
// that lists them as a time series of point sets. In ParaView: open the .xdmf
// (Xdmf3 reader), then apply Glyph with a sphere, scale by "radius" (factor 2
// for diameters) and colour by "clump" or "velocity". All files are written
// atomically.
#pragma once

#include "engine/simulation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace regolith {

struct SnapshotEntry {
  std::string file;  // relative to the XDMF file's directory
  double time = 0.0;
  std::size_t elements = 0;
};

/// Writes one snapshot; returns its entry (file relative to `xdmf_dir`).
SnapshotEntry write_snapshot(const std::filesystem::path& xdmf_dir, const std::string& name, const Simulation& sim);

/// Writes the XDMF time series of the given snapshots.
void write_snapshot_series(const std::filesystem::path& xdmf_file, const std::vector<SnapshotEntry>& entries);

}  // namespace regolith

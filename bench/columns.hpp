// The peer-comparison cases of issue 7 (docs/benchmarks.md):
//  B1: a settled column of spheres, diameters uniform in 0.06-0.10 mm, density
//      2700 kg/m^3, Table 3 contact law, dt 1e-6 s, gravity 9.81 m/s^2, floor
//      z = 0, back wall x = 0, gate x = W, periodic in y with depth 0.4 mm,
//      width:height about 1:1.3. Timed settled (gate in place) and flowing
//      (gate removed at the start of the timed run).
//  B2: the same with ten-sphere clumps in random orientations.
// 3,000 and 30,000 elements are settled here (once, cached in bench-cache/);
// 300,000 is the settled 30,000-element column tiled ten times along the
// periodic y axis (depth 4 mm), so it is settled too.
#pragma once

#include "bench/beds.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

namespace regolith::bench {

enum class Phase { settled, flowing };

struct ColumnSpec {
  BedKind kind = BedKind::spheres;
  std::size_t elements = 30000;  // 3,000, 30,000 or 300,000
  Phase phase = Phase::settled;
  int threads = 1;
  /// Verlet skin, m; 0 leaves the engine's default (SimulationParams::skin).
  /// A performance setting only: the results are the same bits for any skin.
  double skin = 0.0;
};

struct Column {
  std::unique_ptr<Simulation> sim;
  double width = 0.0;  // gate position x = W, m
  double depth = 0.0;  // y period, m
};

/// The settled specimen (settling and caching it first if needed), ready to step.
Column make_column(const ColumnSpec& spec, const std::filesystem::path& cache = "bench-cache");

/// Writes the column as a LIGGGHTS `atom_style granular` data file (spheres
/// only: id type diameter density x y z); returns the number of atoms.
std::size_t write_liggghts_data(const Column& column, const std::filesystem::path& file);

/// Writes the column for LAMMPS: an `atom_style sphere` data file with a
/// Molecules section (read with `fix ID all property/atom mol` and `read_data
/// FILE fix ID NULL Molecules`), one molecule per clump, and, for clumps of
/// several spheres, `rigid_file` in `fix rigid/small ... infile` form (each
/// body's mass, centre of mass and inertia tensor in the world frame, as
/// regolith has them, so LAMMPS does not recompute them from overlapping
/// spheres). Atoms are wrapped into the periodic y range with image flags, so
/// a clump across the period stays whole. Returns the number of atoms.
std::size_t write_lammps_data(const Column& column, const std::filesystem::path& file,
                              const std::filesystem::path& rigid_file);

BedKind parse_kind(const std::string& name);
Phase parse_phase(const std::string& name);

}  // namespace regolith::bench

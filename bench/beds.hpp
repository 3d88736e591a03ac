// The benchmark specimens: settled beds of spheres (diameters uniform in
// 0.06-0.10 mm) and of ten-sphere clumps, Table 3 contact law, on a floor,
// periodic in x and y. A block is settled once under gravity and cached on disk
// (bench-cache/ in the working directory); larger beds tile the block along the
// periodic x axis, so they are settled beds too.
#pragma once

#include "engine/simulation.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

namespace regolith::bench {

enum class BedKind { spheres, clumps10 };

struct BedSpec {
  BedKind kind = BedKind::spheres;
  std::size_t tiles = 1;  // copies of the settled block along x
  int threads = 1;
};

/// A ten-sphere grain roughly the shape of the paper's mean FJS-1 grain
/// (b/a 0.72, c/b 0.69): two rows of five spheres inside an ellipsoid; scale 1
/// is 0.15 mm long.
ClumpTemplate ten_sphere_clump(double scale);

/// A specimen as stored in bench-cache/: templates and clump placements.
struct BlockClump {
  TemplateId shape;
  Vec3 position;
  Quat orientation;
};
struct Block {
  std::vector<ClumpTemplate> templates;
  std::vector<BlockClump> clumps;
};
/// Writes the templates and the current clump placements of `sim` (wrapped into its periodic box).
void save_block(const std::filesystem::path& file, const Block& b, const Simulation& sim);
/// False if the file is missing or incomplete.
bool load_block(const std::filesystem::path& file, Block& b);

/// True when REGOLITH_BENCH_QUICK is set (the CI smoke run): specimens are then
/// settled for 2 ms only, and cached under other names, so that the benchmarks
/// can be checked to run in seconds on a fresh clone. Timings of such a run mean
/// nothing.
bool quick_specimens();

/// Elements in one block of each kind.
std::size_t block_elements(BedKind kind);

/// A ready-to-step simulation of the settled bed (initialized).
std::unique_ptr<Simulation> make_bed(const BedSpec& spec, const std::filesystem::path& cache = "bench-cache");

}  // namespace regolith::bench

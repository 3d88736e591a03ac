// B2's clump shapes for LIGGGHTS's multisphere fixes. LIGGGHTS-PUBLIC builds
// its rigid clumps only through its own insertion (`fix insert/pack` with a
// `fix particledistribution/discrete` of `fix particletemplate/multisphere`
// shapes), not from a data file, so bench/compare-peers.sh has LIGGGHTS settle
// a column of the same clumps itself: the same ten shapes, in the same numbers,
// with regolith's mass and principal moments (not LIGGGHTS's Monte Carlo
// estimates), in the same box. The two specimens are then alike in their
// statistics (count, sizes, shapes, width, packing), not grain by grain.
#pragma once

#include "bench/columns.hpp"

#include <filesystem>

namespace regolith::bench {

/// Writes `dir/templateK.txt` (one line "x y z r" per sphere, principal body
/// frame, m) for each clump template of the column, and `dir/templates.in`:
/// LIGGGHTS commands defining one `particletemplate/multisphere` per template
/// and the `particledistribution/discrete/numberbased` fix `pdd` with each
/// template's share of the column's clumps. Returns the number of templates.
std::size_t write_liggghts_multisphere(const Column& column, const std::filesystem::path& dir);

}  // namespace regolith::bench

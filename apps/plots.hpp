// Plots of the tool's results, drawn with matplotlib by the scripts in
// scripts/ from a JSON file of the plotted data written beside them.
#pragma once

#include "preprocessing/segment.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace regolith {

/// Runs `python3 SCRIPT DIR` for a script of scripts/; throws if it fails.
void run_plot_script(const std::string& script, const std::filesystem::path& dir);

/// histogram.png, grain_size.png and zingg.png in dir.
void write_segmentation_plots(const std::filesystem::path& dir, const prep::SegmentResult& result);

}  // namespace regolith

// `regolith segment`: a CT volume to individual grains with size and shape
// statistics; writes GRAINS.h5 and optionally the label volume, a JSON report
// and plots.
#include "apps/segment_command.hpp"

#include "apps/plots.hpp"
#include "engine/atomic_file.hpp"
#include "preprocessing/grain_file.hpp"
#include "preprocessing/volume_io.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>

namespace regolith {
namespace {

nlohmann::json report_json(const prep::SegmentResult& r, const SegmentCommandOptions& o, const std::string& volume,
                           double wall) {
  nlohmann::json j;
  j["volume"] = volume;
  j["voxel_size_m"] = r.labels.voxel_size;
  j["dims"] = {r.labels.dims.nx, r.labels.dims.ny, r.labels.dims.nz};
  j["threshold"] = {{"valley", r.threshold.valley.threshold},
                    {"otsu", r.threshold.otsu},
                    {"used", r.threshold.used},
                    {"rule", o.options.threshold_rule},
                    {"void_peak", r.threshold.valley.void_peak},
                    {"solid_peak", r.threshold.valley.solid_peak}};
  j["vessel"] = {{"found", r.vessel.found},
                 {"axis_voxel", {r.vessel.cx, r.vessel.cy}},
                 {"inner_radius_m", r.vessel.inner_radius * r.labels.voxel_size},
                 {"outer_radius_m", r.vessel.outer_radius * r.labels.voxel_size}};
  j["cupping_correction_gray_levels"] = r.cupping_correction;
  nlohmann::json method = {{"name", o.options.method}};
  if (o.options.method == "watershed") {
    method["h_voxels"] = r.separation.h_used;
    method["merge_ratio"] = o.options.separation.merge_ratio;
    method["neck_contrast"] = o.options.neck_contrast;
  }
  if (o.options.method == "erosion") {
    method["erosions"] = o.options.separation.erosions;
    method["neighbourhood"] = static_cast<int>(o.options.separation.erosion_neighbourhood);
  }
  method["markers"] = r.separation.markers;
  j["method"] = method;
  j["min_diameter_m"] = o.options.min_diameter;
  j["grains_found"] = r.grains.size();
  j["grains_separated"] = r.separation.labels;
  j["phantoms_removed"] = r.phantoms_removed;
  j["border_grains"] = r.border_grains;
  j["grains_in_stats"] = r.population.grains;
  j["d10_m"] = r.population.d10;
  j["d50_m"] = r.population.d50;
  j["d90_m"] = r.population.d90;
  j["b_over_a"] = {{"mean", r.population.b_over_a_mean}, {"sd", r.population.b_over_a_sd}};
  j["c_over_b"] = {{"mean", r.population.c_over_b_mean}, {"sd", r.population.c_over_b_sd}};
  nlohmann::json zingg;
  for (int k = 0; k < 4; ++k) zingg[prep::zingg_name(static_cast<prep::ZinggClass>(k))] = r.population.zingg[k];
  j["zingg"] = zingg;
  nlohmann::json steps;
  for (const auto& [name, seconds] : r.timings) steps[name] = seconds;
  j["timings_s"] = steps;
  j["wall_s"] = wall;
  return j;
}

}  // namespace

int segment_command(const SegmentCommandOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  prep::GrayVolume gray = prep::read_volume(o.volume);
  if (o.voxel_size > 0.0) gray.voxel_size = o.voxel_size;
  if (!(gray.voxel_size > 0.0))
    throw prep::InputError(o.volume + ": no voxel size in the file; give it with --voxel-size (metres)");
  if (!o.quiet)
    std::printf("regolith segment: %s, %zu x %zu x %zu voxels of %.3g m, %d-bit\n", o.volume.c_str(), gray.dims.nx,
                gray.dims.ny, gray.dims.nz, gray.voxel_size, gray.bits);
  prep::SegmentResult r = prep::segment(std::move(gray), o.options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  prep::write_grain_file(o.out, r, {o.volume, o.options.method});
  if (!o.labels.empty()) prep::write_labels(o.labels, r.labels);
  const nlohmann::json report = report_json(r, o, o.volume, wall);
  if (!o.json.empty()) write_file_atomically(o.json, [&](std::ostream& out) { out << report.dump(2) << "\n"; });
  if (!o.plots.empty()) write_segmentation_plots(o.plots, r);

  if (!o.quiet) {
    const auto& p = r.population;
    std::printf("  threshold: valley %d, Otsu %d (used %d); vessel %s\n", r.threshold.valley.threshold,
                r.threshold.otsu, r.threshold.used, r.vessel.found ? "found and excluded" : "not found");
    std::printf("  %s: %u regions, %zu phantom grains below %.3g m removed, %zu grains (%zu cut by the border)\n",
                o.options.method.c_str(), r.separation.labels, r.phantoms_removed, o.options.min_diameter,
                r.grains.size(), r.border_grains);
    std::printf("  D10 %.4g m, D50 %.4g m, D90 %.4g m (by mass, %zu grains)\n", p.d10, p.d50, p.d90, p.grains);
    std::printf("  b/a %.3f +- %.3f, c/b %.3f +- %.3f; Zingg: %zu equidimensional, %zu disc, %zu rod, %zu blade\n",
                p.b_over_a_mean, p.b_over_a_sd, p.c_over_b_mean, p.c_over_b_sd, p.zingg[0], p.zingg[1], p.zingg[2],
                p.zingg[3]);
    std::printf("  wrote %s in %.2f s\n", o.out.string().c_str(), wall);
  }
  return 0;
}

}  // namespace regolith

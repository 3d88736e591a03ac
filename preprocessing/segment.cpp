#include "preprocessing/segment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace regolith::prep {
namespace {

class StepTimer {
 public:
  explicit StepTimer(std::vector<std::pair<std::string, double>>& out) : out_(out) {}
  void lap(const char* name) {
    const auto now = std::chrono::steady_clock::now();
    out_.emplace_back(name, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }

 private:
  std::vector<std::pair<std::string, double>>& out_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

ThresholdReport thresholds(const Histogram& h, const std::string& rule) {
  ThresholdReport t;
  t.valley = valley_threshold(h);
  t.otsu = otsu_threshold(h);
  t.used = rule == "otsu" ? t.otsu : t.valley.threshold;
  return t;
}

}  // namespace

SegmentResult segment(GrayVolume gray, const SegmentOptions& options) {
  if (gray.size() == 0) throw InputError("segment: the volume is empty");
  if (gray.size() >= (std::size_t{1} << 32))
    throw InputError("segment: volumes of 2^32 voxels or more are not supported (32-bit voxel indices)");
  if (!(gray.voxel_size > 0.0)) throw InputError("segment: the voxel size is unknown (give --voxel-size)");
  const SeparationMethod* method = find_separation_method(options.method);
  if (!method) throw InputError("segment: unknown separation method '" + options.method + "'");
  if (options.threshold_rule != "valley" && options.threshold_rule != "otsu")
    throw InputError("segment: unknown threshold rule '" + options.threshold_rule + "' (valley or otsu)");
  const Executor exec(options.threads);
  SegmentResult r;
  StepTimer timer(r.timings);

  // A first threshold over everything finds the vessel; the final one is taken
  // inside it, where only void and grains remain.
  const ThresholdReport rough = thresholds(gray_histogram(gray), options.threshold_rule);
  r.vessel = find_vessel(gray, rough.valley);
  MaskVolume roi = region_inside(gray.dims, gray.voxel_size, r.vessel, options.vessel_margin);
  timer.lap("vessel");
  if (options.correct_cupping) {
    r.cupping_correction = correct_cupping(gray, roi, r.vessel, rough.used);
    timer.lap("cupping correction");
  }
  r.histogram = gray_histogram(gray, &roi);
  r.threshold = thresholds(r.histogram, options.threshold_rule);
  timer.lap("threshold");

  MaskVolume mask(gray.dims, gray.voxel_size, 0);
  for (std::size_t i = 0; i < gray.size(); ++i) mask.data[i] = roi.data[i] && gray.data[i] > r.threshold.used;
  // Only an 8-bit copy of the gray levels stays, for the seam test of the
  // watershed's merge; the rest is not needed any more.
  SeparationSettings separation = options.separation;
  Volume<std::uint8_t> gray8;
  if (options.neck_contrast > 0.0 && options.method == "watershed") {
    const double lo = r.histogram.min_level, hi = std::max(r.histogram.max_level, r.histogram.min_level + 1);
    auto to8 = [&](double v) { return std::clamp(std::round(255.0 * (v - lo) / (hi - lo)), 0.0, 255.0); };
    gray8 = Volume<std::uint8_t>(gray.dims, gray.voxel_size, 0);
    for (std::size_t i = 0; i < gray.size(); ++i) gray8.data[i] = static_cast<std::uint8_t>(to8(gray.data[i]));
    const double solid = r.threshold.valley.solid_peak, contrast = solid - r.threshold.valley.void_peak;
    separation.gray = &gray8;
    separation.neck_level = to8(solid - options.neck_contrast * contrast);
  }
  std::vector<std::uint16_t>().swap(gray.data);
  std::vector<std::uint8_t>().swap(roi.data);
  LabelVolume labels;
  r.separation = method->run(std::move(mask), separation, exec, labels);
  timer.lap("separation");

  // Drop phantom grains and relabel the rest 1..N in order.
  std::vector<GrainMeasure> found = measure_grains(labels);
  std::vector<std::uint32_t> relabel(r.separation.labels + 1, 0);
  std::uint32_t next = 0;
  for (GrainMeasure& g : found) {
    if (g.equivalent_diameter < options.min_diameter) {
      ++r.phantoms_removed;
      continue;
    }
    relabel[g.label] = ++next;
    g.label = next;
    r.grains.push_back(g);
  }
  for (std::uint32_t& l : labels.data) l = relabel[l];
  r.labels = std::move(labels);
  for (const GrainMeasure& g : r.grains) {
    r.border_grains += g.touches_border;
    r.in_stats.push_back(options.border_grains_in_stats || !g.touches_border);
  }
  r.population = population_stats(r.grains, r.in_stats);
  timer.lap("measure");
  return r;
}

}  // namespace regolith::prep

// Validation of the segmentation against synthetic CT phantoms with exact
// labels (ctest label `validation`; results in docs/segmentation.md): watershed
// with default settings on phantoms without and with cupping and ring
// artefacts, larger grains, the paper's erosion method at K = 2, 4, 7 beside
// it, and the time of a large volume (memory: measure `regolith segment` with
// /usr/bin/time -v). Prints a Markdown table; exits nonzero if a target fails.
#include "preprocessing/phantom.hpp"
#include "preprocessing/segment.hpp"
#include "preprocessing/segmentation_score.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace regolith::prep;

namespace {

struct Row {
  SegmentationScore score;
  PopulationStats truth, found;
  double seconds = 0;
};

Row evaluate(const Phantom& p, const SegmentOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const SegmentResult r = segment(p.gray, o);
  Row row;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  LabelVolume truth = p.truth;
  truth.voxel_size = p.gray.voxel_size;
  const auto tm = measure_grains(truth);
  std::vector<std::uint32_t> ignore;
  std::vector<bool> keep;
  for (const auto& g : tm) {
    keep.push_back(!g.touches_border && g.equivalent_diameter >= o.min_diameter);
    if (!keep.back()) ignore.push_back(g.label);
  }
  row.score = score_segmentation(truth, r.labels, ignore);
  row.truth = population_stats(tm, keep);
  row.found = r.population;
  return row;
}

bool print(const char* phantom, const char* method, const Row& r, bool check) {
  const double ba = r.found.b_over_a_mean - r.truth.b_over_a_mean;
  const double cb = r.found.c_over_b_mean - r.truth.c_over_b_mean;
  const double d50 = (r.found.d50 - r.truth.d50) / r.truth.d50;
  std::printf("| %s | %s | %zu | %.3f | %.3f | %.3f | %zu / %zu | %+.3f | %+.3f | %+.1f%% | %.2f |\n", phantom, method,
              r.score.truth_grains, r.score.recall, r.score.precision, r.score.mean_iou, r.score.over_segmented,
              r.score.under_segmented, ba, cb, 100 * d50, r.seconds);
  return !check || (r.score.recall >= 0.95 && r.score.precision >= 0.95 && r.score.mean_iou >= 0.85 &&
                    std::abs(ba) <= 0.02 && std::abs(cb) <= 0.02 && std::abs(d50) <= 0.03);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t large = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 400;
  bool ok = true;
  std::printf(
      "| phantom | method | truth grains | recall | precision | mean IoU | over / under | b/a error | c/b error "
      "| D50 error | seconds |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int artefacts = 0; artefacts < 2; ++artefacts) {
    for (std::uint64_t seed : {1, 2, 3}) {
      PhantomSpec s;
      s.voxel_size = 6e-6;
      s.seed = seed;
      if (artefacts) s.cupping = 0.2, s.ring_amplitude = 8.0;
      const Phantom p = make_phantom(s);
      const std::string name =
          std::string(artefacts ? "160^3, cupping 0.2 + rings 8" : "160^3") + ", seed " + std::to_string(seed);
      SegmentOptions o;
      o.correct_cupping = artefacts;
      ok = print(name.c_str(), "watershed (default)", evaluate(p, o), true) && ok;
      if (seed != 1) continue;
      for (int k : {2, 4, 7}) {
        SegmentOptions e = o;
        e.method = "erosion";
        e.separation.erosions = k;
        print(name.c_str(), ("erosion K = " + std::to_string(k)).c_str(), evaluate(p, e), false);
      }
    }
  }
  // Larger grains (30 voxels across), then a large volume of the default
  // phantom: its time is the speed target.
  {
    PhantomSpec s;
    s.dims = {256, 256, 256};
    s.voxel_size = 6e-6;
    s.mean_diameter_vox = 30;
    ok =
        print("256^3, 30-voxel grains", "watershed (default)", evaluate(make_phantom(s), SegmentOptions{}), true) && ok;
  }
  PhantomSpec s;
  s.dims = {large, large, large};
  s.voxel_size = 6e-6;
  const Row r = evaluate(make_phantom(s), SegmentOptions{});
  const std::string name = std::to_string(large) + "^3";
  ok = print(name.c_str(), "watershed (default)", r, true) && ok;
  if (r.seconds > 20.0) ok = false;
  std::printf("%s\n", ok ? "all targets met" : "SOME TARGET MISSED");
  return ok ? 0 : 1;
}

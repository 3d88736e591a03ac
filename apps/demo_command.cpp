// `regolith demo`: the whole chain on built-in data, as the README's first
// command. A synthetic micro-CT phantom of FJS-1-like grains is segmented into
// grains, each grain is fitted with clumps of K = 1 and K = 10 spheres, and the
// paper's collapse test runs twice on the fitted library, with spheres and with
// ten-sphere clumps; a table puts the two slope angles beside the paper's
// simulated and measured ones. Every output lands in one folder.
#include "apps/clump_command.hpp"
#include "apps/collapse_job.hpp"
#include "apps/commands.hpp"
#include "apps/phantom_command.hpp"
#include "apps/segment_command.hpp"

#include <chrono>
#include <cstdio>

namespace regolith {

int demo_command(const DemoOptions& demo, const CommonOptions& common) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir = demo.out;
  fs::create_directories(dir);
  std::printf("regolith demo: CT phantom -> segmentation -> clumps (K = 1, 10) -> collapse test (spheres, clumps)\n");
  std::printf("  output folder: %s\n\n", dir.string().c_str());

  std::printf("1. synthetic micro-CT of FJS-1-like grains (%zu^3 voxels of 6 um, noise, no vessel)\n",
              demo.phantom_size);
  PhantomCommandOptions ph;
  ph.spec.voxel_size = 6.0e-6;
  ph.spec.dims = {demo.phantom_size, demo.phantom_size, demo.phantom_size};
  ph.spec.seed = demo.seed;
  ph.out = dir / "ct" / "phantom.mhd";
  ph.truth = dir / "ct" / "truth.mhd";
  ph.quiet = true;
  if (int rc = phantom_command(ph)) return rc;

  std::printf("\n2. segmentation (histogram valley, distance-transform watershed)\n");
  SegmentCommandOptions seg;
  seg.volume = ph.out.string();
  seg.options.threads = common.threads;
  seg.out = dir / "GRAINS.h5";
  seg.json = dir / "segmentation.json";
  seg.plots = dir / "plots";
  if (int rc = segment_command(seg)) return rc;

  std::printf("\n3. clump fitting, virtual attraction\n");
  for (int k : {1, 10}) {
    ClumpCommandOptions cl;
    cl.grains = seg.out;
    cl.out = dir / ("LIBRARY_K" + std::to_string(k) + ".h5");
    cl.json = dir / ("clumps_K" + std::to_string(k) + ".json");
    cl.settings.fit.spheres = k;
    cl.threads = common.threads;
    if (int rc = clump_command(cl)) return rc;
  }

  std::printf(
      "\n4. collapse test on the fitted library (paper preset, Table 3 contact law; time step 1e-6 s\n"
      "   unless the clumps' smallest spheres need less)\n");
  struct Case {
    const char* name;
    int elements;
    std::size_t grains;
  };
  const Case cases[] = {{"spheres", 1, demo.sphere_grains}, {"clumps K=10", 10, demo.clump_grains}};
  double angle[2][2] = {};
  double wall[2] = {};
  for (int c = 0; c < 2; ++c) {
    CollapseJob job;
    job.scenario = resolve_collapse_scenario(
        {}, "paper",
        {"grains=" + std::to_string(cases[c].grains), "elements=" + std::to_string(cases[c].elements),
         "seed=" + std::to_string(demo.seed), "library=\"" + (dir / "LIBRARY_K10.h5").string() + "\"",
         "output.snapshot_every=0.02", "time_step=0"});
    job.out = dir / (cases[c].elements == 1 ? "collapse-spheres" : "collapse-clumps");
    job.threads = common.threads;
    job.quiet = common.quiet;
    job.label = cases[c].name;
    const nlohmann::json r = run_collapse_job(job);
    angle[c][0] = r["slope_angle_deg"];
    angle[c][1] = r["slope_angle_fit_deg"];
    wall[c] = r["wall_s"];
  }

  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\nslope angle at rest (deg)       regolith rule   regolith fit   paper (3000 grains)   measured\n");
  std::printf(
      "  spheres, %4zu grains            %6.1f          %6.1f          28.3                 28.6 (glass beads)\n",
      demo.sphere_grains, angle[0][0], angle[0][1]);
  std::printf("  clumps K=10, %4zu grains        %6.1f          %6.1f          39.8                 40.1 (FJS-1)\n",
              demo.clump_grains, angle[1][0], angle[1][1]);
  std::printf(
      "\nThe plain model, spheres or clumps, comes out flatter than the paper reports (docs/validation.md\n"
      "says by how much and which set-up choices move it; `regolith diagnose` looks for the cause).\n");
  std::printf("collapse wall time: spheres %.0f s, clumps %.0f s; whole demo %.0f s\n", wall[0], wall[1], total);
  std::printf("\nlook at: %s/plots/*.png (segmentation), %s/collapse-*/heap.png (heaps),\n", dir.string().c_str(),
              dir.string().c_str());
  std::printf("         %s/collapse-*/snapshots.xdmf in ParaView (Glyph: Sphere, scale by radius x 2)\n",
              dir.string().c_str());
  return 0;
}

}  // namespace regolith

// The regolith command-line tool: demo, run, collapse, sweep, phantom, segment, clump.
#include "apps/clump_command.hpp"
#include "apps/commands.hpp"
#include "apps/phantom_command.hpp"
#include "apps/segment_command.hpp"

#include "engine/parallel.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"regolith: image-based DEM of granular soils with rigid clumps of spheres"};
  app.require_subcommand(1);
  regolith::CommonOptions common;
  app.add_option("--threads", common.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet", common.quiet, "no progress lines");

  regolith::DemoOptions demo;
  auto* demo_cmd = app.add_subcommand(
      "demo", "the whole chain on built-in data: CT phantom, segmentation, clumps, collapse with spheres and clumps");
  demo_cmd->add_option("--out", demo.out, "output directory")->capture_default_str();
  demo_cmd->add_option("--phantom-size", demo.phantom_size, "voxels along each axis of the synthetic CT")
      ->capture_default_str()
      ->check(CLI::Range(64, 512));
  demo_cmd->add_option("--sphere-grains", demo.sphere_grains, "grains in the collapse with spheres")
      ->capture_default_str()
      ->check(CLI::Range(20, 100000));
  demo_cmd->add_option("--clump-grains", demo.clump_grains, "grains in the collapse with ten-sphere clumps")
      ->capture_default_str()
      ->check(CLI::Range(20, 100000));
  demo_cmd->add_option("--seed", demo.seed, "random seed")->capture_default_str();
  demo_cmd->add_option("--threads", common.threads, "worker threads (default: all cores)");
  demo_cmd->add_flag("--quiet", common.quiet, "no progress lines");

  std::filesystem::path scenario;
  std::vector<std::string> overrides;
  auto* run_cmd = app.add_subcommand("run", "run a scenario file (TOML) of spheres, boundaries and periodic axes");
  run_cmd->add_option("SCENARIO", scenario, "scenario file (.toml)")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--set", overrides, "override a scenario key: --set contact.kn=20 (repeatable)");
  run_cmd->add_option("--threads", common.threads, "worker threads (default: all cores)");
  run_cmd->add_flag("--quiet", common.quiet, "no progress lines");

  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // keep stdout and the stderr progress lines in order
  regolith::SegmentCommandOptions seg;
  std::string separation_nb = "6";
  auto* seg_cmd = app.add_subcommand("segment", "micro-CT volume to individual grains with size and shape statistics");
  seg_cmd->add_option("VOLUME", seg.volume, "volume: .tif/.tiff stack, .mhd/.mha, or file.h5:/dataset")->required();
  seg_cmd->add_option("--voxel-size", seg.voxel_size, "voxel size in metres (overrides the file)")
      ->check(CLI::PositiveNumber);
  seg_cmd->add_option("--method", seg.options.method, "separation of touching grains: watershed or erosion")
      ->capture_default_str()
      ->check(CLI::IsMember({"watershed", "erosion"}));
  seg_cmd->add_option("--erosions", seg.options.separation.erosions, "erosion method: number of erosions K")
      ->capture_default_str()
      ->check(CLI::Range(0, 254));
  seg_cmd->add_option("--erosion-neighbourhood", separation_nb, "erosion method: 6 or 26")
      ->capture_default_str()
      ->check(CLI::IsMember({"6", "26"}));
  seg_cmd->add_option("--h", seg.options.separation.h, "watershed: marker dynamic in voxels (0: automatic)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  seg_cmd
      ->add_option("--merge-ratio", seg.options.separation.merge_ratio,
                   "watershed: merge neighbours whose saddle is within this share of the lower peak (0: never)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  seg_cmd
      ->add_option("--neck-contrast", seg.options.neck_contrast,
                   "watershed: merge regions whose boundary is within this share of the contrast below solid (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  seg_cmd->add_option("--threshold", seg.options.threshold_rule, "threshold rule: valley (the paper) or otsu")
      ->capture_default_str()
      ->check(CLI::IsMember({"valley", "otsu"}));
  seg_cmd->add_option("--min-diameter", seg.options.min_diameter, "drop grains smaller than this (m)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  seg_cmd->add_flag("--correct-cupping", seg.options.correct_cupping, "remove a radial gray-level drift");
  seg_cmd->add_flag("--border-grains-in-stats", seg.options.border_grains_in_stats,
                    "count grains cut by the field of view in the statistics");
  seg_cmd->add_option("--out", seg.out, "GRAINS.h5 to write")->required();
  seg_cmd->add_option("--labels", seg.labels, "also write the label volume (.mhd/.mha/.tif)");
  seg_cmd->add_option("--json", seg.json, "write a JSON report");
  seg_cmd->add_option("--plots", seg.plots, "write PNG plots into this directory");
  seg_cmd->add_option("--threads", seg.options.threads, "worker threads (default: all cores)");
  seg_cmd->add_flag("--quiet", seg.quiet, "print nothing on success");

  regolith::PhantomCommandOptions ph;
  ph.spec.voxel_size = 6.0e-6;  // grains of ~0.12 mm, as sieved in the paper, at 20 voxels across
  std::size_t phantom_size = 160;
  auto* ph_cmd = app.add_subcommand("phantom", "write a synthetic CT volume of grains in a vessel, with true labels");
  ph_cmd->add_option("--out", ph.out, "gray volume to write (.mhd/.mha)")->required();
  ph_cmd->add_option("--truth", ph.truth, "true label volume to write (.mhd/.mha/.tif)");
  ph_cmd->add_option("--size", phantom_size, "voxels along each axis")
      ->capture_default_str()
      ->check(CLI::Range(16, 2048));
  ph_cmd->add_option("--voxel-size", ph.spec.voxel_size, "m")->capture_default_str()->check(CLI::PositiveNumber);
  ph_cmd->add_option("--diameter", ph.spec.mean_diameter_vox, "mean grain diameter, voxels")->capture_default_str();
  ph_cmd->add_option("--grains", ph.spec.max_grains, "number of grains (0: fill the vessel)")->capture_default_str();
  ph_cmd->add_option("--cupping", ph.spec.cupping, "radial gray drift (fraction)")->capture_default_str();
  ph_cmd->add_option("--rings", ph.spec.ring_amplitude, "ring artefact amplitude (gray levels)")->capture_default_str();
  ph_cmd->add_option("--noise", ph.spec.noise_sd, "noise sd (gray levels)")->capture_default_str();
  ph_cmd->add_option("--seed", ph.spec.seed, "random seed")->capture_default_str();
  ph_cmd->add_option("--threads", common.threads, "worker threads (default: all cores)");
  ph_cmd->add_flag("--quiet", ph.quiet, "print nothing on success");

  regolith::ClumpCommandOptions cl;
  auto* cl_cmd =
      app.add_subcommand("clump", "fit every grain of a GRAINS.h5 with a rigid clump of K spheres; write LIBRARY.h5");
  cl_cmd->add_option("GRAINS", cl.grains, "GRAINS.h5 from regolith segment")->required()->check(CLI::ExistingFile);
  cl_cmd->add_option("--spheres", cl.settings.fit.spheres, "spheres per grain K")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cl_cmd
      ->add_option("--method", cl.settings.method, "attraction (virtual attraction) or inscribed (greedy EDT spheres)")
      ->capture_default_str()
      ->check(CLI::IsMember({"attraction", "inscribed"}));
  cl_cmd->add_option("--out", cl.out, "LIBRARY.h5 to write")->required();
  cl_cmd->add_option("--csv", cl.csv, "write CLUMPS.csv (label,x,y,z,r in voxels of the label volume)");
  cl_cmd->add_option("--json", cl.json, "write a JSON report");
  cl_cmd->add_option("--plots", cl.plots, "write the Es histogram and mean Es against K into this directory");
  cl_cmd->add_option("--density", cl.settings.density, "grain density, kg/m^3")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cl_cmd->add_flag("--border-grains", cl.settings.include_border_grains, "also fit grains cut by the field of view");
  cl_cmd->add_option("--threads", cl.threads, "worker threads (default: all cores)");
  cl_cmd->add_flag("--quiet", cl.quiet, "print nothing on success");

  regolith::CollapseOptions col;
  auto* col_cmd =
      app.add_subcommand("collapse", "the paper's collapse test: settle a column, remove the gate, measure the slope");
  col_cmd->add_option("SCENARIO", col.scenario, "scenario file (.toml); keys in docs/collapse.md")
      ->check(CLI::ExistingFile);
  col_cmd->add_option("--preset", col.preset, "start from a built-in preset: paper (default without SCENARIO), lunar");
  col_cmd->add_option("--set", col.overrides, "override a key: --set contact.friction_deg=20 (repeatable)");
  col_cmd->add_option("--out", col.out, "output directory")->capture_default_str();
  col_cmd->add_option("--json", col.json, "also write RESULT.json here");
  col_cmd
      ->add_option("--checkpoint-every", col.checkpoint_every, "write OUT/checkpoint.bin every T s of simulated time")
      ->check(CLI::NonNegativeNumber);
  col_cmd->add_option("--resume", col.resume, "continue the killed run in this directory")
      ->check(CLI::ExistingDirectory);
  col_cmd->add_flag("--no-plot", col.no_plot, "skip heap.png (no python3 needed)");
  col_cmd->add_flag("--timing", col.timing,
                    "with each progress line, the wall time since the last by part of the step "
                    "(integrate, rebuild, pairs, finish)");
  col_cmd->add_option("--threads", common.threads, "worker threads (default: all cores)");
  col_cmd->add_flag("--quiet", common.quiet, "no progress lines");

  regolith::SweepOptions sw;
  auto* sw_cmd = app.add_subcommand("sweep", "the collapse test over a grid of key values, resumable");
  sw_cmd->add_option("SCENARIO", sw.scenario, "scenario file (.toml)")->check(CLI::ExistingFile);
  sw_cmd->add_option("--preset", sw.preset, "built-in preset (default without SCENARIO: paper)");
  sw_cmd->add_option("--set", sw.overrides, "override a key for every point (repeatable)");
  sw_cmd->add_option("--vary", sw.vary, "key=v1,v2,... (repeatable: the grid is the product)")->required();
  sw_cmd->add_option("--out", sw.out, "output directory")->capture_default_str();
  sw_cmd->add_option("--jobs", sw.jobs, "runs at a time (default: one per core)")->check(CLI::NonNegativeNumber);
  sw_cmd->add_option("--checkpoint-every", sw.checkpoint_every, "checkpoint each run every T s simulated")
      ->check(CLI::NonNegativeNumber);
  sw_cmd->add_flag("--no-plot", sw.no_plot, "skip the plots");
  sw_cmd->add_option("--threads", common.threads, "worker threads in all (default: all cores)");
  sw_cmd->add_flag("--quiet", common.quiet, "print nothing but errors");

  regolith::DiagnoseOptions dg;
  auto* dg_cmd = app.add_subcommand("diagnose", "what the model gets wrong against measured slope angles, and why");
  dg_cmd->add_option("MEASURED", dg.measured, "CSV: case, condition keys, slope_angle_deg[, sigma_slope_angle_deg]")
      ->required()
      ->check(CLI::ExistingFile);
  dg_cmd->add_option("SCENARIO", dg.scenario, "baseline scenario file (.toml)")->check(CLI::ExistingFile);
  dg_cmd->add_option("--preset", dg.preset, "baseline preset (default without SCENARIO: paper)");
  dg_cmd->add_option("--set", dg.overrides, "override a baseline key (repeatable)");
  dg_cmd->add_option("--candidates", dg.candidates, "extensions to test: rolling, cohesion, shape, friction")
      ->delimiter(',')
      ->capture_default_str();
  dg_cmd->add_option("--grid", dg.grids, "key=v1,v2,...: the values a candidate is run at (repeatable)");
  dg_cmd->add_option("--budget", dg.budget, "refuse to start more than this many distinct runs (0: no limit)");
  dg_cmd->add_option("--repeats", dg.repeats, "seeds per case and value (the scatter is measured from them)")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  dg_cmd->add_option("--jobs", dg.jobs, "runs at a time (default: one per core)");
  dg_cmd->add_option("--out", dg.out, "output directory (runs are cached in OUT/runs)")->capture_default_str();
  dg_cmd->add_option("--json", dg.json, "also write REPORT.json here");
  dg_cmd->add_flag("--no-plot", dg.no_plot, "skip diagnosis.png");
  dg_cmd->add_option("--threads", common.threads, "worker threads in all (default: all cores)");
  dg_cmd->add_flag("--quiet", common.quiet, "print nothing but errors");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*demo_cmd) return regolith::demo_command(demo, common);
    if (*run_cmd) return regolith::run_command(scenario, overrides, common);
    if (*col_cmd) return regolith::collapse_command(col, common);
    if (*sw_cmd) return regolith::sweep_command(sw, common);
    if (*dg_cmd) return regolith::diagnose_command(dg, common);
    if (*ph_cmd) {
      const regolith::ThreadLimit limit(common.threads);
      ph.spec.dims = {phantom_size, phantom_size, phantom_size};
      return regolith::phantom_command(ph);
    }
    if (*cl_cmd) return regolith::clump_command(cl);
    if (*seg_cmd) {
      seg.options.separation.erosion_neighbourhood =
          separation_nb == "26" ? regolith::prep::Neighbourhood::twenty_six : regolith::prep::Neighbourhood::six;
      return regolith::segment_command(seg);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regolith: error: %s\n", e.what());
    return 1;
  }
  return 2;
}

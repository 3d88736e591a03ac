// `regolith diagnose`: what the model gets wrong against measured data, and
// which extension explains it. Runs the baseline model for every measured case
// (repeated over seeds to measure the run-to-run scatter), then each candidate
// extension on a grid of its parameter; fits each candidate's parameter to the
// data, scores it on held-out cases, and names the cause only when the gain is
// significant. Runs are cached by their resolved parameters under DIR/runs, so
// a repeated or extended diagnosis reuses them. See docs/diagnosis.md.
#include "apps/collapse_job.hpp"
#include "apps/commands.hpp"
#include "apps/plots.hpp"
#include "engine/atomic_file.hpp"
#include "engine/diagnosis_fit.hpp"
#include "engine/parallel.hpp"
#include "engine/scenario_keys.hpp"
#include "engine/simulation.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace regolith {
namespace {

struct Candidate {
  std::string name;  // what --candidates names
  std::string key;   // the scenario key it varies
  std::vector<double> grid;
  bool log_scale, discrete;
  std::string what;
};

// The candidate extensions, one table; a new one is a row here.
std::vector<Candidate> candidate_table() {
  return {
      {"rolling",
       "contact.rolling_friction",
       {0.0, 0.05, 0.1, 0.2, 0.4},
       false,
       false,
       "rolling resistance between grains (elastic-plastic spring, Ai et al. 2011)"},
      {"cohesion",
       "contact.cohesion",
       {0.0, 1e-5, 3e-5, 1e-4, 3e-4},
       true,
       false,
       "cohesion (DMT pull-off 2 pi w R*, work of adhesion w in J/m^2; a neck beyond contact where the "
       "baseline sets contact.cohesion_range)"},
      {"shape", "elements", {1, 2, 5, 10}, false, true, "grain shape: K-sphere clumps of the grain library"},
      {"friction",
       "contact.friction_deg",
       {10.0, 20.0, 27.0, 35.0, 45.0},
       false,
       false,
       "recalibrated interparticle friction angle (deg)"},
  };
}

struct MeasuredCase {
  std::string name;
  std::vector<std::pair<std::string, std::string>> conditions;  // scenario keys
  double angle = 0.0, sigma = 0.0;
  double void_ratio = std::numeric_limits<double>::quiet_NaN();  // optional second observable
  double void_sigma = 0.0;
  bool has_void_ratio() const { return std::isfinite(void_ratio); }
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::vector<MeasuredCase> read_measured(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty (a header line is needed)");
  const auto header = split_csv_line(line);
  auto column = [&](const std::string& name) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return static_cast<int>(k);
    return -1;
  };
  const int name_col = column("case"), angle_col = column("slope_angle_deg");
  if (name_col < 0) throw std::runtime_error(file.string() + ": no 'case' column");
  if (angle_col < 0) throw std::runtime_error(file.string() + ": no 'slope_angle_deg' column (required)");
  const std::set<std::string> observables{
      "case", "slope_angle_deg", "sigma_slope_angle_deg", "initial_void_ratio", "sigma_initial_void_ratio", "material",
      "note"};
  std::vector<MeasuredCase> cases;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split_csv_line(line);
    const std::string where = file.string() + ":" + std::to_string(row) + ": ";
    if (cells.size() != header.size())
      throw std::runtime_error(where + std::to_string(cells.size()) + " fields, the header has " +
                               std::to_string(header.size()));
    MeasuredCase c;
    c.name = cells[name_col];
    auto number = [&](int col) {
      try {
        std::size_t used = 0;
        const double v = std::stod(cells[col], &used);
        if (used != cells[col].size() || !std::isfinite(v)) throw std::invalid_argument("");
        return v;
      } catch (...) {
        throw std::runtime_error(where + header[col] + ": '" + cells[col] + "' is not a number");
      }
    };
    c.angle = number(angle_col);
    if (int k = column("sigma_slope_angle_deg"); k >= 0 && !cells[k].empty()) c.sigma = number(k);
    if (int k = column("initial_void_ratio"); k >= 0 && !cells[k].empty()) c.void_ratio = number(k);
    if (int k = column("sigma_initial_void_ratio"); k >= 0 && !cells[k].empty()) c.void_sigma = number(k);
    for (std::size_t k = 0; k < header.size(); ++k)
      if (!observables.count(header[k]) && !cells[k].empty()) c.conditions.emplace_back(header[k], cells[k]);
    cases.push_back(std::move(c));
  }
  if (cases.empty()) throw std::runtime_error(file.string() + ": no cases");
  return cases;
}

std::string hash_name(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Runs (or reuses) every job, several at once; results in job order.
std::vector<nlohmann::json> run_all(std::vector<CollapseJob>& jobs, int cores, int concurrent, bool quiet,
                                    std::size_t& reused) {
  std::vector<nlohmann::json> results(jobs.size());
  std::vector<std::string> errors(jobs.size());
  std::atomic<std::size_t> next{0}, cached{0};
  std::mutex print;
  const int threads_each = std::max(1, cores / concurrent);
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < jobs.size();) {
      CollapseJob& job = jobs[k];
      job.threads = threads_each;
      try {
        if (auto done = finished_result(job)) {
          results[k] = std::move(*done);
          ++cached;
        } else {
          results[k] = run_collapse_job(job);
          if (!quiet) {
            const std::lock_guard lock(print);
            std::printf("    run %s: %.1f deg (%.0f s)\n", job.label.c_str(),
                        results[k]["slope_angle_fit_deg"].get<double>(), results[k]["wall_s"].get<double>());
          }
        }
      } catch (const std::exception& e) {
        errors[k] = job.label + ": " + e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < concurrent; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (!e.empty()) throw std::runtime_error("diagnose: run failed: " + e);
  reused += cached;
  return results;
}

}  // namespace

int diagnose_command(const DiagnoseOptions& o, const CommonOptions& common) {
  const std::vector<MeasuredCase> cases = read_measured(o.measured);
  std::vector<Candidate> candidates;
  const auto table = candidate_table();
  for (const auto& name : o.candidates) {
    auto it = std::find_if(table.begin(), table.end(), [&](const Candidate& c) { return c.name == name; });
    if (it == table.end()) {
      std::string names;
      for (const auto& c : table) names += (names.empty() ? "" : ", ") + c.name;
      throw ScenarioError("--candidates: unknown candidate '" + name + "' (one of: " + names + ")");
    }
    candidates.push_back(*it);
  }
  for (const auto& g : o.grids) {  // --grid key=v1,v2,...
    const auto eq = g.find('=');
    auto it = std::find_if(candidates.begin(), candidates.end(),
                           [&](const Candidate& c) { return eq != std::string::npos && c.key == g.substr(0, eq); });
    if (it == candidates.end()) throw ScenarioError("--grid: '" + g + "' names no chosen candidate's key");
    it->grid.clear();
    std::istringstream s(g.substr(eq + 1));
    for (std::string v; std::getline(s, v, ',');) {
      try {
        it->grid.push_back(std::stod(v));
      } catch (const std::exception&) {
        throw ScenarioError("--grid " + it->key + ": '" + v + "' is not a number");
      }
    }
    if (it->grid.empty()) throw ScenarioError("--grid " + it->key + ": no values");
    std::sort(it->grid.begin(), it->grid.end());
  }
  const int repeats = std::max(1, o.repeats);
  // The baseline always runs at least two seeds per case: the model's own
  // scatter enters every comparison, whatever the measured data state.
  const int baseline_repeats = std::max(2, repeats);

  // Every run the diagnosis needs: case x value x repeat, baseline first.
  const CollapseScenario base = resolve_collapse_scenario(o.scenario, o.preset, o.overrides);
  auto job_for = [&](const MeasuredCase& c, const std::string& key, const std::string& value, int repeat) {
    std::vector<std::string> ov = o.overrides;
    for (const auto& [k, v] : c.conditions) ov.push_back(k + "=" + v);
    if (!key.empty()) ov.push_back(key + "=" + value);
    ov.push_back("seed=" + std::to_string(base.seed + static_cast<std::uint64_t>(repeat)));
    CollapseJob job;
    job.scenario = resolve_collapse_scenario(o.scenario, o.preset, ov);
    std::string text = "results_revision=" + std::to_string(kResultsRevision) + "\n";
    for (const auto& [k, v] : collapse_keys(job.scenario)) text += k + "=" + v + "\n";
    job.out = o.out / "runs" / hash_name(text);
    job.label = c.name + (key.empty() ? "" : " " + key + "=" + value) + " seed+" + std::to_string(repeat);
    job.quiet = true;
    job.plot = false;
    return job;
  };
  std::vector<CollapseJob> jobs;
  std::set<std::string> unique_dirs;
  auto add = [&](CollapseJob j) {
    unique_dirs.insert(j.out.string());
    jobs.push_back(std::move(j));
  };
  for (const auto& c : cases)
    for (int r = 0; r < baseline_repeats; ++r) add(job_for(c, "", "", r));
  for (const auto& cand : candidates)
    for (double v : cand.grid)
      for (const auto& c : cases)
        for (int r = 0; r < repeats; ++r)
          add(job_for(c, cand.key, cand.discrete ? std::to_string(static_cast<long long>(v)) : format_number(v), r));
  if (o.budget > 0 && unique_dirs.size() > static_cast<std::size_t>(o.budget))
    throw ScenarioError("--budget: the diagnosis needs " + std::to_string(unique_dirs.size()) + " runs (" +
                        std::to_string(cases.size()) + " cases x " + std::to_string(repeats) +
                        " repeats x the candidates' grids); raise --budget, or use fewer --candidates, --repeats or "
                        "--grid values");

  const int cores = Executor(common.threads).threads();
  const int concurrent = std::max(1, o.jobs > 0 ? o.jobs : cores);
  if (!common.quiet)
    std::printf("regolith diagnose: %zu cases, %zu candidates, %zu distinct runs (%d repeats), %d at a time\n",
                cases.size(), candidates.size(), unique_dirs.size(), repeats, concurrent);
  std::size_t reused = 0;
  const std::vector<nlohmann::json> results =
      run_all(jobs, cores, std::min<int>(concurrent, int(jobs.size())), common.quiet, reused);
  auto angle_of = [&](std::size_t job) { return results[job]["slope_angle_fit_deg"].get<double>(); };

  auto void_of = [&](std::size_t job) { return results[job]["initial_void_ratio"].get<double>(); };
  // Mean over `count` repeats starting at job `first`.
  auto mean_of = [&](std::size_t first, auto value, int count) {
    double sum = 0.0;
    for (int r = 0; r < count; ++r) sum += value(first + static_cast<std::size_t>(r));
    return sum / count;
  };

  // Pooled seed-to-seed standard deviation of an observable over `groups`
  // consecutive groups of `count` repeats from job `first` (0 with one repeat).
  auto pooled_scatter = [&](std::size_t first, std::size_t groups, int count, auto value) {
    double ss = 0.0;
    for (std::size_t g = 0; g < groups; ++g) {
      const std::size_t start = first + g * static_cast<std::size_t>(count);
      const double mean = mean_of(start, value, count);
      for (int r = 0; r < count; ++r) ss += std::pow(value(start + static_cast<std::size_t>(r)) - mean, 2);
    }
    const std::size_t dof = groups * static_cast<std::size_t>(count - 1);
    return dof ? std::sqrt(ss / static_cast<double>(dof)) : 0.0;
  };

  // Baseline: mean per case over repeats, and the pooled seed-to-seed scatter of
  // each observable.
  const std::size_t n = cases.size();
  std::vector<double> base_mean(n), base_residual(n), base_void(n);
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t first = c * static_cast<std::size_t>(baseline_repeats);
    base_mean[c] = mean_of(first, angle_of, baseline_repeats);
    base_void[c] = mean_of(first, void_of, baseline_repeats);
    base_residual[c] = cases[c].angle - base_mean[c];
  }
  const double scatter = pooled_scatter(0, n, baseline_repeats, angle_of);
  const double scatter_void = pooled_scatter(0, n, baseline_repeats, void_of);
  std::vector<double> sigma(n), sigma_void(n);
  double chi2_base = 0.0;
  std::size_t observations = 0;
  for (std::size_t c = 0; c < n; ++c) {
    sigma[c] = std::max(1e-3, std::sqrt(cases[c].sigma * cases[c].sigma + scatter * scatter / repeats));
    chi2_base += std::pow(base_residual[c] / sigma[c], 2);
    ++observations;
    if (cases[c].has_void_ratio()) {
      sigma_void[c] =
          std::max(1e-4, std::sqrt(std::pow(cases[c].void_sigma, 2) + scatter_void * scatter_void / repeats));
      chi2_base += std::pow((cases[c].void_ratio - base_void[c]) / sigma_void[c], 2);
      ++observations;
    }
  }
  const bool significant = chi2_base > chi2_quantile_95(observations);
  double bias = 0.0;
  for (double r : base_residual) bias += r / static_cast<double>(n);
  const double base_rmse = rmse(base_residual);

  nlohmann::json report{{"measured", o.measured.string()},
                        {"cases", nlohmann::json::array()},
                        {"baseline_rmse_deg", base_rmse},
                        {"baseline_bias_deg", bias},
                        {"baseline_chi2", chi2_base},
                        {"chi2_95", chi2_quantile_95(observations)},
                        {"observations", observations},
                        {"run_scatter_void_ratio", scatter_void},
                        {"significant", significant},
                        {"run_scatter_deg", scatter},
                        {"repeats", repeats},
                        {"runs", unique_dirs.size()},
                        {"runs_reused", reused},
                        {"candidates", nlohmann::json::object()},
                        {"parameters", parameters_json(base)}};
  if (!common.quiet) {
    std::printf("\nbaseline (the scenario as given), slope angle by the line fit:\n");
    std::printf("  %-20s %9s %9s %9s %7s\n", "case", "measured", "simulated", "residual", "sigma");
  }
  for (std::size_t c = 0; c < n; ++c) {
    report["cases"].push_back(
        {{"case", cases[c].name},
         {"measured_deg", cases[c].angle},
         {"baseline_deg", base_mean[c]},
         {"residual_deg", base_residual[c]},
         {"sigma_deg", sigma[c]},
         {"baseline_void_ratio", base_void[c]},
         {"measured_void_ratio", cases[c].has_void_ratio() ? nlohmann::json(cases[c].void_ratio) : nlohmann::json()}});
    if (!common.quiet)
      std::printf("  %-20s %9.2f %9.2f %+9.2f %7.2f\n", cases[c].name.c_str(), cases[c].angle, base_mean[c],
                  base_residual[c], sigma[c]);
  }
  if (!common.quiet)
    std::printf("  bias %+.2f deg, RMSE %.2f deg; chi2 %.1f against %.1f at 95%%: misfit %s (seed scatter %.2f deg)\n",
                bias, base_rmse, chi2_base, chi2_quantile_95(observations),
                significant ? "SIGNIFICANT" : "not significant", scatter);

  // Each candidate: responses on its grid, fitted, held out.
  std::string cause = "none";
  double best_gain = 1.0;
  nlohmann::json chosen;
  std::size_t job = n * static_cast<std::size_t>(baseline_repeats);
  if (!common.quiet) std::printf("\ncandidates (95%% interval from the chi2 profile; held-out = leave-one-out):\n");
  for (const auto& cand : candidates) {
    std::vector<CaseResponse> responses(n);
    for (std::size_t c = 0; c < n; ++c) {
      responses[c].obs.push_back({cases[c].angle, sigma[c], {}});
      if (cases[c].has_void_ratio()) responses[c].obs.push_back({cases[c].void_ratio, sigma_void[c], {}});
    }
    // An extension can make runs scatter far more at some of its values than
    // the baseline's do (a cohesive heap at low gravity either stands as a block
    // or fails). With repeats, each grid value's own scatter (pooled over the
    // cases, never taken below the baseline's) is the simulated mean's error there.
    if (repeats > 1)
      for (std::size_t c = 0; c < n; ++c) responses[c].obs[0].sigma = std::max(1e-3, cases[c].sigma);
    std::vector<double> grid_scatter;
    for (std::size_t g = 0; g < cand.grid.size(); ++g) {
      const double at = repeats > 1 ? pooled_scatter(job, n, repeats, angle_of) : 0.0;
      grid_scatter.push_back(std::max(at, scatter));
      for (std::size_t c = 0; c < n; ++c) {
        Observation& angle = responses[c].obs[0];
        angle.simulated.push_back(mean_of(job, angle_of, repeats));
        if (repeats > 1) angle.simulated_variance.push_back(grid_scatter.back() * grid_scatter.back() / repeats);
        if (cases[c].has_void_ratio()) responses[c].obs[1].simulated.push_back(mean_of(job, void_of, repeats));
        job += static_cast<std::size_t>(repeats);
      }
    }
    const ParameterFit fit = fit_parameter(cand.grid, responses, cand.log_scale, cand.discrete);
    // Does the candidate's effect follow the residual pattern across cases?
    std::vector<double> effect(n);
    double dot = 0, ne = 0, nr = 0;
    for (std::size_t c = 0; c < n; ++c) {
      effect[c] = fit.predicted[c] - base_mean[c];
      dot += effect[c] * base_residual[c];
      ne += effect[c] * effect[c];
      nr += base_residual[c] * base_residual[c];
    }
    const double alignment = ne > 0 && nr > 0 ? dot / std::sqrt(ne * nr) : 0.0;
    const double held_gain = fit.rmse_held_out > 0 ? base_rmse / fit.rmse_held_out : 0.0;
    double chi2_held_out = 0.0;  // of the slope angles, each case predicted without it
    for (std::size_t c = 0; c < n; ++c)
      chi2_held_out += std::pow((cases[c].angle - fit.held_out_predicted[c]) / sigma[c], 2);
    const bool better = significant && chi2_base - fit.chi2 > 3.841 && fit.rmse_held_out < base_rmse;
    nlohmann::json cj{{"key", cand.key},
                      {"what", cand.what},
                      {"grid", cand.grid},
                      {"simulated_deg", nlohmann::json::array()},
                      {"fitted", fit.value},
                      {"interval", {fit.low, fit.high}},
                      {"interval_open_low", fit.low <= cand.grid.front()},
                      {"interval_open_high", fit.high >= cand.grid.back()},
                      {"chi2", fit.chi2},
                      {"chi2_held_out", chi2_held_out},
                      {"run_scatter_deg", grid_scatter},
                      {"rmse_in_sample_deg", fit.rmse_in_sample},
                      {"rmse_held_out_deg", fit.rmse_held_out},
                      {"held_out_gain", held_gain},
                      {"pattern_alignment", alignment},
                      {"predicted_deg", fit.predicted},
                      {"significant_gain", better}};
    for (const auto& r : responses) cj["simulated_deg"].push_back(r.obs[0].simulated);
    report["candidates"][cand.name] = cj;
    if (!common.quiet)
      std::printf("  %-9s %s = %.4g [%.4g, %.4g]; RMSE in-sample %.2f, held-out %.2f deg; pattern %+.2f; %s\n",
                  cand.name.c_str(), cand.key.c_str(), fit.value, fit.low, fit.high, fit.rmse_in_sample,
                  fit.rmse_held_out, alignment, better ? "significant gain" : "no significant gain");
    if (better && held_gain > best_gain) {
      best_gain = held_gain;
      cause = cand.name;
      chosen = cj;
    }
  }

  report["cause"] = cause == "none" ? "none" : chosen["key"].get<std::string>();
  report["cause_candidate"] = cause;
  // Other candidates that also give a significant gain and fit the data as well
  // as the cause, both in sample and held out (chi2 within 3.84, the 95 % point
  // for one parameter): the data cannot tell them from the cause, and the report
  // says so rather than let the held-out ranking alone decide.
  report["indistinguishable_from_cause"] = nlohmann::json::array();
  auto worse_by = [&](const nlohmann::json& cj, const char* key) {
    return cj[key].get<double>() - chosen[key].get<double>();
  };
  if (cause != "none")
    for (const auto& [name, cj] : report["candidates"].items())
      if (name != cause && cj["significant_gain"].get<bool>() && worse_by(cj, "chi2") < 3.841 &&
          worse_by(cj, "chi2_held_out") < 3.841)
        report["indistinguishable_from_cause"].push_back({{"candidate", name},
                                                          {"key", cj["key"]},
                                                          {"fitted", cj["fitted"]},
                                                          {"interval", cj["interval"]},
                                                          {"delta_chi2", worse_by(cj, "chi2")},
                                                          {"delta_chi2_held_out", worse_by(cj, "chi2_held_out")},
                                                          {"rmse_held_out_deg", cj["rmse_held_out_deg"]}});
  if (cause != "none") {
    report["fitted"] = {{chosen["key"].get<std::string>(), chosen["fitted"]}};
    report["fitted_interval"] = {{chosen["key"].get<std::string>(), chosen["interval"]}};
    // The gain is the fit's (RMSE before over after, at the fitted value); the
    // held-out figures, which chose the cause, are reported beside it.
    report["extended_rmse_deg"] = chosen["rmse_in_sample_deg"];
    report["held_out_rmse_deg"] = chosen["rmse_held_out_deg"];
    report["gain"] = base_rmse / std::max(chosen["rmse_in_sample_deg"].get<double>(), 1e-9);
    report["held_out_gain"] = chosen["held_out_gain"];
    for (std::size_t c = 0; c < n; ++c) report["cases"][c]["extended_deg"] = chosen["predicted_deg"][c];
  } else {
    report["fitted"] = nlohmann::json::object();
    report["fitted_interval"] = nlohmann::json::object();
    report["extended_rmse_deg"] = base_rmse;
    report["held_out_rmse_deg"] = base_rmse;
    report["gain"] = 1.0;
    report["held_out_gain"] = 1.0;
  }
  write_file_atomically(o.out / "REPORT.json", [&](std::ostream& out) { out << report.dump(2) << "\n"; });
  if (!o.json.empty()) write_file_atomically(o.json, [&](std::ostream& out) { out << report.dump(2) << "\n"; });
  if (!o.no_plot) run_plot_script("plot_diagnosis.py", o.out);
  if (!common.quiet) {
    if (cause == "none")
      std::printf("\ncause: none: no candidate explains the misfit better than the noise%s\n",
                  significant ? "" : " (and the baseline misfit itself is not significant)");
    else
      std::printf(
          "\ncause: %s (%s) = %.4g, 95%% interval [%.4g, %.4g]; RMSE %.2f -> %.2f deg (gain %.2f), "
          "%.2f deg held out (gain %.2f)\n",
          cause.c_str(), chosen["key"].get<std::string>().c_str(), chosen["fitted"].get<double>(),
          chosen["interval"][0].get<double>(), chosen["interval"][1].get<double>(), base_rmse,
          chosen["rmse_in_sample_deg"].get<double>(), report["gain"].get<double>(),
          chosen["rmse_held_out_deg"].get<double>(), chosen["held_out_gain"].get<double>());
    for (const auto& alt : report["indistinguishable_from_cause"])
      std::printf(
          "  but %s (%s) = %.4g [%.4g, %.4g] fits as well (chi2 %+.2f in sample, %+.2f held out): these data "
          "cannot tell it from the cause\n",
          alt["candidate"].get<std::string>().c_str(), alt["key"].get<std::string>().c_str(),
          alt["fitted"].get<double>(), alt["interval"][0].get<double>(), alt["interval"][1].get<double>(),
          alt["delta_chi2"].get<double>(), alt["delta_chi2_held_out"].get<double>());
    std::printf("wrote %s/REPORT.json%s (%zu runs, %zu reused from the cache)\n", o.out.string().c_str(),
                o.no_plot ? "" : " and diagnosis.png", unique_dirs.size(), reused);
  }
  return 0;
}

}  // namespace regolith

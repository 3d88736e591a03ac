#include "engine/collapse_scenario.hpp"

#include "engine/scenario_keys.hpp"

#include <cmath>
#include <map>
#include <numbers>

namespace regolith {
namespace {

// Table 3 of the paper in SI, the specimen of its 600-grain runs, and the
// built-in library's ten-sphere clumps.
constexpr const char* kPaperPreset = R"(grains = 600
elements = 10
size_scale = 1.0
seed = 1
gravity = 9.81
density = 2700.0
time_step = 1.0e-6
max_time = 1.0
[contact]
kn = 10.0
kt = 2.5
cn = 1.0e-5
ct = 0.5e-5
friction_deg = 27.0
[floor]
kind = "column"
[rest]
kinetic_energy = 1.0e-6
min_time = 0.2
)";

const std::map<std::string, std::string>& presets() {
  static const std::map<std::string, std::string> p = [] {
    std::map<std::string, std::string> m{{"paper", kPaperPreset}};
    // The paper's set-up at the Moon's gravity.
    std::string lunar = kPaperPreset;
    lunar.replace(lunar.find("gravity = 9.81"), 14, "gravity = 1.62");
    m["lunar"] = lunar;
    return m;
  }();
  return p;
}

const std::map<std::string, std::set<std::string>>& allowed_keys() {
  static const std::map<std::string, std::set<std::string>> keys{
      {"",
       {"grains", "elements", "library", "size_scale", "seed", "gravity", "density", "time_step", "max_time", "contact",
        "specimen", "floor", "settle", "rest", "output", "neighbor"}},
      {"contact",
       {"model", "kn", "kt", "cn", "ct", "friction_deg", "restitution", "rolling_friction", "cohesion",
        "cohesion_range", "stiffness_scale"}},
      {"specimen", {"width", "height", "depth", "solid_fraction"}},
      {"floor", {"kind", "length"}},
      {"settle", {"kinetic_energy", "max_time"}},
      {"rest", {"kinetic_energy", "min_time"}},
      {"output", {"snapshot_every", "profile_bin"}},
      {"neighbor", {"skin"}},
  };
  return keys;
}

constexpr std::pair<const char*, FloorKind> kFloorKinds[] = {
    {"column", FloorKind::column}, {"smooth", FloorKind::smooth}, {"full", FloorKind::full}};

}  // namespace

const char* floor_kind_name(FloorKind kind) {
  for (const auto& [name, k] : kFloorKinds)
    if (k == kind) return name;
  return "?";
}

const std::string* collapse_preset(const std::string& name) {
  const auto it = presets().find(name);
  return it == presets().end() ? nullptr : &it->second;
}

std::vector<std::string> collapse_preset_names() {
  std::vector<std::string> out;
  for (const auto& [name, text] : presets()) out.push_back(name);
  return out;
}

CollapseScenario load_collapse_scenario(const std::filesystem::path& file, const std::string& preset,
                                        const std::vector<std::string>& overrides) {
  toml::table root;
  if (!preset.empty()) {
    const std::string* text = collapse_preset(preset);
    if (!text) {
      std::string names;
      for (const auto& n : collapse_preset_names()) names += (names.empty() ? "" : ", ") + n;
      throw ScenarioError("--preset: unknown preset '" + preset + "' (one of: " + names + ")");
    }
    root = toml::parse(*text);
  }
  const KeyContext file_ctx{file.empty() ? std::string("--preset ") + preset : file.string()};
  if (!file.empty()) {
    // The file's keys replace the preset's one by one.
    const toml::table from_file = parse_scenario_file(file);
    for (const auto& [key, value] : flatten_keys(from_file)) apply_override(file_ctx, root, key + "=" + value);
  }
  const KeyContext set_ctx{"--set"};
  for (const auto& o : overrides) apply_override(set_ctx, root, o);
  // Errors name the file unless no file was given.
  const KeyContext& ctx = file.empty() ? set_ctx : file_ctx;

  check_tables(ctx, root, allowed_keys());

  CollapseScenario s;
  s.preset = preset;
  auto node = [&](const char* key) { return root.at_path(key).node(); };
  auto positive = [&](const char* key, double& out) {
    if (auto* n = node(key)) out = key_positive(ctx, *n, key);
  };
  auto non_negative = [&](const char* key, double& out) {
    if (auto* n = node(key)) out = key_non_negative(ctx, *n, key);
  };
  if (auto* n = node("grains")) s.grains = static_cast<std::uint64_t>(key_integer(ctx, *n, "grains", 2));
  if (auto* n = node("elements")) {
    const long long k = key_integer(ctx, *n, "elements", 1);
    if (k > 64) ctx.fail("elements", "at most 64 spheres per grain (got " + std::to_string(k) + ")");
    s.elements = static_cast<int>(k);
  }
  if (auto* n = node("library")) {
    const std::string text = key_text(ctx, *n, "library");
    if (!text.empty() && text != "builtin") {
      s.library = text;
      if (!file.empty() && s.library.is_relative()) s.library = file.parent_path() / s.library;
    }
  }
  positive("size_scale", s.size_scale);
  if (auto* n = node("seed")) s.seed = static_cast<std::uint64_t>(key_integer(ctx, *n, "seed", 0));
  non_negative("gravity", s.gravity);
  positive("density", s.density);
  non_negative("time_step", s.params.time_step);  // 0: automatic (collapse_specimen.cpp)
  positive("max_time", s.max_time);

  ContactParams& c = s.params.contact;
  if (auto* n = node("contact.model")) {
    s.params.contact_model = key_text(ctx, *n, "contact.model");
    if (s.params.contact_model != "auto" && !find_contact_model(s.params.contact_model))
      ctx.fail("contact.model", "unknown model '" + s.params.contact_model + "'");
  }
  positive("contact.kn", c.kn);
  non_negative("contact.kt", c.kt);
  non_negative("contact.cn", c.cn);
  non_negative("contact.ct", c.ct);
  non_negative("contact.rolling_friction", c.rolling_friction);
  non_negative("contact.cohesion", c.cohesion);
  non_negative("contact.cohesion_range", c.cohesion_range);
  if (c.cohesion_range > 1.0) ctx.fail("contact.cohesion_range", "must be at most 1 (a fraction of R*)");
  if (auto* n = node("contact.friction_deg")) {
    const double deg = key_number(ctx, *n, "contact.friction_deg");
    if (deg < 0.0 || deg >= 90.0) ctx.fail("contact.friction_deg", "must be in [0, 90) degrees");
    s.friction_deg = deg;
  }
  c.friction = std::tan(s.friction_deg * std::numbers::pi / 180.0);
  if (auto* n = node("contact.restitution")) {
    s.restitution = key_number(ctx, *n, "contact.restitution");
    if (!(s.restitution > 0.0 && s.restitution <= 1.0))
      ctx.fail("contact.restitution", "must be in (0, 1] (got " + format_number(s.restitution) + ")");
  }
  positive("contact.stiffness_scale", s.stiffness_scale);
  non_negative("neighbor.skin", s.params.skin);

  non_negative("specimen.width", s.width);
  non_negative("specimen.height", s.height);
  non_negative("specimen.depth", s.depth);
  if (auto* n = node("specimen.solid_fraction")) {
    s.solid_fraction = key_number(ctx, *n, "specimen.solid_fraction");
    if (!(s.solid_fraction > 0.1 && s.solid_fraction < 0.75))
      ctx.fail("specimen.solid_fraction", "must be in (0.1, 0.75)");
  }
  if (auto* n = node("floor.kind")) {
    const std::string kind = key_text(ctx, *n, "floor.kind");
    bool found = false;
    for (const auto& [name, k] : kFloorKinds)
      if (kind == name) {
        s.floor = k;
        found = true;
      }
    if (!found) ctx.fail("floor.kind", "unknown floor '" + kind + "' (one of: column, smooth, full)");
  }
  non_negative("floor.length", s.floor_length);
  positive("settle.kinetic_energy", s.settle_kinetic_energy);
  positive("settle.max_time", s.settle_max_time);
  positive("rest.kinetic_energy", s.rest_kinetic_energy);
  non_negative("rest.min_time", s.rest_min_time);
  non_negative("output.snapshot_every", s.snapshot_every);
  non_negative("output.profile_bin", s.profile_bin);
  if (s.rest_min_time > s.max_time)
    ctx.fail("rest.min_time", "must not exceed max_time (" + format_number(s.max_time) + " s)");
  return s;
}

std::vector<std::pair<std::string, std::string>> collapse_keys(const CollapseScenario& s) {
  const ContactParams& c = s.params.contact;
  auto q = [](const std::string& t) { return "\"" + t + "\""; };
  auto n = [](double v) { return format_number(v); };
  std::vector<std::pair<std::string, std::string>> keys{
      {"grains", std::to_string(s.grains)},
      {"elements", std::to_string(s.elements)},
      {"library", q(s.library.empty() ? "builtin" : s.library.string())},
      {"size_scale", n(s.size_scale)},
      {"seed", std::to_string(s.seed)},
      {"gravity", n(s.gravity)},
      {"density", n(s.density)},
      {"time_step", n(s.params.time_step)},
      {"max_time", n(s.max_time)},
      {"contact.model", q(s.params.contact_model)},
      {"contact.kn", n(c.kn)},
      {"contact.kt", n(c.kt)},
      {"contact.cn", n(c.cn)},
      {"contact.ct", n(c.ct)},
      {"contact.friction_deg", n(s.friction_deg)},
      {"contact.rolling_friction", n(c.rolling_friction)},
      {"contact.cohesion", n(c.cohesion)},
      {"contact.stiffness_scale", n(s.stiffness_scale)},
      {"neighbor.skin", n(s.params.skin)},
      {"specimen.width", n(s.width)},
      {"specimen.height", n(s.height)},
      {"specimen.depth", n(s.depth)},
      {"specimen.solid_fraction", n(s.solid_fraction)},
      {"floor.kind", q(floor_kind_name(s.floor))},
      {"floor.length", n(s.floor_length)},
      {"settle.kinetic_energy", n(s.settle_kinetic_energy)},
      {"settle.max_time", n(s.settle_max_time)},
      {"rest.kinetic_energy", n(s.rest_kinetic_energy)},
      {"rest.min_time", n(s.rest_min_time)},
      {"output.snapshot_every", n(s.snapshot_every)},
      {"output.profile_bin", n(s.profile_bin)},
  };
  if (s.restitution > 0.0) keys.emplace_back("contact.restitution", n(s.restitution));
  // Listed only where it acts, so that runs without cohesion have the same keys
  // (and the same run-cache hash) with or without it.
  if (c.cohesion > 0.0 && c.cohesion_range > 0.0) keys.emplace_back("contact.cohesion_range", n(c.cohesion_range));
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace regolith

#include "engine/run_scenario.hpp"

#include "engine/particle_csv.hpp"

#include "engine/scenario_keys.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace regolith {
namespace {

using Context = KeyContext;
const auto& number = key_number;
const auto& positive = key_positive;
const auto& vec3 = key_vec3;
const auto& text = key_text;
std::string num(double v) { return format_number(v); }

// Keys allowed in each table; "boundary" entries are checked per type below.
const std::map<std::string, std::set<std::string>>& allowed_keys() {
  static const std::map<std::string, std::set<std::string>> keys{
      {"",
       {"time_step", "duration", "gravity", "density", "contact", "particles", "boundary", "periodic", "output",
        "neighbor"}},
      {"contact", {"model", "kn", "kt", "cn", "ct", "friction_deg"}},
      {"particles", {"file"}},
      {"periodic", {"x", "y", "z"}},
      {"output", {"final_state"}},
      {"neighbor", {"skin"}},
  };
  return keys;
}

// The boundary types, by name: which keys each takes. Both build a Wall; a
// plate is a wall bounded to an axis-aligned rectangle [lo, hi].
struct BoundaryType {
  const char* name;
  bool bounded;
};
constexpr BoundaryType kBoundaryTypes[] = {{"plane", false}, {"plate", true}};

Wall parse_boundary(const Context& ctx, const toml::table& t, std::size_t index) {
  const std::string prefix = "boundary." + std::to_string(index) + ".";
  const toml::node* type_node = t.get("type");
  if (!type_node) ctx.fail(prefix + "type", "missing (one of: plane, plate)");
  const std::string type = text(ctx, *type_node, prefix + "type");
  const BoundaryType* kind = nullptr;
  for (const auto& b : kBoundaryTypes)
    if (type == b.name) kind = &b;
  if (!kind) ctx.fail(prefix + "type", "unknown boundary type '" + type + "' (one of: plane, plate)");
  std::set<std::string> allowed{"type", "name", "point", "normal", "remove_at"};
  if (kind->bounded) allowed.insert({"lo", "hi"});
  check_keys(ctx, t, prefix, allowed);
  Wall w;
  w.name = t.contains("name") ? text(ctx, *t.get("name"), prefix + "name") : type + std::to_string(index);
  for (const char* need : {"point", "normal"})
    if (!t.contains(need)) ctx.fail(prefix + need, "missing");
  w.point = vec3(ctx, *t.get("point"), prefix + "point");
  w.normal = vec3(ctx, *t.get("normal"), prefix + "normal");
  if (w.normal.norm() == 0.0) ctx.fail(prefix + "normal", "must not be zero");
  if (t.contains("remove_at")) w.remove_at = number(ctx, *t.get("remove_at"), prefix + "remove_at");
  if (kind->bounded) {
    for (const char* need : {"lo", "hi"})
      if (!t.contains(need)) ctx.fail(prefix + need, "missing (a plate spans the box [lo, hi])");
    w.lo = vec3(ctx, *t.get("lo"), prefix + "lo");
    w.hi = vec3(ctx, *t.get("hi"), prefix + "hi");
    if ((w.lo.array() > w.hi.array()).any()) ctx.fail(prefix + "lo", "must not exceed hi");
  }
  return w;
}

}  // namespace

RunScenario load_run_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const Context ctx{file.string()};
  toml::table root = parse_scenario_file(file);
  for (const auto& o : overrides) apply_override(Context{"--set"}, root, o);

  check_tables(ctx, root, allowed_keys());

  RunScenario s;
  s.file = file;
  const std::filesystem::path base = file.parent_path();
  auto need = [&](const char* key) -> const toml::node& {
    const toml::node* n = root.at_path(key).node();
    if (!n) ctx.fail(key, "missing (required)");
    return *n;
  };
  s.params.time_step = positive(ctx, need("time_step"), "time_step");
  s.duration = positive(ctx, need("duration"), "duration");
  if (auto* n = root.get("gravity")) s.params.gravity = vec3(ctx, *n, "gravity");
  if (auto* n = root.get("density")) s.density = positive(ctx, *n, "density");

  ContactParams& c = s.params.contact;
  const auto contact = root.at_path("contact");
  if (auto* n = contact["model"].node()) s.params.contact_model = text(ctx, *n, "contact.model");
  if (s.params.contact_model != "auto" && !find_contact_model(s.params.contact_model))
    ctx.fail("contact.model", "unknown model '" + s.params.contact_model + "'");
  if (auto* n = contact["kn"].node()) c.kn = positive(ctx, *n, "contact.kn");
  auto non_negative = [&](const char* key, double& out) {
    if (auto* n = root.at_path(key).node()) {
      out = number(ctx, *n, key);
      if (out < 0.0) ctx.fail(key, "must be >= 0 (got " + num(out) + ")");
    }
  };
  non_negative("contact.kt", c.kt);
  non_negative("contact.cn", c.cn);
  non_negative("contact.ct", c.ct);
  if (auto* n = contact["friction_deg"].node()) {
    const double deg = number(ctx, *n, "contact.friction_deg");
    if (deg < 0.0 || deg >= 90.0) ctx.fail("contact.friction_deg", "must be in [0, 90) degrees");
    c.friction = std::tan(deg * std::numbers::pi / 180.0);
  }
  non_negative("neighbor.skin", s.params.skin);

  s.particles = base / text(ctx, need("particles.file"), "particles.file");

  if (auto* n = root.get("boundary")) {
    const toml::array* list = n->as_array();
    if (!list) ctx.fail("boundary", "must be an array of tables ([[boundary]])");
    for (std::size_t k = 0; k < list->size(); ++k) {
      const toml::table* t = list->get(k)->as_table();
      if (!t) ctx.fail("boundary." + std::to_string(k), "must be a table");
      s.walls.push_back(parse_boundary(ctx, *t, k));
    }
  }
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const std::string key = std::string("periodic.") + axes[a];
    if (auto* n = root.at_path(key).node()) {
      const toml::array* span = n->as_array();
      if (!span || span->size() != 2) ctx.fail(key, "must be [min, max]");
      const double lo = number(ctx, *span->get(0), key);
      const double hi = number(ctx, *span->get(1), key);
      if (!(hi > lo)) ctx.fail(key, "need min < max");
      s.periodic.push_back({a, lo, hi});
    }
  }
  if (auto* n = root.at_path("output.final_state").node()) s.final_state = base / text(ctx, *n, "output.final_state");
  return s;
}

Simulation build_run_simulation(const RunScenario& scenario) {
  const std::vector<SphereRecord> spheres = read_sphere_csv(scenario.particles);
  Simulation sim(scenario.params);
  std::map<double, TemplateId> by_radius;  // one template per distinct radius
  for (const SphereRecord& s : spheres) {
    auto it = by_radius.find(s.radius);
    if (it == by_radius.end())
      it = by_radius.emplace(s.radius, sim.add_template(ClumpTemplate::sphere(s.radius, scenario.density))).first;
    sim.add_clump(it->second, ClumpInit{s.position, Quat::Identity(), s.velocity, s.angular_velocity, false});
  }
  for (const Wall& w : scenario.walls) sim.add_wall(w);
  for (const PeriodicSpan& p : scenario.periodic) sim.set_periodic(p.axis, p.lo, p.hi);
  return sim;
}

}  // namespace regolith

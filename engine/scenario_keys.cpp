#include "engine/scenario_keys.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace regolith {

void KeyContext::fail(const std::string& key, const std::string& what) const {
  throw ScenarioError(file + ": " + key + ": " + what);
}

std::string format_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void check_keys(const KeyContext& ctx, const toml::table& table, const std::string& prefix,
                const std::set<std::string>& allowed) {
  for (auto&& [k, v] : table) {
    const std::string key(k.str());
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      ctx.fail(prefix + key, "unknown key (allowed here: " + list + ")");
    }
  }
}

void check_tables(const KeyContext& ctx, const toml::table& root,
                  const std::map<std::string, std::set<std::string>>& allowed) {
  for (const auto& [table, keys] : allowed) {
    if (table.empty()) {
      check_keys(ctx, root, "", keys);
    } else if (const toml::node* n = root.get(table)) {
      if (!n->is_table()) ctx.fail(table, "must be a table");
      check_keys(ctx, *n->as_table(), table + ".", keys);
    }
  }
}

double key_number(const KeyContext& ctx, const toml::node& node, const std::string& key) {
  if (auto v = node.value<double>()) {
    if (!std::isfinite(*v)) ctx.fail(key, "must be a finite number");
    return *v;
  }
  ctx.fail(key, "must be a number");
}

double key_positive(const KeyContext& ctx, const toml::node& node, const std::string& key) {
  const double v = key_number(ctx, node, key);
  if (!(v > 0.0)) ctx.fail(key, "must be > 0 (got " + format_number(v) + ")");
  return v;
}

double key_non_negative(const KeyContext& ctx, const toml::node& node, const std::string& key) {
  const double v = key_number(ctx, node, key);
  if (v < 0.0) ctx.fail(key, "must be >= 0 (got " + format_number(v) + ")");
  return v;
}

long long key_integer(const KeyContext& ctx, const toml::node& node, const std::string& key, long long minimum) {
  const auto v = node.value_exact<int64_t>();
  if (!v) ctx.fail(key, "must be a whole number");
  if (*v < minimum) ctx.fail(key, "must be >= " + std::to_string(minimum) + " (got " + std::to_string(*v) + ")");
  return *v;
}

Vec3 key_vec3(const KeyContext& ctx, const toml::node& node, const std::string& key) {
  const toml::array* a = node.as_array();
  if (!a || a->size() != 3) ctx.fail(key, "must be an array of 3 numbers");
  return {key_number(ctx, *a->get(0), key), key_number(ctx, *a->get(1), key), key_number(ctx, *a->get(2), key)};
}

std::string key_text(const KeyContext& ctx, const toml::node& node, const std::string& key) {
  if (auto v = node.value<std::string>()) return *v;
  ctx.fail(key, "must be a string");
}

bool key_bool(const KeyContext& ctx, const toml::node& node, const std::string& key) {
  if (auto v = node.value_exact<bool>()) return *v;
  ctx.fail(key, "must be true or false");
}

void apply_override(const KeyContext& ctx, toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) ctx.fail(assignment, "an override must look like key=value");
  const std::string key = assignment.substr(0, eq);
  const std::string raw = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + raw);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", raw}};  // a bare word: take it as a string
  }
  std::vector<std::string> parts;
  for (std::size_t b = 0; b <= key.size();) {
    const std::size_t e = std::min(key.find('.', b), key.size());
    parts.push_back(key.substr(b, e - b));
    b = e + 1;
  }
  toml::node* here = &root;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    if (auto* t = here->as_table()) {
      if (!t->contains(parts[k])) t->insert(parts[k], toml::table{});
      here = t->get(parts[k]);
    } else if (auto* a = here->as_array()) {
      std::size_t index = 0;
      try {
        index = std::stoul(parts[k]);
      } catch (...) {
        ctx.fail(key, "'" + parts[k] + "' must be an index into the array");
      }
      if (index >= a->size()) ctx.fail(key, "index " + parts[k] + " is past the end of the array");
      here = a->get(index);
    } else {
      ctx.fail(key, "'" + parts[k] + "' is not a table");
    }
  }
  auto* target = here->as_table();
  if (!target) ctx.fail(key, "cannot set a key inside a non-table");
  target->insert_or_assign(parts.back(), *parsed.get("v"));
}

toml::table parse_scenario_file(const std::filesystem::path& file) {
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw ScenarioError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                        std::string(e.description()));
  }
}

namespace {

void flatten(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten(*sub, key + ".", out);
    } else if (auto d = v.value_exact<double>()) {
      out.emplace_back(key, format_number(*d));
    } else {
      std::ostringstream s;
      s << toml::toml_formatter(toml::table{{"v", v}});
      std::string text = s.str();  // "v = ..."
      out.emplace_back(key, text.substr(text.find('=') + 2));
    }
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> flatten_keys(const toml::table& table) {
  std::vector<std::pair<std::string, std::string>> out;
  flatten(table, "", out);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace regolith

// Shared reading of TOML scenario files for the `run`, `collapse` and `sweep`
// commands: typed access that names the file and the key in every error, checks
// for unknown keys, and applies command-line overrides "key=value" (value in
// TOML syntax; a bare word is taken as a string). Internal to the engine: it
// includes toml++, which embedders need not have.
#pragma once

#include "engine/scenario_error.hpp"
#include "engine/types.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith {

/// Where values come from, for error messages ("file.toml: key: what").
struct KeyContext {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
};

/// Fails on any key of `table` not in `allowed`, listing the allowed ones.
void check_keys(const KeyContext& ctx, const toml::table& table, const std::string& prefix,
                const std::set<std::string>& allowed);

/// check_keys on the root ("" in `allowed`) and on every sub-table named in `allowed`.
void check_tables(const KeyContext& ctx, const toml::table& root,
                  const std::map<std::string, std::set<std::string>>& allowed);

double key_number(const KeyContext& ctx, const toml::node& node, const std::string& key);
double key_positive(const KeyContext& ctx, const toml::node& node, const std::string& key);
double key_non_negative(const KeyContext& ctx, const toml::node& node, const std::string& key);
/// A whole number >= minimum.
long long key_integer(const KeyContext& ctx, const toml::node& node, const std::string& key, long long minimum);
Vec3 key_vec3(const KeyContext& ctx, const toml::node& node, const std::string& key);
std::string key_text(const KeyContext& ctx, const toml::node& node, const std::string& key);
bool key_bool(const KeyContext& ctx, const toml::node& node, const std::string& key);

/// Sets the value at a dotted path, creating tables as needed; array entries by
/// index ("boundary.1.remove_at=0.05").
void apply_override(const KeyContext& ctx, toml::table& root, const std::string& assignment);

/// Parses a TOML file; a syntax error names the file and line.
toml::table parse_scenario_file(const std::filesystem::path& file);

/// Every leaf of a table as "dotted.key" -> value in TOML syntax, sorted by key.
std::vector<std::pair<std::string, std::string>> flatten_keys(const toml::table& table);

/// A number as the shortest text that reads back to the same double.
std::string format_number(double v);

}  // namespace regolith

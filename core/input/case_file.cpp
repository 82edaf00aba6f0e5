#include "core/input/case_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "core/input/did_you_mean.hpp"

namespace shapeflow {

namespace {

// "case.toml:12: shape.d_eq", or "--set shape.d_eq" alone: the option names the key already.
std::string located(const std::string& where, const std::string& key) {
  return where == "--set " + key ? where : where + ": " + key;
}

std::string describe_node(const toml::node& n) {
  if (n.is_string()) return fmt::format("the string \"{}\"", n.value_or<std::string>(""));
  if (n.is_table()) return "a table";
  if (n.is_array()) return "a list";
  if (n.is_boolean()) return "a boolean";
  if (n.is_integer()) return std::to_string(*n.value<std::int64_t>());
  if (n.is_floating_point()) return fmt::format("{}", *n.value<double>());
  return "a date or time";
}

std::optional<Value> convert(const toml::node& n, ValueType type) {
  switch (type) {
    case ValueType::real:
      if (n.is_floating_point()) return Value(*n.value<double>());
      if (n.is_integer()) return Value(static_cast<double>(*n.value<std::int64_t>()));
      return std::nullopt;
    case ValueType::integer:
      if (n.is_integer()) return Value(*n.value<std::int64_t>());
      return std::nullopt;
    case ValueType::boolean:
      if (n.is_boolean()) return Value(*n.value<bool>());
      return std::nullopt;
    case ValueType::string:
      if (n.is_string()) return Value(*n.value<std::string>());
      return std::nullopt;
    case ValueType::real_list: {
      const auto* array = n.as_array();
      if (!array) return std::nullopt;
      std::vector<double> values;
      for (const auto& item : *array) {
        if (!item.is_number()) return std::nullopt;
        values.push_back(*item.value<double>());
      }
      return Value(values);
    }
    case ValueType::string_list: {
      const auto* array = n.as_array();
      if (!array) return std::nullopt;
      std::vector<std::string> values;
      for (const auto& item : *array) {
        if (!item.is_string()) return std::nullopt;
        values.push_back(*item.value<std::string>());
      }
      return Value(values);
    }
  }
  return std::nullopt;
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// `--set a.b=value`: the value as TOML if it parses, else as a bare string (so that
// `--set shape.kind=sphere` works without quotes).
void apply_override(toml::table& table, const std::string& assignment,
                    std::set<std::string>& keys) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected section.key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("value", text);
  }
  const auto parts = split_key(key);
  toml::table* current = &table;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    auto* existing = current->get(parts[i]);
    if (!existing) {
      current->insert(parts[i], toml::table{});
      existing = current->get(parts[i]);
    }
    if (!existing->is_table())
      throw InputError("--set " + key + ": " + parts[i] + " is a value, not a section");
    current = existing->as_table();
  }
  current->insert_or_assign(parts.back(), *parsed.get("value"));
  keys.insert(key);
}

}  // namespace

CaseFile CaseFile::load(const std::filesystem::path& path,
                        const std::vector<std::string>& overrides) {
  CaseFile file;
  file.path_ = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the case file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  file.text_ = buffer.str();
  try {
    file.table_ = toml::parse(file.text_, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", path.string(),
                                 e.source().begin.line, e.source().begin.column, e.description()));
  }
  for (const auto& o : overrides) apply_override(file.table_, o, file.overridden_);
  return file;
}

const toml::node* CaseFile::node(const std::string& key) const {
  return table_.at_path(key).node();
}

std::vector<std::string> CaseFile::instances(const std::string& section) const {
  std::vector<std::string> names;
  if (const auto* table = table_.at_path(section).as_table())
    for (const auto& [name, value] : *table)
      if (value.is_table()) names.emplace_back(name.str());
  return names;
}

std::optional<std::string> CaseFile::peek_string(const std::string& key) const {
  const auto* n = node(key);
  if (!n || !n->is_string()) return std::nullopt;
  return *n->value<std::string>();
}

std::string CaseFile::where(const std::string& key) const {
  if (overridden_.count(key)) return "--set " + key;
  const auto* n = node(key);
  if (n && n->source().begin.line > 0)
    return fmt::format("{}:{}", path_.string(), n->source().begin.line);
  // A missing key: point at its section's header if there is one.
  const auto dot = key.rfind('.');
  if (dot != std::string::npos) {
    const auto* section = node(key.substr(0, dot));
    if (section && section->source().begin.line > 0)
      return fmt::format("{}:{}", path_.string(), section->source().begin.line);
  }
  return path_.string();
}

void CaseFile::fail(const std::string& key, const std::string& message) const {
  throw InputError(fmt::format("{}: {}", located(where(key), key), message));
}

Case CaseFile::validate(const Schema& schema) const {
  std::vector<std::string> problems;
  auto problem = [&](const std::string& key, const std::string& message) {
    problems.push_back(fmt::format("{}: {}", located(where(key), key), message));
  };

  // Unknown keys and sections, with a suggestion for near misses.
  const auto known = schema.key_names();
  std::vector<std::string> sections;
  std::set<std::string> suggested;
  for (const auto& k : schema.keys())
    if (std::find(sections.begin(), sections.end(), k.section()) == sections.end())
      sections.push_back(k.section());
  std::function<void(const toml::table&, const std::string&)> walk;
  walk = [&](const toml::table& table, const std::string& prefix) {
    for (const auto& [name, value] : table) {
      const std::string key =
          prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
      if (value.is_table() && schema.has_section(key)) {
        walk(*value.as_table(), key);
        continue;
      }
      if (schema.find(key)) continue;
      std::string message = value.is_table() ? "unknown section" : "unknown key";
      if (auto guess = nearest_name(key, value.is_table() ? sections : known)) {
        message += "; did you mean " + *guess + "?";
        suggested.insert(*guess);  // its absence is this same problem, not a second one
      } else if (schema.has_section(prefix) || prefix.empty()) {
        std::vector<std::string> siblings;
        for (const auto& k : schema.keys())
          if (k.section() == prefix) siblings.push_back(k.key);
        if (!siblings.empty()) {
          message += "; the keys here are";
          for (std::size_t i = 0; i < siblings.size(); ++i)
            message += (i ? ", " : " ") + siblings[i];
        }
      }
      problem(key, message);
    }
  };
  walk(table_, "");

  Case result;
  result.schema_ = schema;
  result.path_ = path_;
  result.text_ = text_;
  for (const auto& spec : schema.keys()) {
    const toml::node* n = node(spec.key);
    if (!n) {
      if (spec.required()) {
        if (suggested.count(spec.key)) continue;
        problem(spec.key, fmt::format("missing required key ({} [{}]: {})", spec.expectation(),
                                      spec.unit, spec.help));
        continue;
      }
      result.values_[spec.key] = *spec.default_value;
      result.where_[spec.key] = "default of " + spec.key;
      continue;
    }
    auto value = convert(*n, spec.type);
    if (!value) {
      problem(spec.key,
              fmt::format("expected {}, got {}", type_name(spec.type), describe_node(*n)));
      continue;
    }
    if (const auto range = spec.range_problem(*value); !range.empty()) {
      problem(spec.key, fmt::format("expected {}, got {}", range, describe_node(*n)));
      continue;
    }
    result.values_[spec.key] = *value;
    result.where_[spec.key] = where(spec.key);
  }

  if (!problems.empty()) {
    std::string message = problems.size() == 1
                              ? problems.front()
                              : fmt::format("{} problems in the case:", problems.size());
    if (problems.size() > 1)
      for (const auto& p : problems) message += "\n  " + p;
    throw InputError(message);
  }
  return result;
}

const Value& Case::value(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw Error("internal: the schema does not declare " + key);
  return it->second;
}

double Case::real(const std::string& key) const {
  return std::get<double>(value(key));
}
std::int64_t Case::integer(const std::string& key) const {
  return std::get<std::int64_t>(value(key));
}
bool Case::boolean(const std::string& key) const {
  return std::get<bool>(value(key));
}
const std::string& Case::string(const std::string& key) const {
  return std::get<std::string>(value(key));
}
const std::vector<std::string>& Case::string_list(const std::string& key) const {
  return std::get<std::vector<std::string>>(value(key));
}

const std::vector<double>& Case::real_list(const std::string& key) const {
  return std::get<std::vector<double>>(value(key));
}

Vec3 Case::vec3(const std::string& key) const {
  const auto& v = real_list(key);
  if (v.size() != 3) fail(key, fmt::format("expected 3 numbers, got {}", v.size()));
  return {v[0], v[1], v[2]};
}

std::string Case::where(const std::string& key) const {
  const auto it = where_.find(key);
  return it == where_.end() ? path_.string() : it->second;
}

void Case::fail(const std::string& key, const std::string& message) const {
  throw InputError(fmt::format("{}: {}", located(where(key), key), message));
}

std::filesystem::path Case::resolve_path(const std::string& key) const {
  const std::filesystem::path p = string(key);
  return p.is_absolute() ? p : path_.parent_path() / p;
}

std::string Case::resolved_toml() const {
  std::string out = "# The resolved case: every key with its value, defaults filled in.\n";
  // Each table once (TOML allows no other), in the order of its first key; the keys of a table
  // declared in several places (the DEM's and the coupling's keys of a particle type) together.
  std::vector<std::string> sections;
  for (const auto& spec : schema_.keys())
    if (std::find(sections.begin(), sections.end(), spec.section()) == sections.end())
      sections.push_back(spec.section());
  for (const std::string& section : sections) {
    out += "\n[" + section + "]\n";
    for (const auto& spec : schema_.keys()) {
      if (spec.section() != section) continue;
      const std::string name = spec.key.substr(section.empty() ? 0 : section.size() + 1);
      const std::string line = name + " = " + to_toml(value(spec.key));
      out += fmt::format("{:<40} # [{}] {}\n", line, spec.unit, spec.help);
    }
  }
  return out;
}

}  // namespace shapeflow

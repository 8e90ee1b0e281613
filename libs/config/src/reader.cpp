#include "helmsman/config/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace helmsman::config {
namespace {

std::string describe(const Range& r) {
  std::ostringstream s;
  s << "[" << r.min << ", " << r.max << "]";
  return s.str();
}

// yaml-cpp keeps every entry of a map with a repeated key and finds the first one: the
// second (often the edit meant to win) would be ignored without a word.
void reject_duplicate_keys(const YAML::Node& node, const std::string& file,
                           const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      reject_duplicate_keys(node[i], file, path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const std::string where = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second) throw ConfigError(file, where, "key given twice");
    reject_duplicate_keys(entry.second, file, where);
  }
}

}  // namespace

ConfigError::ConfigError(std::string file, std::string key, std::string reason)
    : std::runtime_error(file + ": " + (key.empty() ? std::string("<root>") : key) + ": " + reason),
      file_(std::move(file)),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

Reader::Reader(std::shared_ptr<const std::string> file, std::string path, const YAML::Node& node)
    : file_holder_(std::move(file)),
      file_(*file_holder_),
      path_(std::move(path)),
      node_(std::make_unique<YAML::Node>(node)) {}

Reader::Reader(const Reader& o)
    : file_holder_(o.file_holder_),
      file_(o.file_),
      path_(o.path_),
      node_(std::make_unique<YAML::Node>(*o.node_)),
      consumed_(o.consumed_) {}
Reader& Reader::operator=(const Reader& o) {
  if (this != &o) {
    Reader copy(o);
    *this = std::move(copy);
  }
  return *this;
}
Reader::Reader(Reader&&) noexcept = default;
Reader& Reader::operator=(Reader&&) noexcept = default;
Reader::~Reader() = default;

Reader Reader::load_file(const std::string& path) {
  auto file = std::make_shared<const std::string>(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path, "", "cannot open file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", std::string("invalid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw ConfigError(path, "", "top level must be a map of keys");
  reject_duplicate_keys(root, path, "");
  return Reader(file, "", root);
}

Reader Reader::from_string(std::string_view yaml, std::string source_name) {
  auto file = std::make_shared<const std::string>(std::move(source_name));
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw ConfigError(*file, "", std::string("invalid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw ConfigError(*file, "", "top level must be a map of keys");
  reject_duplicate_keys(root, *file, "");
  return Reader(file, "", root);
}

std::string Reader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void Reader::fail(std::string_view key, const std::string& reason) const {
  throw ConfigError(file_, key_path(key), reason);
}

void Reader::set(std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string where = "--set " + std::string(assignment);
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError(file_, where, "expected KEY=VALUE, e.g. camera.rate_hz=5");
  }
  YAML::Node value;
  try {
    value = YAML::Load(std::string(assignment.substr(eq + 1)));
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_, where, std::string("invalid YAML value: ") + e.what());
  }
  // Walk (and create) the maps of the dotted key; yaml-cpp nodes are handles, so
  // assigning through them edits this reader's tree.
  YAML::Node node = *node_;
  std::string_view key = assignment.substr(0, eq);
  std::vector<YAML::Node> chain{node};
  while (true) {
    const auto dot = key.find('.');
    const std::string part(key.substr(0, dot));
    if (part.empty()) throw ConfigError(file_, where, "empty key component");
    YAML::Node parent = chain.back();
    if (dot == std::string_view::npos) {
      parent[part] = value;
      return;
    }
    if (!parent[part] || !parent[part].IsMap()) parent[part] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(parent[part]);
    key = key.substr(dot + 1);
  }
}

bool Reader::has(std::string_view key) const {
  return (*node_)[std::string(key)].IsDefined() && !(*node_)[std::string(key)].IsNull();
}

YAML::Node Reader::required(std::string_view key) {
  consumed_.emplace(key);
  YAML::Node n = (*node_)[std::string(key)];
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing required value");
  return n;
}

namespace {
double as_number(const YAML::Node& n, const Reader& r, std::string_view key, const Range& range) {
  if (!n.IsScalar()) r.fail(key, "expected a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    r.fail(key, "expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) r.fail(key, "must be finite, got '" + n.Scalar() + "'");
  if (v < range.min || v > range.max) {
    r.fail(key, "value " + n.Scalar() + " out of range " + describe(range));
  }
  return v;
}
}  // namespace

double Reader::number(std::string_view key, Range range) {
  return as_number(required(key), *this, key, range);
}

double Reader::number_or(std::string_view key, double fallback, Range range) {
  consumed_.emplace(key);
  return has(key) ? number(key, range) : fallback;
}

std::int64_t Reader::integer(std::string_view key, std::int64_t min, std::int64_t max) {
  YAML::Node n = required(key);
  std::int64_t v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    v = n.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    fail(key, "expected an integer");
  }
  if (v < min || v > max) {
    fail(key, "value " + std::to_string(v) + " out of range [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  }
  return v;
}

std::int64_t Reader::integer_or(std::string_view key, std::int64_t fallback, std::int64_t min,
                                std::int64_t max) {
  consumed_.emplace(key);
  return has(key) ? integer(key, min, max) : fallback;
}

bool Reader::boolean(std::string_view key) {
  YAML::Node n = required(key);
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false");
  }
}

bool Reader::boolean_or(std::string_view key, bool fallback) {
  consumed_.emplace(key);
  return has(key) ? boolean(key) : fallback;
}

std::string Reader::text(std::string_view key) {
  YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::string Reader::text_or(std::string_view key, std::string fallback) {
  consumed_.emplace(key);
  return has(key) ? text(key) : fallback;
}

std::string Reader::choice(std::string_view key, std::initializer_list<std::string_view> allowed) {
  std::string v = text(key);
  std::string list;
  for (auto a : allowed) {
    if (a == v) return v;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  fail(key, "'" + v + "' is not one of: " + list);
}

std::string Reader::choice_or(std::string_view key, std::string fallback,
                              std::initializer_list<std::string_view> allowed) {
  consumed_.emplace(key);
  return has(key) ? choice(key, allowed) : fallback;
}

std::vector<double> Reader::numbers(std::string_view key, std::size_t exact_size, Range range) {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  if (exact_size != 0 && n.size() != exact_size) {
    fail(key,
         "expected " + std::to_string(exact_size) + " numbers, got " + std::to_string(n.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(as_number(n[i], *this, std::string(key) + "[" + std::to_string(i) + "]", range));
  }
  return out;
}

std::vector<std::string> Reader::texts(std::string_view key) {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar())
      fail(std::string(key) + "[" + std::to_string(i) + "]", "expected a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::string Reader::existing_file(std::string_view key, const std::string& fallback_value,
                                  const std::string& fallback_root) {
  namespace fs = std::filesystem;
  const std::string value = text_or(key, fallback_value);
  const fs::path p(value);
  if (p.is_absolute()) {
    if (!fs::exists(p)) fail(key, "file '" + value + "' does not exist");
    return value;
  }
  if (fs::exists(p)) return fs::absolute(p).lexically_normal().string();
  if (fs::exists(fs::path(file_))) {
    for (fs::path d = fs::absolute(fs::path(file_)).parent_path();; d = d.parent_path()) {
      if (fs::exists(d / p)) return (d / p).lexically_normal().string();
      if (d.parent_path() == d) break;
    }
  }
  if (!fallback_root.empty() && fs::exists(fs::path(fallback_root) / p)) {
    return (fs::path(fallback_root) / p).lexically_normal().string();
  }
  if (auto shipped = find_shipped(value)) return *shipped;
  fail(key, "file '" + value + "' not found in the working directory, next to " + file_ +
                " or its parent directories" +
                (fallback_root.empty() ? std::string() : ", in " + fallback_root) +
                " or in the shipped configuration " + shipped_config_dir());
}

Reader Reader::child(std::string_view key) {
  YAML::Node n = required(key);
  if (!n.IsMap()) fail(key, "expected a map of keys");
  return Reader(file_holder_, key_path(key), n);
}

std::optional<Reader> Reader::child_if(std::string_view key) {
  consumed_.emplace(key);
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<Reader> Reader::children(std::string_view key) {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list");
  std::vector<Reader> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    std::string item = std::string(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) fail(item, "expected a map of keys");
    out.push_back(Reader(file_holder_, key_path(item), n[i]));
  }
  return out;
}

std::vector<std::variant<std::string, Reader>> Reader::mixed(std::string_view key) {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list");
  std::vector<std::variant<std::string, Reader>> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    std::string item = std::string(key) + "[" + std::to_string(i) + "]";
    if (n[i].IsScalar()) {
      out.emplace_back(n[i].Scalar());
    } else if (n[i].IsMap()) {
      out.emplace_back(Reader(file_holder_, key_path(item), n[i]));
    } else {
      fail(item, "expected a string or a map of keys");
    }
  }
  return out;
}

std::vector<std::string> Reader::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : *node_) {
    // A map or list as a key (YAML allows `{a: 1}: x`) names no setting.
    if (!kv.first.IsScalar()) fail("", "a key must be a plain word, not a map or a list");
    out.push_back(kv.first.Scalar());
  }
  return out;
}

void Reader::finish() const {
  for (const auto& k : keys()) {
    if (!consumed_.contains(k)) fail(k, "unknown key");
  }
}

}  // namespace helmsman::config

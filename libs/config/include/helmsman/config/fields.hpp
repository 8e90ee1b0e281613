#pragma once
// One list of a component's keys for both directions. A loader written once against
// `Fields` reads a YAML map strictly (FieldReader: an absent key keeps the field's value,
// a wrong type or range is a ConfigError, unknown keys are rejected by each section) and
// lists the values it would read (FieldList: dotted key -> value text), so a test can
// compare a shipped file with the struct defaults field by field without a second list.

#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "helmsman/config/reader.hpp"

namespace helmsman::config {

// Dotted key (e.g. "depth.spatial.alpha") -> value as text.
using FieldValues = std::map<std::string, std::string>;

class Fields {
 public:
  virtual ~Fields() = default;
  virtual void number(std::string_view key, double& value, Range range = kAny) = 0;
  virtual void integer(std::string_view key, int& value, int min, int max) = 0;
  virtual void boolean(std::string_view key, bool& value) = 0;
  // One of the allowed words.
  virtual void word(std::string_view key, std::string& value,
                    const std::vector<std::string_view>& allowed) = 0;
  // Free text (a file name, a list the caller parses).
  virtual void text(std::string_view key, std::string& value) = 0;
  // A nested map; when absent its fields keep their values.
  virtual void section(std::string_view key, const std::function<void(Fields&)>& fill) = 0;

  // An enum spelt as one of `words` (each value once).
  template <class Enum>
  void choice(std::string_view key, Enum& value,
              std::initializer_list<std::pair<std::string_view, Enum>> words) {
    std::string current;
    std::vector<std::string_view> allowed;
    for (const auto& [w, v] : words) {
      allowed.push_back(w);
      if (v == value) current = w;
    }
    word(key, current, allowed);
    for (const auto& [w, v] : words) {
      if (w == current) value = v;
    }
  }
};

// Reads the fields from a map of a Reader; the caller calls finish() on the map it passed.
class FieldReader final : public Fields {
 public:
  explicit FieldReader(Reader& reader) : reader_(reader) {}
  void number(std::string_view key, double& value, Range range = kAny) override;
  void integer(std::string_view key, int& value, int min, int max) override;
  void boolean(std::string_view key, bool& value) override;
  void word(std::string_view key, std::string& value,
            const std::vector<std::string_view>& allowed) override;
  void text(std::string_view key, std::string& value) override;
  void section(std::string_view key, const std::function<void(Fields&)>& fill) override;

 private:
  Reader& reader_;
};

// Records every field's current value under its dotted key.
class FieldList final : public Fields {
 public:
  explicit FieldList(FieldValues& out, std::string prefix = "")
      : out_(out), prefix_(std::move(prefix)) {}
  void number(std::string_view key, double& value, Range range = kAny) override;
  void integer(std::string_view key, int& value, int min, int max) override;
  void boolean(std::string_view key, bool& value) override;
  void word(std::string_view key, std::string& value,
            const std::vector<std::string_view>& allowed) override;
  void text(std::string_view key, std::string& value) override;
  void section(std::string_view key, const std::function<void(Fields&)>& fill) override;

 private:
  void put(std::string_view key, std::string value);
  FieldValues& out_;
  std::string prefix_;
};

// "key: a vs b" for every key whose values differ or that only one side has.
std::vector<std::string> differences(const FieldValues& a, const FieldValues& b);

// The keys of `fields` (dotted, through nested maps) that the map of `reader` does not
// give: for a shipped file meant to list every key.
std::vector<std::string> keys_absent_from(const Reader& reader, const FieldValues& fields);

}  // namespace helmsman::config

#include "helmsman/config/fields.hpp"

#include <cstdio>

namespace helmsman::config {
namespace {

std::string exact(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

void FieldReader::number(std::string_view key, double& value, Range range) {
  value = reader_.number_or(key, value, range);
}

void FieldReader::integer(std::string_view key, int& value, int min, int max) {
  value = static_cast<int>(reader_.integer_or(key, value, min, max));
}

void FieldReader::boolean(std::string_view key, bool& value) {
  value = reader_.boolean_or(key, value);
}

void FieldReader::word(std::string_view key, std::string& value,
                       const std::vector<std::string_view>& allowed) {
  const std::string given = reader_.text_or(key, value);
  std::string list;
  for (auto a : allowed) {
    if (a == given) {
      value = given;
      return;
    }
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  reader_.fail(key, "'" + given + "' is not one of: " + list);
}

void FieldReader::text(std::string_view key, std::string& value) {
  value = reader_.text_or(key, value);
}

void FieldReader::section(std::string_view key, const std::function<void(Fields&)>& fill) {
  if (auto child = reader_.child_if(key)) {
    FieldReader fields(*child);
    fill(fields);
    child->finish();
  }
}

void FieldList::put(std::string_view key, std::string value) {
  out_[prefix_ + std::string(key)] = std::move(value);
}

void FieldList::number(std::string_view key, double& value, Range) { put(key, exact(value)); }

void FieldList::integer(std::string_view key, int& value, int, int) {
  put(key, std::to_string(value));
}

void FieldList::boolean(std::string_view key, bool& value) { put(key, value ? "true" : "false"); }

void FieldList::word(std::string_view key, std::string& value,
                     const std::vector<std::string_view>&) {
  put(key, value);
}

void FieldList::text(std::string_view key, std::string& value) { put(key, value); }

void FieldList::section(std::string_view key, const std::function<void(Fields&)>& fill) {
  FieldList fields(out_, prefix_ + std::string(key) + ".");
  fill(fields);
}

std::vector<std::string> differences(const FieldValues& a, const FieldValues& b) {
  std::vector<std::string> out;
  for (const auto& [key, value] : a) {
    const auto other = b.find(key);
    if (other == b.end()) {
      out.push_back(key + ": " + value + " vs (absent)");
    } else if (other->second != value) {
      out.push_back(key + ": " + value + " vs " + other->second);
    }
  }
  for (const auto& [key, value] : b) {
    if (!a.contains(key)) out.push_back(key + ": (absent) vs " + value);
  }
  return out;
}

std::vector<std::string> keys_absent_from(const Reader& reader, const FieldValues& fields) {
  std::vector<std::string> out;
  for (const auto& [dotted, value] : fields) {
    Reader map = reader;
    std::string_view rest = dotted;
    bool present = true;
    for (auto dot = rest.find('.'); present && dot != std::string_view::npos;
         dot = rest.find('.')) {
      const std::string_view part = rest.substr(0, dot);
      present = map.has(part);
      if (present) map = map.child(part);
      rest.remove_prefix(dot + 1);
    }
    if (!present || !map.has(rest)) out.push_back(dotted);
  }
  return out;
}

}  // namespace helmsman::config

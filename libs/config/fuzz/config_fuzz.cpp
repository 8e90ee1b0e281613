// libFuzzer target: the strict config reader on any text. The first line is a command-line
// override ("a.b=value", applied with set()), the rest the YAML document. Every key is read
// with every accessor, every map and list of maps recursively, then finish(). Whatever the
// input, the reader only throws ConfigError, and what it returns honours the range asked
// for. Seeds: corpus/config (the shipped service configs).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "helmsman/config/reader.hpp"

using helmsman::config::ConfigError;
using helmsman::config::Range;
using helmsman::config::Reader;

namespace {

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

// Runs one accessor; a ConfigError is the refusal the reader promises, anything else escapes.
template <class F>
void attempt(F&& f) {
  try {
    f();
  } catch (const ConfigError&) {
  }
}

constexpr Range kUnit{0.0, 1.0};
constexpr int kMaxDepth = 8;

void walk(Reader& r, int depth);

void read_key(Reader& r, const std::string& key, int depth) {
  attempt([&] { require(std::isfinite(r.number(key)), "number not finite"); });
  attempt([&] {
    const double x = r.number_or(key, 0.5, kUnit);
    require(x >= 0.0 && x <= 1.0, "number_or outside its range");
  });
  attempt([&] {
    const auto i = r.integer(key, -3, 7);
    require(i >= -3 && i <= 7, "integer outside its range");
  });
  attempt([&] { (void)r.boolean(key); });
  attempt([&] { (void)r.text(key); });
  attempt([&] {
    const auto c = r.choice(key, {"pid", "mpc"});
    require(c == "pid" || c == "mpc", "choice not one of the allowed words");
  });
  attempt([&] {
    const auto v = r.numbers(key, 2, kUnit);
    require(v.size() == 2, "numbers of the wrong length");
    for (double x : v) require(x >= 0.0 && x <= 1.0, "numbers outside their range");
  });
  attempt([&] { (void)r.texts(key); });
  if (depth >= kMaxDepth) return;
  attempt([&] {
    Reader c = r.child(key);
    walk(c, depth + 1);
  });
  attempt([&] {
    for (auto& c : r.children(key)) walk(c, depth + 1);
  });
  attempt([&] {
    for (auto& item : r.mixed(key)) {
      if (auto* c = std::get_if<Reader>(&item)) walk(*c, depth + 1);
    }
  });
}

void walk(Reader& r, int depth) {
  attempt([&] { r.finish(); });  // nothing consumed yet: every key is unknown
  for (const auto& key : r.keys()) read_key(r, key, depth);
  r.finish();  // every key was read: must not throw
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto newline = text.find('\n');
  const std::string_view override_line = text.substr(0, newline);
  const std::string_view yaml = newline == text.npos ? "" : text.substr(newline + 1);
  try {
    Reader r = Reader::from_string(yaml, "fuzz.yaml");
    attempt([&] { r.set(override_line); });
    walk(r, 0);
  } catch (const ConfigError&) {
  }
  return 0;
}

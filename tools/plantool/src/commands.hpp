#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace helmsman::plantool {

// --flag value / --switch arguments after the command word.
class Args {
 public:
  // Returns nullopt (and prints why) on a malformed command line.
  static std::optional<Args> parse(int argc, char** argv, int first,
                                   const std::vector<std::string>& switches,
                                   const std::vector<std::string>& options);
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback) const;
  int integer(const std::string& name, int fallback) const;

 private:
  std::map<std::string, std::string> values_;
};

int run_bench(const Args& args);
int run_plan(const Args& args);

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;

}  // namespace helmsman::plantool

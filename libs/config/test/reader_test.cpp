#include "helmsman/config/reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <variant>

using helmsman::config::ConfigError;
using helmsman::config::Range;
using helmsman::config::Reader;

namespace {

// Runs f and returns the ConfigError it throws (fails the test if none).
template <class F>
ConfigError error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", "", "");
}

TEST(ConfigReader, ReadsTypedValuesWithDefaults) {
  auto r = Reader::from_string("rate_hz: 20\nname: pid\nflag: true\nv: [1, 2, 3]\n", "t.yaml");
  EXPECT_DOUBLE_EQ(r.number("rate_hz", {1, 100}), 20.0);
  EXPECT_EQ(r.choice("name", {"pid", "mpc"}), "pid");
  EXPECT_TRUE(r.boolean("flag"));
  EXPECT_EQ(r.numbers("v", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(r.number_or("absent", 7.5), 7.5);
  EXPECT_NO_THROW(r.finish());
}

TEST(ConfigReader, UnknownKeyNamesFileAndKey) {
  auto r = Reader::from_string("rate_hz: 20\nrat_hz: 3\n", "ctl.yaml");
  r.number("rate_hz");
  auto e = error_of([&] { r.finish(); });
  EXPECT_EQ(e.file(), "ctl.yaml");
  EXPECT_EQ(e.key(), "rat_hz");
  EXPECT_EQ(e.reason(), "unknown key");
}

// YAML lets a map or a list be a key; no setting is named so, and reading one as text
// threw yaml-cpp's own exception past every ConfigError handler (found by fuzz.config).
TEST(ConfigReader, AMapAsAKeyIsAConfigError) {
  auto r = Reader::from_string("rate_hz: 20\n{a: 1}: 3\n", "ctl.yaml");
  r.number("rate_hz");
  EXPECT_THROW(r.finish(), ConfigError);
  auto list = Reader::from_string("list: [{service: a} : , b]\n", "ctl.yaml");
  EXPECT_THROW(
      {
        for (auto& c : list.mixed("list")) {
          if (auto* m = std::get_if<Reader>(&c)) m->finish();
        }
      },
      ConfigError);
}

TEST(ConfigReader, OutOfRangeWrongTypeMissingAndNonFinite) {
  auto r = Reader::from_string("a: 500\nb: fast\nc: .nan\nd: .inf\n", "x.yaml");
  EXPECT_NE(error_of([&] {
              r.number("a", Range{0, 100});
            })
                .reason()
                .find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.number("b"); }).reason().find("expected a number"), std::string::npos);
  EXPECT_NE(error_of([&] { r.number("c"); }).reason().find("finite"), std::string::npos);
  EXPECT_NE(error_of([&] { r.number("d"); }).reason().find("finite"), std::string::npos);
  EXPECT_EQ(error_of([&] { r.number("zz"); }).reason(), "missing required value");
  EXPECT_NE(error_of([&] {
              r.choice("b", {"pid", "mpc"});
            })
                .reason()
                .find("not one of"),
            std::string::npos);
}

TEST(ConfigReader, NestedPathsAndLists) {
  auto r = Reader::from_string(
      "vessel:\n  mass_kg: 16.9\n  extra: 1\nobs:\n  - {x: 1}\n  - {x: q}\n", "s.yaml");
  auto v = r.child("vessel");
  v.number("mass_kg");
  EXPECT_EQ(error_of([&] { v.finish(); }).key(), "vessel.extra");
  auto list = r.children("obs");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(error_of([&] { list[1].number("x"); }).key(), "obs[1].x");
}

TEST(ConfigReader, MissingFileAndBadYaml) {
  EXPECT_EQ(error_of([] { Reader::load_file("/nonexistent/helmsman.yaml"); }).reason(),
            "cannot open file");
  EXPECT_NE(
      error_of([] { Reader::from_string("a: [1, 2", "bad.yaml"); }).reason().find("invalid YAML"),
      std::string::npos);
  EXPECT_NE(error_of([] { Reader::from_string("- 1\n- 2\n", "list.yaml"); }).reason().find("map"),
            std::string::npos);
}

TEST(ConfigReader, RepeatedKeyNamesTheKey) {
  const ConfigError top = error_of([] { Reader::from_string("a: 1\nb: 2\na: 3\n", "d.yaml"); });
  EXPECT_EQ(top.key(), "a");
  EXPECT_EQ(top.reason(), "key given twice");
  const ConfigError nested =
      error_of([] { Reader::from_string("refine:\n  x: 1\nm:\n  - {y: 1, y: 2}\n", "n.yaml"); });
  EXPECT_EQ(nested.key(), "m[0].y");
  // The same key in different maps is no repetition.
  EXPECT_NO_THROW(Reader::from_string("a: {x: 1}\nb: {x: 2}\n", "ok.yaml"));
}

TEST(ConfigReader, IntegerRejectsFractions) {
  auto r = Reader::from_string("n: 2.5\nm: 7\n", "i.yaml");
  EXPECT_NE(error_of([&] { r.integer("n", 0, 10); }).reason().find("integer"), std::string::npos);
  EXPECT_EQ(r.integer("m", 0, 10), 7);
}

TEST(ConfigReader, ExistingFileSearchesWorkingDirParentsAndRoot) {
  const std::string root =
      std::filesystem::path(::testing::TempDir() + "/cfgroot" + std::to_string(getpid()))
          .lexically_normal()
          .string();
  std::filesystem::create_directories(root + "/config/sub");
  std::ofstream(root + "/config/planner.yaml") << "a: 1\n";
  std::ofstream(root + "/config/sub/svc.yaml") << "planner_file: config/planner.yaml\n";
  auto r = Reader::load_file(root + "/config/sub/svc.yaml");
  EXPECT_EQ(r.existing_file("planner_file", "x"), root + "/config/planner.yaml");
  auto d = Reader::from_string("{}", "<defaults>");
  EXPECT_EQ(d.existing_file("planner_file", "config/planner.yaml", root),
            root + "/config/planner.yaml");
  EXPECT_NE(error_of([&] { d.existing_file("other", "config/none.yaml", root); })
                .reason()
                .find("not found"),
            std::string::npos);
}

TEST(ConfigReader, CommandLineOverridesSetNestedKeys) {
  auto r = Reader::from_string("camera: {rate_hz: 10}\nmode: receding\n", "o.yaml");
  r.set("camera.rate_hz=5");
  r.set("mode=global");
  r.set("dds.domain=7");
  EXPECT_DOUBLE_EQ(r.child("camera").number("rate_hz"), 5.0);
  EXPECT_EQ(r.text("mode"), "global");
  EXPECT_EQ(r.child("dds").integer("domain", 0, 232), 7);
  EXPECT_NE(error_of([&] { r.set("novalue"); }).reason().find("KEY=VALUE"), std::string::npos);
  auto typo = Reader::from_string("a: 1\n", "t.yaml");
  typo.set("b=2");
  typo.number("a");
  EXPECT_EQ(error_of([&] { typo.finish(); }).key(), "b");  // overrides are checked too
}

}  // namespace

// Run folder reader (strict errors naming file, line and column; missing optional files
// noted), writer round trip, the SVG layer and the report's figures from a crafted folder.
#include "helmsman/report/report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "helmsman/report/csv.hpp"
#include "helmsman/report/run_folder.hpp"
#include "helmsman/report/svg.hpp"

namespace helmsman::report {
namespace {

namespace fs = std::filesystem;

const char* kRunJson = R"({"format": "helmsman-run/1", "source": "lockstep", "scenario": "tiny",
  "scenario_file": "tiny.yaml", "controller": "pid", "planner_mode": "receding",
  "safety_margin_m": 0.5, "start": {"x_m": 0.0, "y_m": 0.0, "psi_rad": 1.5708},
  "goal": {"x_m": 0.0, "y_m": 10.0}, "vessel_length_m": 0.97, "vessel_beam_m": 0.3,
  "actuators": ["port_speed_rps", "bow_pwm"], "started_utc": "2026-01-01T00:00:00Z"})";

const char* kTrace =
    "t_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,ref_x_m,ref_y_m,cross_track_m,heading_ref_rad,mode\n"
    "0,0,0,1.5708,0,0,0,0,0,0,1.5708,tracking\n"
    "1,0.1,2.5,1.5,0.3,0.01,0.02,0,2.4,0.1,1.55,tracking\n"
    "2,-0.2,5,1.6,0.3,-0.01,,0,5,,,hold_station_keeping\n"
    "3,0,9.9,1.5708,0.1,0,0,0,10,0.0,1.5708,tracking\n";

const char* kActuators =
    "t_s,port_speed_rps,bow_pwm\n"
    "0,0,0\n1,10,0.1\n2,12,\n3,5,-0.2\n";

// Three plans of three points; the last is a hold.
const char* kPlans =
    "plan,t_issued_s,status,k,t_s,x_m,y_m\n"
    "0,0,optimal,0,0,0,0\n0,0,optimal,1,5,1.5,5\n0,0,optimal,2,10,0,10\n"
    "1,1,feasible_time_limit,0,1,0.1,2.5\n1,1,feasible_time_limit,1,5,1.4,5\n"
    "1,1,feasible_time_limit,2,10,0,10\n"
    "2,2,hold,0,2,-0.2,5\n2,2,hold,1,3,-0.2,5\n2,2,hold,2,4,-0.2,5\n";

// Two static boxes at t = 0 and one vessel moving north at three times.
const char* kTruth =
    "t_s,id,x_m,y_m,psi_rad,length_m,width_m,vx_mps,vy_mps\n"
    "0,o1,-1,4,0,1.6,0.3,0,0\n"
    "0,o2,1.5,7,0.3,1.0,0.4,,\n"
    "0,tug,-6,12,0,0.97,0.3,0.5,0\n"
    "1.5,tug,-5.25,12,0,0.97,0.3,0.5,0\n"
    "3,tug,-4.5,12,0,0.97,0.3,0.5,0\n";

const char* kKpis = R"({"success": true, "failure": "", "collisions": 0, "min_clearance_m": 0.8,
  "planner": {"mode": "receding", "p99_ms": 12.5}, "actuator_total_variation": {"bow_pwm": 0.5}})";

class Folder {
 public:
  Folder() {
    static int n = 0;
    dir_ = fs::temp_directory_path() /
           ("helmsman_report_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    put("run.json", kRunJson);
  }
  ~Folder() { fs::remove_all(dir_); }
  void put(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  void full() const {
    put("trace.csv", kTrace);
    put("actuators.csv", kActuators);
    put("plans.csv", kPlans);
    put("obstacles_truth.csv", kTruth);
    put("kpis.json", kKpis);
  }
  std::string path() const { return dir_.string(); }
  // The message load_run_folder throws, or "" when it reads the folder.
  std::string error() const {
    try {
      load_run_folder(path());
    } catch (const RunFolderError& e) {
      return e.what();
    }
    return "";
  }

 private:
  fs::path dir_;
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

struct AxesRange {
  double x_min, x_max, y_min, y_max;
};

std::vector<AxesRange> axes_ranges(const std::string& svg_text) {
  const std::regex re(
      "data-x-min=\"([^\"]+)\" data-x-max=\"([^\"]+)\" data-y-min=\"([^\"]+)\" "
      "data-y-max=\"([^\"]+)\"");
  std::vector<AxesRange> out;
  for (auto it = std::sregex_iterator(svg_text.begin(), svg_text.end(), re);
       it != std::sregex_iterator(); ++it) {
    out.push_back(
        {std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])});
  }
  return out;
}

TEST(RunFolderRead, ReadsEveryFileAndNotesTheMissingTracks) {
  Folder d;
  d.full();
  const RunFolder f = load_run_folder(d.path());
  EXPECT_EQ(f.run.scenario, "tiny");
  EXPECT_DOUBLE_EQ(*f.run.safety_margin_m, 0.5);
  ASSERT_EQ(f.trace.size(), 4u);
  EXPECT_FALSE(f.trace[2].r_radps.has_value()) << "empty field is unknown";
  EXPECT_DOUBLE_EQ(*f.trace[1].cross_track_m, 0.1);
  EXPECT_EQ(f.trace[2].mode, "hold_station_keeping");
  ASSERT_EQ(f.actuators.names, (std::vector<std::string>{"port_speed_rps", "bow_pwm"}));
  EXPECT_FALSE(f.actuators.values[2][1].has_value());
  ASSERT_EQ(f.plans.size(), 3u);
  EXPECT_EQ(f.plans[1].status, "feasible_time_limit");
  EXPECT_EQ(f.plans[2].points.size(), 3u);
  EXPECT_EQ(f.obstacles_truth.size(), 5u);
  EXPECT_TRUE(f.tracks.empty());
  ASSERT_TRUE(f.kpis.has_value());
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("tracks.csv missing"), std::string::npos);
}

TEST(RunFolderRead, OnlyRunJsonIsRequired) {
  Folder d;
  const RunFolder f = load_run_folder(d.path());
  EXPECT_EQ(f.notes.size(), 6u);  // trace, actuators, plans, truth, tracks, kpis
  fs::remove(fs::path(d.path()) / "run.json");
  EXPECT_NE(d.error().find("run.json: missing"), std::string::npos) << d.error();
}

TEST(RunFolderRead, WrongFieldCountNamesFileAndLine) {
  Folder d;
  d.put("trace.csv", std::string(kTrace) + "4,1,2,3\n");
  EXPECT_EQ(d.error().rfind("trace.csv:6: 4 fields, the header has 12", 0), 0u) << d.error();
}

TEST(RunFolderRead, NanWhereANumberIsRequiredIsRejectedWithLineAndColumn) {
  Folder d;
  d.put("trace.csv",
        "t_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,ref_x_m,ref_y_m,cross_track_m,heading_ref_rad,"
        "mode\n0,0,0,0,,,,,,,,tracking\n0.05,nan,0,0,,,,,,,,tracking\n");
  EXPECT_EQ(d.error(), "trace.csv:3:6: column x_m: 'nan' is not a finite number");
  // Also in an optional column: unknown is an empty field, never NaN or inf.
  d.put("trace.csv",
        "t_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,ref_x_m,ref_y_m,cross_track_m,heading_ref_rad,"
        "mode\n0,0,0,0,inf,,,,,,,tracking\n");
  EXPECT_EQ(d.error(), "trace.csv:2:9: column u_mps: 'inf' is not a finite number");
}

TEST(RunFolderRead, EmptyRequiredFieldTextAndTrailingGarbageAreRejected) {
  Folder d;
  d.put("obstacles_truth.csv",
        "t_s,id,x_m,y_m,psi_rad,length_m,width_m,vx_mps,vy_mps\n"
        "0,,1,1,0,1,1,,\n");
  EXPECT_EQ(d.error(), "obstacles_truth.csv:2:3: column id: empty, a value is required");
  d.put("obstacles_truth.csv",
        "t_s,id,x_m,y_m,psi_rad,length_m,width_m,vx_mps,vy_mps\n"
        "0,a,1,1m,0,1,1,,\n");
  EXPECT_EQ(d.error(), "obstacles_truth.csv:2:7: column y_m: '1m' is not a finite number");
  d.put("obstacles_truth.csv",
        "t_s,id,x_m,y_m,psi_rad,length_m,width_m,vx_mps,vy_mps\n"
        "0,a,1,1,0,0,1,,\n");
  EXPECT_NE(d.error().find("column length_m: must be > 0"), std::string::npos) << d.error();
}

TEST(RunFolderRead, MissingColumnsBackwardsTimeAndSplitPlansAreRejected) {
  Folder d;
  d.put("plans.csv", "plan,t_issued_s,status,k,t_s,x_m\n");
  EXPECT_EQ(d.error(), "plans.csv:1: missing column 'y_m'");
  d.put("plans.csv",
        "plan,t_issued_s,status,k,t_s,x_m,y_m\n0,0,optimal,0,0,0,0\n"
        "1,1,optimal,0,1,0,0\n0,0,optimal,1,1,0,0\n");
  EXPECT_EQ(d.error(), "plans.csv:4:1: column plan: rows of plan 0 are not together");
  d.put("plans.csv", "plan,t_issued_s,status,k,t_s,x_m,y_m\n-1,0,optimal,0,0,0,0\n");
  EXPECT_NE(d.error().find("'-1' is not a whole number"), std::string::npos);
  fs::remove(fs::path(d.path()) / "plans.csv");
  d.put("actuators.csv", "t_s,bow_pwm\n1,0\n0.5,0\n");
  EXPECT_NE(d.error().find("actuators.csv:3:1: column t_s: time goes backwards"), std::string::npos)
      << d.error();
}

TEST(CsvTable, AcceptsCrLfAndNoFinalNewlineButNotABlankLineInside) {
  const CsvTable t = CsvTable::parse("a,b\r\n1,\r\n2,3", "x.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_FALSE(t.optional_number(0, 1).has_value());
  EXPECT_DOUBLE_EQ(t.number(1, 1), 3.0);
  EXPECT_THROW(t.number(0, 1), RunFolderError);
  try {
    CsvTable::parse("a,b\n1,2\n\n3,4\n", "x.csv");
    FAIL() << "blank line accepted";
  } catch (const RunFolderError& e) {
    EXPECT_STREQ(e.what(), "x.csv:3: 1 fields, the header has 2");
  }
  EXPECT_THROW(CsvTable::parse("", "x.csv"), RunFolderError);
  EXPECT_THROW(CsvTable::parse("a,,b\n", "x.csv"), RunFolderError);  // empty header name
  EXPECT_THROW(CsvTable::parse("a,a\n", "x.csv"), RunFolderError);   // duplicate
  EXPECT_FALSE(parse_finite("+1").has_value());
  EXPECT_FALSE(parse_finite("1e999").has_value());
  EXPECT_DOUBLE_EQ(*parse_finite("-2.5e-3"), -2.5e-3);
}

TEST(RunFolderRead, BadJsonNamesLineAndColumn) {
  Folder d;
  d.put("kpis.json", "{\n  \"success\": true,\n  \"collisions\": ,\n}\n");
  EXPECT_EQ(d.error().rfind("kpis.json:3:17: invalid JSON", 0), 0u) << d.error();
  d.put("kpis.json", "[1, 2]");
  EXPECT_EQ(d.error(), "kpis.json:1:1: expected one JSON object");
  fs::remove(fs::path(d.path()) / "kpis.json");
  d.put("run.json", R"({"format": "helmsman-run/2"})");
  EXPECT_NE(d.error().find("expected \"helmsman-run/1\""), std::string::npos);
  d.put("run.json", R"({"format": "helmsman-run/1", "safety_margin_m": "2"})");
  EXPECT_EQ(d.error(), "run.json: key 'safety_margin_m': expected a number");
}

TEST(RunFolderWrite, WhatIsWrittenReadsBackTheSame) {
  Folder d;
  d.full();
  const RunFolder f = load_run_folder(d.path());
  Folder e;
  const auto written = write_run_folder(f, e.path());
  EXPECT_EQ(written.size(), 6u);
  const RunFolder g = load_run_folder(e.path());
  ASSERT_EQ(g.trace.size(), f.trace.size());
  for (std::size_t i = 0; i < f.trace.size(); ++i) {
    EXPECT_DOUBLE_EQ(g.trace[i].y_m, f.trace[i].y_m);
    EXPECT_EQ(g.trace[i].r_radps.has_value(), f.trace[i].r_radps.has_value());
    EXPECT_EQ(g.trace[i].mode, f.trace[i].mode);
  }
  EXPECT_EQ(g.plans.size(), f.plans.size());
  EXPECT_EQ(g.obstacles_truth.size(), f.obstacles_truth.size());
  EXPECT_FALSE(g.obstacles_truth[1].vx_mps.has_value());
  EXPECT_EQ(g.actuators.values, f.actuators.values);
  EXPECT_EQ(*g.kpis, *f.kpis);
  EXPECT_EQ(g.run.goal_y_m, f.run.goal_y_m);
  EXPECT_EQ(g.run.actuators, f.run.actuators);
}

TEST(Svg, NiceTicksAreRoundAndInsideTheRange) {
  EXPECT_EQ(svg::nice_ticks({0.0, 10.0}, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto t = svg::nice_ticks({-0.37, 1.21}, 6);
  ASSERT_GE(t.size(), 4u);
  EXPECT_NEAR(t[1] - t[0], 0.2, 1e-12);
  EXPECT_GE(t.front(), -0.37);
  EXPECT_LE(t.back(), 1.21);
  EXPECT_EQ(svg::escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
}

TEST(Svg, EqualAspectGivesOneScaleOnBothAxes) {
  svg::Figure fig("", 1, 1000, 600);
  svg::Axes& ax = fig.add_panel();
  ax.equal_aspect = true;
  ax.polyline({0, 20}, {0, 2}, {});
  const auto r = axes_ranges(fig.render());
  ASSERT_EQ(r.size(), 1u);
  // plot area: 1000 - 64 - 16 wide, 600 - 34 - 44 high (no legend)
  EXPECT_NEAR((r[0].x_max - r[0].x_min) / 920.0, (r[0].y_max - r[0].y_min) / 522.0, 1e-6);
  EXPECT_LE(r[0].x_min, 0.0);
  EXPECT_GE(r[0].x_max, 20.0);
}

TEST(ReportFigures, XyDrawsEveryObstaclePlanAndMarginInsideTheAxes) {
  Folder d;
  d.full();
  const RunFolder f = load_run_folder(d.path());
  const std::string s = xy_figure(f);
  EXPECT_EQ(count(s, "class=\"obstacle\""), 2);         // o1, o2
  EXPECT_EQ(count(s, "class=\"margin\""), 2);           // their inflated outlines
  EXPECT_EQ(count(s, "class=\"obstacle-moving\""), 5);  // tug at 5 snapshot times
  EXPECT_EQ(count(s, "class=\"margin-moving\""), 5);
  EXPECT_EQ(count(s, "class=\"plan\""), 3);
  EXPECT_EQ(count(s, "class=\"final-plan\""), 1);
  EXPECT_NE(s.find("final plan (1.0 s, feasible_time_limit)"), std::string::npos)
      << "the hold plan is not the final usable one";
  EXPECT_EQ(count(s, "class=\"actual\""), 1);
  EXPECT_EQ(count(s, "class=\"start\""), 1);
  EXPECT_EQ(count(s, "class=\"goal\""), 1);
  EXPECT_EQ(count(s, "class=\"reference\""), 1);
  // (-0.2, 5) at t = 2 is 0.85 m east of o1's east face; everything else is farther.
  EXPECT_NE(s.find("closest: 0.85 m to o1 at 2.0 s"), std::string::npos);
  const auto r = axes_ranges(s);
  ASSERT_EQ(r.size(), 1u);
  // Horizontal is east (y), vertical north (x). The tug's margin reaches x = -6 - 0.985,
  // o1's margin y = 4 - 0.65; the goal is at y = 10 and the tug at y = 12 + 0.65.
  EXPECT_LE(r[0].y_min, -6.985);
  EXPECT_GE(r[0].y_max, 1.5 + 0.5);
  EXPECT_LE(r[0].x_min, 0.0);
  EXPECT_GE(r[0].x_max, 12.65);
}

TEST(ReportFigures, TimePlotsHaveOnePanelPerQuantityAndPerActuator) {
  Folder d;
  d.full();
  const RunFolder f = load_run_folder(d.path());
  const std::string t = time_figure(f);
  EXPECT_EQ(axes_ranges(t).size(), 4u);  // heading, speed, yaw rate, cross-track
  EXPECT_EQ(count(t, "class=\"heading\""), 1);
  // The cross-track error is unknown at t = 2: the line breaks there.
  EXPECT_EQ(count(t, "class=\"cross-track\""), 2);
  EXPECT_EQ(count(t, "class=\"mode-band\""), 1);  // station keeping from 2 to 3 s
  EXPECT_NE(t.find(">hold_station_keeping</text>"), std::string::npos);
  const std::string a = actuator_figure(f);
  const auto ranges = axes_ranges(a);
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_LE(ranges[0].y_min, 0.0);
  EXPECT_GE(ranges[0].y_max, 12.0);
  EXPECT_LE(ranges[1].y_min, -0.2);
}

TEST(ReportFigures, TracksAreComparedWithTheNearestTrueObstacle) {
  Folder d;
  d.full();
  d.put("tracks.csv",
        "t_s,id,x_m,y_m,psi_rad,length_m,width_m,vx_mps,vy_mps\n"
        "0.5,7,-5.6,12.1,0,1,0.3,,\n1.5,7,-5.2,12.0,0,1,0.3,,\n2.5,7,-4.6,12.0,0,1,0.3,,\n"
        "0.5,8,-1.1,4.0,0,1.5,0.3,,\n");
  const RunFolder f = load_run_folder(d.path());
  const std::string s = tracks_figure(f);
  EXPECT_EQ(axes_ranges(s).size(), 6u);  // two tracks: x, y, error
  EXPECT_NE(s.find("track 7 vs true tug"), std::string::npos);
  EXPECT_NE(s.find("track 8 vs true o1"), std::string::npos);
  // Track 7's error: truth at 0.5 s is x = -5.75, so 0.1 north and 0.1 east off.
  const auto r = axes_ranges(s);
  EXPECT_GE(r[2].y_max, std::hypot(0.15, 0.1));
}

TEST(ReportWrite, WritesFiguresAndAPageThatShowsThem) {
  Folder d;
  d.full();
  const RunFolder f = load_run_folder(d.path());
  const std::string out = d.path() + "/report";
  const ReportResult r = write_report(f, out);
  EXPECT_EQ(r.files,
            (std::vector<std::string>{"xy.svg", "time.svg", "actuators.svg", "index.html"}));
  bool noted = false;
  for (const auto& n : r.notes) noted |= n.find("tracks.svg not drawn") != std::string::npos;
  EXPECT_TRUE(noted);
  std::ifstream in(out + "/index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(count(html, "<svg"), 3);
  EXPECT_EQ(count(html, "<script"), 0);
  EXPECT_NE(html.find("<tr class=\"ok\"><td>success</td><td>true</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>planner.p99_ms</td><td>12.5</td>"), std::string::npos);
  EXPECT_NE(html.find("tracks.csv missing"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/xy.svg"));
}

TEST(ReportWrite, AFailedRunIsHighlightedAsFailed) {
  Folder d;
  d.full();
  d.put("kpis.json", R"j({"success": false, "failure": "2 collision(s)"})j");
  const RunFolder f = load_run_folder(d.path());
  const std::string html = index_html(f, {}, {});
  EXPECT_NE(html.find("<tr class=\"bad\"><td>success</td>"), std::string::npos);
  EXPECT_NE(html.find("FAILED: 2 collision(s)"), std::string::npos);
}

}  // namespace
}  // namespace helmsman::report

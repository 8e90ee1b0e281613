#include "eval.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace helmsman::perctool {
namespace {

// A short hard-world sequence against looser thresholds than the 120-frame targets.
TEST(PerceptionEval, ShortHardSequenceMeetsLooseTargets) {
  EvalOptions o;
  o.frames = 12;
  o.world = World::kHard;
  const nlohmann::json r = run_eval(o, default_targets(World::kHard));
  EXPECT_EQ(r["world"], "hard");
  EXPECT_GE(r["ground_truths"].get<int>(), 15);
  EXPECT_GE(r["recall"].get<double>(), 0.6);
  EXPECT_GE(r["precision"].get<double>(), 0.7);
  EXPECT_LE(r["position_rmse_m"].get<double>(), 0.25);
  EXPECT_EQ(r["by_range"].size(), 7u);  // 1-2 ... 12-15 m
}

TEST(PerceptionEval, BasinKeepsItsFigures) {
  EvalOptions o;
  o.frames = 24;
  const nlohmann::json r = run_eval(o, default_targets(World::kBasin));
  EXPECT_GE(r["recall"].get<double>(), 0.99);
  EXPECT_GE(r["precision"].get<double>(), 0.99);
  EXPECT_GE(r["orientation_recall_pi8"].get<double>(), 0.9);
  EXPECT_LE(r["position_rmse_m"].get<double>(), 0.06);
}

// The validation set written as an RGB-D frame folder and scored from it gives the same
// figures as scored as rendered: the folder keeps every byte perception reads and the
// ground truth (poses, mask, occlusion verdicts). The hard world: occlusions and bait too.
TEST(PerceptionEval, FromAFrameFolderGivesTheSameFiguresAsRendered) {
  const auto dir =
      std::filesystem::path(::testing::TempDir()) / (std::to_string(getpid()) + "_eval_frames");
  std::filesystem::remove_all(dir);
  EvalOptions rendered;
  rendered.frames = 8;
  rendered.world = World::kHard;
  rendered.write_dir = dir.string();
  const nlohmann::json a = run_eval(rendered, default_targets(World::kHard));
  EvalOptions read = rendered;
  read.write_dir.clear();
  read.from_dir = dir.string();
  read.frames = 1;  // unused: the folder's frames count
  nlohmann::json b = run_eval(read, default_targets(World::kHard));
  EXPECT_EQ(b["frames"], 8);
  EXPECT_EQ(b["from"], dir.string());
  b.erase("from");
  EXPECT_EQ(a, b) << a.dump(1) << "\n" << b.dump(1);
  EXPECT_GE(a["ground_truths"].get<int>(), 8);
}

}  // namespace
}  // namespace helmsman::perctool

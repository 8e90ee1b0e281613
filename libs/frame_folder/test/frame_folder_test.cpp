// A rendered frame written as a folder and read back is the same frame (colour bytes,
// depth in mm, mask, pose, intrinsics, stamp, ground truth); bad folders are refused with
// an error naming the problem.
#include "helmsman/frame_folder/frame_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "helmsman/camera/demo_scenes.hpp"
#include "helmsman/camera/rgbd_renderer.hpp"

namespace helmsman::frame_folder {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / (std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d.string();
}

FolderFrame rendered(std::int64_t stamp_ns) {
  camera::RgbdRenderer renderer({}, 3);
  const camera::Scene scene = camera::harbour_scene();
  FolderFrame f;
  f.frame = renderer.render(scene, stamp_ns);
  f.camera_id = "bow";
  std::vector<TruthBody> truth;
  for (const auto& b : scene.bodies) truth.push_back({b, b.id % 2 == 1});
  f.truth = truth;
  return f;
}

TEST(FrameFolder, WrittenAndReadBackIsTheSameFrame) {
  const std::string dir = fresh_dir("roundtrip");
  const FolderFrame a = rendered(1'766'000'000'123'456'789);
  FolderFrame b = rendered(1'766'000'000'223'456'789);
  b.truth.reset();
  b.frame.body_mask.clear();
  write_frame(dir, 0, a);
  write_frame(dir, 1, b);
  ASSERT_EQ(list_frames(dir).size(), 2u);
  const auto back = read_folder(dir);
  ASSERT_EQ(back.size(), 2u);
  const camera::Frame& f = back[0].frame;
  EXPECT_EQ(f.stamp_ns, a.frame.stamp_ns);
  EXPECT_EQ(back[0].camera_id, "bow");
  EXPECT_EQ(f.width(), a.frame.width());
  EXPECT_EQ(f.intrinsics.fx_px, a.frame.intrinsics.fx_px);
  EXPECT_EQ(f.intrinsics.cy_px, a.frame.intrinsics.cy_px);
  EXPECT_EQ(f.rgb, a.frame.rgb) << "colour byte for byte (R, G, B order kept)";
  EXPECT_EQ(f.depth_mm, a.frame.depth_mm) << "depth mm for mm";
  EXPECT_EQ(f.body_mask, a.frame.body_mask);
  EXPECT_EQ(f.camera_pose.position_ned_m, a.frame.camera_pose.position_ned_m);
  EXPECT_EQ(f.camera_pose.world_from_optical, a.frame.camera_pose.world_from_optical);
  ASSERT_TRUE(back[0].truth.has_value());
  ASSERT_EQ(back[0].truth->size(), a.truth->size());
  for (std::size_t i = 0; i < a.truth->size(); ++i) {
    const auto& x = (*a.truth)[i];
    const auto& y = (*back[0].truth)[i];
    EXPECT_EQ(y.body.id, x.body.id);
    EXPECT_EQ(y.body.body_class, x.body.body_class);
    EXPECT_EQ(y.body.x_m, x.body.x_m);
    EXPECT_EQ(y.body.psi_rad, x.body.psi_rad);
    EXPECT_EQ(y.body.dimensions.beam_m, x.body.dimensions.beam_m);
    EXPECT_EQ(y.scored, x.scored);
  }
  EXPECT_FALSE(back[1].truth.has_value());
  EXPECT_TRUE(back[1].frame.body_mask.empty());
  EXPECT_EQ(back[1].frame.stamp_ns, b.frame.stamp_ns);
  // Some depth really is there, and far: the 16-bit range is used, not 8 bits of it.
  EXPECT_GT(*std::max_element(f.depth_mm.begin(), f.depth_mm.end()), 5000);
}

TEST(FrameFolder, DepthInAnotherUnitIsWrittenInMillimetres) {
  const std::string dir = fresh_dir("unit");
  FolderFrame a = rendered(5);
  a.frame.depth_scale_m = 0.0005;  // half-millimetre units: mm = round(units / 2)
  write_frame(dir, 0, a);
  const auto back = read_frame(list_frames(dir).at(0));
  for (std::size_t i = 0; i < a.frame.depth_mm.size(); i += 997) {
    EXPECT_EQ(back.frame.depth_mm[i],
              static_cast<std::uint16_t>(std::round(a.frame.depth_mm[i] * 0.5)));
  }
}

// Writes a good frame, lets `spoil` damage the folder, and returns read_folder's error.
std::string error_after(const std::string& name,
                        const std::function<void(const fs::path&)>& spoil) {
  const std::string dir = fresh_dir(name);
  write_frame(dir, 0, rendered(7));
  spoil(fs::path(dir));
  try {
    read_folder(dir);
  } catch (const FolderError& e) {
    return e.what();
  }
  return "(no error)";
}

void edit_sidecar(const fs::path& dir, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "000000.json"));
  edit(j);
  std::ofstream(dir / "000000.json") << j.dump();
}

TEST(FrameFolder, BadFoldersAreRefusedWithTheProblemNamed) {
  EXPECT_NE(error_after("no_sidecar", [](const fs::path& d) { fs::remove(d / "000000.json"); })
                .find("no frame sidecar"),
            std::string::npos);
  EXPECT_NE(error_after("no_depth", [](const fs::path& d) { fs::remove(d / "000000_depth.png"); })
                .find("missing"),
            std::string::npos);
  EXPECT_NE(error_after("corrupt",
                        [](const fs::path& d) {
                          std::ofstream(d / "000000_colour.png") << "\x89PNG\r\n\x1a\n garbage";
                        })
                .find("no readable PNG"),
            std::string::npos);
  EXPECT_NE(error_after("size",
                        [](const fs::path& d) {
                          edit_sidecar(d, [](auto& j) { j["intrinsics"]["width"] = 640; });
                        })
                .find("the sidecar says 640x480"),
            std::string::npos);
  EXPECT_NE(error_after("depth_as_colour",
                        [](const fs::path& d) {
                          edit_sidecar(d, [](auto& j) { j["colour"] = "000000_depth.png"; });
                        })
                .find("wrong pixel type"),
            std::string::npos);
  EXPECT_NE(error_after("not_json",
                        [](const fs::path& d) { std::ofstream(d / "000000.json") << "{ nope"; })
                .find("not JSON"),
            std::string::npos);
  EXPECT_NE(
      error_after("no_stamp",
                  [](const fs::path& d) { edit_sidecar(d, [](auto& j) { j.erase("stamp_ns"); }); })
          .find("no 'stamp_ns'"),
      std::string::npos);
  EXPECT_NE(error_after("class",
                        [](const fs::path& d) {
                          edit_sidecar(d, [](auto& j) {
                            j["ground_truth"]["bodies"][0]["class"] = "whale";
                          });
                        })
                .find("whale"),
            std::string::npos);
  EXPECT_NE(error_after("rotation",
                        [](const fs::path& d) {
                          edit_sidecar(
                              d, [](auto& j) { j["camera_pose"]["world_from_optical"][0] = 2.0; });
                        })
                .find("not a rotation"),
            std::string::npos);
  EXPECT_THROW(list_frames(fresh_dir("absent")), FolderError);
}

}  // namespace
}  // namespace helmsman::frame_folder

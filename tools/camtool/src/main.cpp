// helmsman-camtool: render one synthetic RGB-D frame to Netpbm files, a sequence to an RGB-D
// frame folder (PNG + JSON sidecars), or time the renderer.
// Human-readable text goes to stderr; --json prints exactly one JSON object on stdout.
// Exit status: 0 ok, 1 failed, 2 bad usage.

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "helmsman/camera/demo_scenes.hpp"
#include "helmsman/camera/rgbd_renderer.hpp"
#include "helmsman/cli/cli.hpp"
#include "helmsman/frame_folder/frame_folder.hpp"
#include "helmsman/machine/machine.hpp"
#include "helmsman/support/statistics.hpp"
#include "netpbm.hpp"

namespace {

namespace cam = helmsman::camera;
using nlohmann::json;

using helmsman::cli::UsageError;

struct Options {
  std::string command;
  std::string out;
  std::string scene;
  std::string world = "basin";
  std::uint64_t seed = 1;
  std::int64_t stamp_ns = 0;
  double pitch_rad = 0.0;
  double height_m = 0.2;
  double rate_hz = 10.0;
  double speed_mps = 0.2;
  int frames = 0;  // 0: the command's default
  bool mask = false;
  bool json = false;
};

// Returns an exit code when the command line ends the process (help, bad usage).
std::optional<int> parse(int argc, char** argv, Options& o) {
  namespace cli = helmsman::cli;
  cli::App app("helmsman-camtool",
               "Synthetic Intel D435i-like RGB-D camera (848x480, depth aligned to colour).");
  auto* render = app.add_subcommand(
      "render",
      "write PREFIX_colour.ppm (RGB8), PREFIX_depth.pgm (16-bit, mm, 0 = no depth), "
      "PREFIX_depth_view.pgm (8-bit, near = bright) and PREFIX_mask.pgm (8-bit ground-truth "
      "body ids, 0 = none)");
  render->add_option("--out", o.out, "file name prefix")->type_name("PREFIX")->required();
  auto* frames = app.add_subcommand(
      "frames",
      "write an RGB-D frame folder: per frame NNNNNN_colour.png (RGB8), NNNNNN_depth.png "
      "(16-bit, mm, 0 = no depth), NNNNNN.json (intrinsics, stamp, camera pose, ground "
      "truth) and NNNNNN_mask.png (16-bit body ids); the own ship runs ahead at --speed, "
      "frames --rate apart from --stamp-ns");
  frames->add_option("--out", o.out, "folder (created)")->type_name("DIR")->required();
  frames->add_option("--rate", o.rate_hz, "frames per second of the stamps (default 10)")
      ->check(cli::number(0.1, 1000.0));
  frames->add_option("--speed", o.speed_mps, "own-ship speed ahead [m/s] (default 0.2)")
      ->check(cli::number(-5.0, 5.0));
  app.add_subcommand("bench",
                     "render many frames on one thread and print frames per second: camera_fps "
                     "from the median wall-clock frame time, camera_fps_cpu_time from the "
                     "thread's CPU time");
  app.require_subcommand(1);
  app.add_option("--scene", o.scene,
                 "harbour (default for render: 5 vessels, quay, buoy), five (default for bench: "
                 "5 vessels), empty")
      ->check(cli::one_of({"harbour", "five", "empty"}));
  app.add_option("--world", o.world,
                 "basin (default: flat water) or hard (waves, camera heave and roll, glints, "
                 "reflections, exposure changes, depth to 16 m)")
      ->check(cli::one_of({"basin", "hard"}));
  app.add_option("--seed", o.seed, "noise seed (default 1)")->check(cli::integer(0));
  app.add_option("--stamp-ns", o.stamp_ns,
                 "frame time in ns (render; frames: the first frame's; default 0)")
      ->check(cli::integer(0));
  app.add_option("--pitch", o.pitch_rad, "camera pitch [rad], positive looks up (default 0)")
      ->check(cli::number(std::nextafter(-1.5, 0.0), std::nextafter(1.5, 0.0)));
  app.add_option("--height", o.height_m, "camera height above the water [m] (default 0.2)")
      ->check(cli::number(std::nextafter(0.0, 1.0)));
  app.add_option("--frames", o.frames,
                 "frames to time (bench; default 600) or write (frames; default 30)")
      ->check(cli::integer(1, 1'000'000));
  app.add_flag("--mask", o.mask, "bench with the ground-truth mask filled (default off)");
  cli::add_json(app, o.json);
  if (auto code = app.parse_args(argc, argv)) return code;
  o.command = app.command();
  if (o.scene.empty()) o.scene = o.command == "bench" ? "five" : "harbour";
  if (o.frames == 0) o.frames = o.command == "frames" ? 30 : 600;
  return std::nullopt;
}

cam::Scene scene_named(const std::string& name) {
  if (name == "harbour") return cam::harbour_scene();
  if (name == "five") return cam::five_vessel_scene();
  if (name == "empty") return {};
  throw UsageError("unknown scene '" + name + "' (harbour, five, empty)");
}

// 8-bit view of the depth: bright near, dark far, black where there is no depth.
std::vector<std::uint8_t> depth_view(const cam::Frame& f, double max_range_m) {
  std::vector<std::uint8_t> grey(f.depth_mm.size());
  const double max_mm = 1000.0 * max_range_m;
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const double d = f.depth_mm[i];
    grey[i] =
        d == 0 ? 0 : static_cast<std::uint8_t>(std::clamp(255.0 - 215.0 * d / max_mm, 40.0, 255.0));
  }
  return grey;
}

std::vector<std::uint8_t> mask_bytes(const cam::Frame& f) {
  std::vector<std::uint8_t> bytes(f.body_mask.size());
  std::transform(f.body_mask.begin(), f.body_mask.end(), bytes.begin(),
                 [](std::uint32_t id) { return static_cast<std::uint8_t>(std::min(id, 255u)); });
  return bytes;
}

cam::RgbdRendererParams params_for(const Options& o, bool mask) {
  cam::RgbdRendererParams p =
      o.world == "hard" ? cam::hard_world_params() : cam::RgbdRendererParams{};
  p.mount.pitch_rad = o.pitch_rad;
  p.mount.z_m = -o.height_m;
  p.body_mask = mask;
  return p;
}

int run_render(const Options& o) {
  const cam::Scene scene = scene_named(o.scene);
  cam::RgbdRenderer renderer(params_for(o, true), o.seed);
  const cam::Frame f = renderer.render(scene, o.stamp_ns);
  const int w = f.width(), h = f.height();
  const std::vector<std::string> files = {o.out + "_colour.ppm", o.out + "_depth.pgm",
                                          o.out + "_depth_view.pgm", o.out + "_mask.pgm"};
  const bool ok = helmsman::camtool::write_ppm(files[0], w, h, f.rgb) &&
                  helmsman::camtool::write_pgm16(files[1], w, h, f.depth_mm) &&
                  helmsman::camtool::write_pgm8(
                      files[2], w, h, depth_view(f, renderer.params().depth.max_range_m)) &&
                  helmsman::camtool::write_pgm8(files[3], w, h, mask_bytes(f));
  if (!ok) {
    std::cerr << "helmsman-camtool: could not write the files under '" << o.out << "'\n";
    return 1;
  }
  const auto valid =
      std::count_if(f.depth_mm.begin(), f.depth_mm.end(), [](std::uint16_t d) { return d != 0; });
  std::map<std::uint32_t, long> pixels;
  for (std::uint32_t id : f.body_mask) {
    if (id != cam::kNoBody) ++pixels[id];
  }
  const double valid_fraction = double(valid) / double(f.depth_mm.size());
  json bodies = json::object();
  for (const auto& [id, n] : pixels) bodies[std::to_string(id)] = n;
  if (o.json) {
    std::cout << json{{"files", files},
                      {"width", w},
                      {"height", h},
                      {"scene", o.scene},
                      {"world", o.world},
                      {"seed", o.seed},
                      {"valid_depth_fraction", valid_fraction},
                      {"body_pixels", bodies}}
                     .dump()
              << "\n";
  }
  std::cerr << "wrote " << files[0] << ", " << files[1] << ", " << files[2] << ", " << files[3]
            << "\n"
            << w << "x" << h << ", valid depth " << 100.0 * valid_fraction << " %, "
            << pixels.size() << " of " << scene.bodies.size() << " bodies in view\n";
  return 0;
}

// A sequence from the moving own ship, as a frame folder with the scene's ground truth
// (every body marked scored: camtool does not judge occlusion, perctool eval does).
int run_frames(const Options& o) {
  cam::Scene scene = scene_named(o.scene);
  cam::RgbdRenderer renderer(params_for(o, true), o.seed);
  std::vector<helmsman::frame_folder::TruthBody> truth;
  for (const cam::Body& b : scene.bodies) truth.push_back({b, true});
  const cam::OwnShipPose start = scene.own_ship;
  helmsman::frame_folder::FolderFrame f;
  f.truth = truth;
  for (int i = 0; i < o.frames; ++i) {
    const double t_s = i / o.rate_hz;
    scene.own_ship.x_m = start.x_m + o.speed_mps * t_s * std::cos(start.psi_rad);
    scene.own_ship.y_m = start.y_m + o.speed_mps * t_s * std::sin(start.psi_rad);
    renderer.render(scene, o.stamp_ns + std::llround(t_s * 1e9), f.frame);
    helmsman::frame_folder::write_frame(o.out, i, f);
    if ((i + 1) % 10 == 0 || i + 1 == o.frames) {
      std::cerr << "frames: " << i + 1 << "/" << o.frames << " written\n";
    }
  }
  if (o.json) {
    std::cout << json{{"dir", o.out},
                      {"frames", o.frames},
                      {"scene", o.scene},
                      {"world", o.world},
                      {"seed", o.seed},
                      {"rate_hz", o.rate_hz},
                      {"speed_mps", o.speed_mps}}
                     .dump()
              << "\n";
  }
  return 0;
}

// CPU time of this thread, ms: unlike wall time it does not count the time other
// processes on a shared machine take the core away.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

int run_bench(const Options& o) {
  const cam::Scene scene = scene_named(o.scene);
  cam::RgbdRenderer renderer(params_for(o, o.mask), o.seed);
  cam::Frame frame;
  std::int64_t stamp_ns = 0;
  constexpr std::int64_t kPeriodNs = 33'333'333;  // 30 Hz stamps
  for (int i = 0; i < 20; ++i, stamp_ns += kPeriodNs) renderer.render(scene, stamp_ns, frame);
  std::vector<double> ms(static_cast<std::size_t>(o.frames));
  const double cpu_start = thread_cpu_ms();
  for (double& t : ms) {
    const auto start = std::chrono::steady_clock::now();
    renderer.render(scene, stamp_ns, frame);
    t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stamp_ns += kPeriodNs;
  }
  const double cpu_ms_per_frame = (thread_cpu_ms() - cpu_start) / o.frames;
  const double median = helmsman::support::quantile(ms, 0.5),
               p90 = helmsman::support::quantile(ms, 0.9);
  const helmsman::machine::Machine machine = helmsman::machine::describe_machine();
  if (o.json) {
    std::cout << json{{"camera_fps", 1000.0 / median},
                      {"camera_fps_cpu_time", 1000.0 / cpu_ms_per_frame},
                      {"ms_per_frame_median", median},
                      {"ms_per_frame_p90", p90},
                      {"frames", o.frames},
                      {"scene", o.scene},
                      {"world", o.world},
                      {"bodies", scene.bodies.size()},
                      {"width", frame.width()},
                      {"height", frame.height()},
                      {"mask", o.mask},
                      {"threads", 1},
                      {"cpu_model", machine.cpu_model},
                      {"cores", machine.logical_cores}}
                     .dump()
              << "\n";
  }
  std::cerr << "camera: " << frame.width() << "x" << frame.height() << " colour+depth, scene '"
            << o.scene << "' (" << scene.bodies.size() << " bodies), " << o.frames
            << " frames on 1 thread\n"
            << "  median " << median << " ms/frame (" << 1000.0 / median << " fps), p90 " << p90
            << " ms (wall clock)\n"
            << "  " << cpu_ms_per_frame << " ms/frame of thread CPU time ("
            << 1000.0 / cpu_ms_per_frame << " fps)\n"
            << "  machine: " << machine.cpu_model << ", " << machine.logical_cores << " cores\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto code = parse(argc, argv, o)) return *code;
  return helmsman::cli::run("helmsman-camtool", [&] {
    if (o.command == "render") return run_render(o);
    if (o.command == "frames") return run_frames(o);
    return run_bench(o);
  });
}

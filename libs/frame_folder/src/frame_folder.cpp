#include "helmsman/frame_folder/frame_folder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "helmsman/support/enum_table.hpp"

namespace helmsman::frame_folder {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "helmsman-rgbd-1";
constexpr std::array<const char*, 3> kClassNames = {"tugboat", "offshore_vessel", "static_box"};
static_assert(support::covers<camera::BodyClass::kStaticBox>(kClassNames));

std::string stem(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d", index);
  return name;
}

void write_png(const fs::path& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& e) {
    throw FolderError("cannot write " + path.string() + ": " + e.what());
  }
  if (!ok) throw FolderError("cannot write " + path.string());
}

std::vector<std::uint8_t> swap_red_blue(std::vector<std::uint8_t> pixels) {
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3) std::swap(pixels[i], pixels[i + 2]);
  return pixels;
}

std::vector<std::uint16_t> depth_in_mm(const camera::Frame& f) {
  if (f.depth_scale_m == 0.001) return f.depth_mm;
  std::vector<std::uint16_t> mm(f.depth_mm.size());
  for (std::size_t i = 0; i < mm.size(); ++i) {
    const double v = std::round(f.depth_mm[i] * f.depth_scale_m * 1000.0);
    mm[i] = static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0));
  }
  return mm;
}

json pose_json(const camera::CameraPose& p) {
  const auto& r = p.world_from_optical;
  json rows = json::array();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rows.push_back(r(i, j));
  }
  return {{"position_ned_m", {p.position_ned_m.x(), p.position_ned_m.y(), p.position_ned_m.z()}},
          {"orientation_wxyz", p.orientation_wxyz()},
          {"world_from_optical", rows}};
}

json truth_json(const std::vector<TruthBody>& bodies, const std::string& mask) {
  json list = json::array();
  for (const TruthBody& t : bodies) {
    const camera::Body& b = t.body;
    list.push_back({{"id", b.id},
                    {"class", support::lookup(kClassNames, b.body_class, "static_box")},
                    {"x_m", b.x_m},
                    {"y_m", b.y_m},
                    {"psi_rad", b.psi_rad},
                    {"length_m", b.dimensions.length_m},
                    {"beam_m", b.dimensions.beam_m},
                    {"height_m", b.dimensions.height_m},
                    {"scored", t.scored}});
  }
  return {{"mask", mask}, {"bodies", list}};
}

cv::Mat mask_image(const camera::Frame& f) {
  cv::Mat mask(f.height(), f.width(), CV_16UC1);
  for (std::size_t i = 0; i < f.body_mask.size(); ++i) {
    if (f.body_mask[i] > 65535u) throw FolderError("body id above 65535: not a 16-bit mask");
    mask.at<std::uint16_t>(static_cast<int>(i)) = static_cast<std::uint16_t>(f.body_mask[i]);
  }
  return mask;
}

}  // namespace

std::string write_frame(const std::string& dir, int index, const FolderFrame& in) {
  const camera::Frame& f = in.frame;
  const auto pixels = static_cast<std::size_t>(f.intrinsics.pixel_count());
  if (f.rgb.size() != 3 * pixels || f.depth_mm.size() != pixels) {
    throw FolderError("frame buffers do not match its intrinsics");
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string name = stem(index);
  const fs::path root(dir);
  std::vector<std::uint8_t> bgr = swap_red_blue(f.rgb);  // OpenCV's channel order
  write_png(root / (name + "_colour.png"), cv::Mat(f.height(), f.width(), CV_8UC3, bgr.data()));
  std::vector<std::uint16_t> mm = depth_in_mm(f);
  write_png(root / (name + "_depth.png"), cv::Mat(f.height(), f.width(), CV_16UC1, mm.data()));
  json side{{"format", kFormat},
            {"index", index},
            {"stamp_ns", f.stamp_ns},
            {"camera_id", in.camera_id},
            {"colour", name + "_colour.png"},
            {"depth", name + "_depth.png"},
            {"depth_unit_m", 0.001},
            {"intrinsics",
             {{"width", f.intrinsics.width_px},
              {"height", f.intrinsics.height_px},
              {"fx", f.intrinsics.fx_px},
              {"fy", f.intrinsics.fy_px},
              {"cx", f.intrinsics.cx_px},
              {"cy", f.intrinsics.cy_px}}},
            {"camera_pose", pose_json(f.camera_pose)}};
  if (in.truth) {
    if (f.body_mask.size() != pixels) throw FolderError("ground truth without a full body mask");
    write_png(root / (name + "_mask.png"), mask_image(f));
    side["ground_truth"] = truth_json(*in.truth, name + "_mask.png");
  }
  const fs::path sidecar = root / (name + ".json");
  std::ofstream out(sidecar);
  out << side.dump(1) << "\n";
  if (!out) throw FolderError("cannot write " + sidecar.string());
  return sidecar.string();
}

std::vector<std::string> list_frames(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw FolderError(dir + ": not a directory");
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    const bool digits = n.size() == 11 && std::all_of(n.begin(), n.begin() + 6, ::isdigit);
    if (digits && e.path().extension() == ".json") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw FolderError(dir + ": no frame sidecar (NNNNNN.json)");
  return out;
}

namespace {

// Every field read through these: a missing or mistyped one names itself.
const json& field(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw FolderError(where + ": no '" + key + "'");
  return j.at(key);
}
double number(const json& j, const char* key, const std::string& where) {
  const json& v = field(j, key, where);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw FolderError(where + ": '" + key + "' is not a finite number");
  }
  return v.get<double>();
}
std::string text(const json& j, const char* key, const std::string& where) {
  const json& v = field(j, key, where);
  if (!v.is_string()) throw FolderError(where + ": '" + key + "' is not a string");
  return v.get<std::string>();
}

cv::Mat read_png(const fs::path& path, int type, const camera::PinholeIntrinsics& k,
                 const std::string& where) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw FolderError(where + ": missing " + path.string());
  cv::Mat m;
  try {
    m = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw FolderError(where + ": " + path.string() + " unreadable: " + e.what());
  }
  if (m.empty()) throw FolderError(where + ": " + path.string() + " is no readable PNG");
  if (m.type() != type) {
    throw FolderError(where + ": " + path.string() + " has the wrong pixel type (" +
                      (type == CV_8UC3 ? "RGB8" : "16-bit grey") + " expected)");
  }
  if (m.cols != k.width_px || m.rows != k.height_px) {
    throw FolderError(where + ": " + path.string() + " is " + std::to_string(m.cols) + "x" +
                      std::to_string(m.rows) + ", the sidecar says " + std::to_string(k.width_px) +
                      "x" + std::to_string(k.height_px));
  }
  return m.isContinuous() ? m : m.clone();
}

camera::PinholeIntrinsics intrinsics(const json& j, const std::string& where) {
  camera::PinholeIntrinsics k;
  const double w = number(j, "width", where), h = number(j, "height", where);
  if (w < 1 || h < 1 || w > 8192 || h > 8192 || w != std::floor(w) || h != std::floor(h)) {
    throw FolderError(where + ": image size " + std::to_string(w) + "x" + std::to_string(h));
  }
  k.width_px = static_cast<int>(w);
  k.height_px = static_cast<int>(h);
  k.fx_px = number(j, "fx", where);
  k.fy_px = number(j, "fy", where);
  k.cx_px = number(j, "cx", where);
  k.cy_px = number(j, "cy", where);
  if (k.fx_px <= 0 || k.fy_px <= 0) throw FolderError(where + ": focal length not positive");
  return k;
}

camera::CameraPose pose(const json& j, const std::string& where) {
  camera::CameraPose p;
  const json& pos = field(j, "position_ned_m", where);
  const json& r = field(j, "world_from_optical", where);
  if (!pos.is_array() || pos.size() != 3 || !r.is_array() || r.size() != 9) {
    throw FolderError(where + ": camera_pose needs 3 position and 9 rotation numbers");
  }
  for (int i = 0; i < 3; ++i) {
    if (!pos[i].is_number()) throw FolderError(where + ": camera position not a number");
    p.position_ned_m[i] = pos[i].get<double>();
  }
  for (int i = 0; i < 9; ++i) {
    if (!r[i].is_number()) throw FolderError(where + ": camera rotation not a number");
    p.world_from_optical(i / 3, i % 3) = r[i].get<double>();
  }
  const double error =
      (p.world_from_optical * p.world_from_optical.transpose() - Eigen::Matrix3d::Identity())
          .norm();
  if (!(error < 1e-6) || !p.position_ned_m.allFinite()) {
    throw FolderError(where + ": camera pose is not a rotation and a finite position");
  }
  return p;
}

std::vector<TruthBody> bodies(const json& list, const std::string& where) {
  if (!list.is_array()) throw FolderError(where + ": ground_truth.bodies is not a list");
  std::vector<TruthBody> out;
  for (const json& j : list) {
    TruthBody t;
    const double id = number(j, "id", where);
    if (id < 1 || id > 65535 || id != std::floor(id)) throw FolderError(where + ": body id");
    t.body.id = static_cast<std::uint32_t>(id);
    const auto c = support::find_name<camera::BodyClass>(kClassNames, text(j, "class", where));
    if (!c) throw FolderError(where + ": unknown body class '" + text(j, "class", where) + "'");
    t.body.body_class = *c;
    t.body.x_m = number(j, "x_m", where);
    t.body.y_m = number(j, "y_m", where);
    t.body.psi_rad = number(j, "psi_rad", where);
    t.body.dimensions = {number(j, "length_m", where), number(j, "beam_m", where),
                         number(j, "height_m", where)};
    if (j.contains("scored")) {
      if (!j.at("scored").is_boolean()) throw FolderError(where + ": 'scored' is not a boolean");
      t.scored = j.at("scored").get<bool>();
    }
    out.push_back(t);
  }
  return out;
}

json parse_sidecar(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw FolderError("missing sidecar " + path.string());
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw FolderError(path.string() + ": not JSON: " + e.what());
  }
}

}  // namespace

FolderFrame read_frame(const std::string& sidecar_path, bool with_truth) {
  const fs::path path(sidecar_path);
  const std::string where = path.string();
  const json side = parse_sidecar(path);
  if (!side.is_object() || side.value("format", "") != kFormat) {
    throw FolderError(where + ": format is not " + std::string(kFormat));
  }
  FolderFrame out;
  camera::Frame& f = out.frame;
  const json& stamp = field(side, "stamp_ns", where);
  if (!stamp.is_number_integer()) throw FolderError(where + ": stamp_ns is not an integer");
  f.stamp_ns = stamp.get<std::int64_t>();
  out.camera_id = text(side, "camera_id", where);
  f.intrinsics = intrinsics(field(side, "intrinsics", where), where);
  f.camera_pose = pose(field(side, "camera_pose", where), where);
  if (number(side, "depth_unit_m", where) != 0.001) throw FolderError(where + ": depth not in mm");
  const fs::path dir = path.parent_path();
  const cv::Mat bgr = read_png(dir / text(side, "colour", where), CV_8UC3, f.intrinsics, where);
  f.rgb = swap_red_blue(std::vector<std::uint8_t>(bgr.data, bgr.data + bgr.total() * 3));
  const cv::Mat depth = read_png(dir / text(side, "depth", where), CV_16UC1, f.intrinsics, where);
  f.depth_mm.assign(depth.ptr<std::uint16_t>(), depth.ptr<std::uint16_t>() + depth.total());
  f.depth_scale_m = 0.001;
  if (with_truth && side.contains("ground_truth")) {
    const json& gt = side.at("ground_truth");
    const cv::Mat mask = read_png(dir / text(gt, "mask", where), CV_16UC1, f.intrinsics, where);
    f.body_mask.assign(mask.ptr<std::uint16_t>(), mask.ptr<std::uint16_t>() + mask.total());
    out.truth = bodies(field(gt, "bodies", where), where);
  }
  return out;
}

std::vector<FolderFrame> read_folder(const std::string& dir) {
  std::vector<FolderFrame> out;
  for (const std::string& s : list_frames(dir)) out.push_back(read_frame(s));
  return out;
}

}  // namespace helmsman::frame_folder

#include "helmsman/perception/onnx_detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <stdexcept>

#include "helmsman/perception/point_cloud.hpp"
#include "helmsman/support/enum_table.hpp"

namespace helmsman::perception {
namespace {

constexpr int kSsdCols = 7;
constexpr int kYoloFixedCols = 5;  // centre x, centre y, width, height, objectness

VesselClass class_of(int label, const OnnxDetectorParams& p) {
  if (label < 0 || label >= static_cast<int>(p.class_of_label.size())) return VesselClass::kUnknown;
  return p.class_of_label[static_cast<std::size_t>(label)];
}

// Clamped to the image; false when nothing of the box is left.
bool to_image_box(double x0, double y0, double x1, double y1, int w, int h, ImageBox& box) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1))
    return false;
  box.u_min = std::clamp(static_cast<int>(std::floor(x0)), 0, w);
  box.v_min = std::clamp(static_cast<int>(std::floor(y0)), 0, h);
  box.u_max = std::clamp(static_cast<int>(std::ceil(x1)), 0, w);
  box.v_max = std::clamp(static_cast<int>(std::ceil(y1)), 0, h);
  return box.u_max > box.u_min && box.v_max > box.v_min;
}

void decode_yolo_row(const float* row, int cols, const OnnxDetectorParams& p, double sx, double sy,
                     int w, int h, std::vector<Detection>& out) {
  int best = -1;
  double best_score = 1.0;  // a single-class export may carry no class column
  for (int c = kYoloFixedCols; c < cols; ++c) {
    if (best < 0 || row[c] > best_score) {
      best = c - kYoloFixedCols;
      best_score = row[c];
    }
  }
  const double score = static_cast<double>(row[4]) * best_score;
  if (!(score >= p.score_threshold)) return;  // also drops NaN
  const double cx = row[0] * sx, cy = row[1] * sy;
  const double half_w = 0.5 * row[2] * sx, half_h = 0.5 * row[3] * sy;
  Detection d;
  if (!to_image_box(cx - half_w, cy - half_h, cx + half_w, cy + half_h, w, h, d.box)) return;
  d.score = std::min(score, 1.0);
  d.vessel_class = class_of(std::max(best, 0), p);
  out.push_back(d);
}

void decode_ssd_row(const float* row, const OnnxDetectorParams& p, int w, int h,
                    std::vector<Detection>& out) {
  const double score = row[2];
  if (!(score >= p.score_threshold) || !std::isfinite(row[1])) return;
  Detection d;
  const double fw = w, fh = h;
  if (!to_image_box(row[3] * fw, row[4] * fh, row[5] * fw, row[6] * fh, w, h, d.box)) return;
  d.score = std::min(score, 1.0);
  d.vessel_class = class_of(static_cast<int>(std::lround(row[1])), p);
  out.push_back(d);
}

// Valid processed-depth pixels inside a full-resolution box.
int depth_pixels_in(const DepthImage& depth, const ImageBox& box) {
  if (depth.scale < 1 ||
      depth.depth_m.size() != std::size_t(depth.width()) * std::size_t(depth.height()))
    return 0;
  const auto [u0, v0, u1, v1] = processed_pixels_of(depth, box);
  int n = 0;
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) n += depth.depth_m[depth.index(u, v)] > 0.0f ? 1 : 0;
  return n;
}

}  // namespace

const char* to_string(OnnxOutputLayout l) {
  constexpr std::array kNames{"yolov5", "ssd"};
  static_assert(support::covers<OnnxOutputLayout::kSsd>(kNames));
  return support::lookup(kNames, l, "yolov5");
}

void validate(const OnnxDetectorParams& p) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("onnx detector: ") + what);
  };
  require(p.input_width_px >= 1 && p.input_width_px <= 4096, "input_width_px out of 1..4096");
  require(p.input_height_px >= 1 && p.input_height_px <= 4096, "input_height_px out of 1..4096");
  require(std::isfinite(p.scale) && p.scale > 0.0, "scale must be positive");
  require(std::isfinite(p.mean_r) && std::isfinite(p.mean_g) && std::isfinite(p.mean_b),
          "mean must be finite");
  require(p.score_threshold >= 0.0 && p.score_threshold <= 1.0, "score_threshold out of 0..1");
  require(p.nms_iou >= 0.0 && p.nms_iou <= 1.0, "nms_iou out of 0..1");
  require(p.max_detections >= 1, "max_detections must be at least 1");
  require(!p.enabled || !p.model_path.empty(), "enabled without a model");
}

std::vector<Detection> decode_detections(const float* data, int rows, int cols,
                                         const OnnxDetectorParams& p, int image_width_px,
                                         int image_height_px) {
  const bool ssd = p.layout == OnnxOutputLayout::kSsd;
  if (ssd ? cols != kSsdCols : cols < kYoloFixedCols) {
    throw std::runtime_error("onnx detector: output rows of " + std::to_string(cols) +
                             " values do not fit the " + to_string(p.layout) + " layout");
  }
  const double sx = double(image_width_px) / p.input_width_px;
  const double sy = double(image_height_px) / p.input_height_px;
  std::vector<Detection> out;
  for (int r = 0; r < rows; ++r) {
    const float* row = data + static_cast<std::ptrdiff_t>(r) * cols;
    if (ssd)
      decode_ssd_row(row, p, image_width_px, image_height_px, out);
    else
      decode_yolo_row(row, cols, p, sx, sy, image_width_px, image_height_px, out);
  }
  return out;
}

std::vector<Detection> suppress_overlaps(std::vector<Detection> detections,
                                         const OnnxDetectorParams& p) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<Detection> kept;
  for (const Detection& d : detections) {
    if (static_cast<int>(kept.size()) >= p.max_detections) break;
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const Detection& k) {
      return k.vessel_class == d.vessel_class && intersection_over_union(k.box, d.box) > p.nms_iou;
    });
    if (!overlaps) kept.push_back(d);
  }
  return kept;
}

struct OnnxDetector::Network {
  cv::dnn::Net net;
  cv::Mat blob;
  std::vector<cv::Mat> outputs;
};

OnnxDetector::OnnxDetector(OnnxDetectorParams params)
    : params_(std::move(params)), net_(std::make_unique<Network>()) {
  validate(params_);
  try {
    net_->net = cv::dnn::readNetFromONNX(params_.model_path);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("onnx detector: cannot load '" + params_.model_path +
                             "': " + e.what());
  }
  if (net_->net.empty())
    throw std::runtime_error("onnx detector: '" + params_.model_path + "' holds no network");
  net_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

OnnxDetector::~OnnxDetector() = default;

void OnnxDetector::detect(const DetectorInput& input, DetectorOutput& out) {
  out.detections.clear();
  out.labels.clear();  // boxes only
  const camera::Frame& f = input.frame;
  if (f.rgb.size() != std::size_t(f.width()) * std::size_t(f.height()) * 3u) return;
  // blobFromImage takes the mean in the network's channel order (it swaps it with the image).
  const cv::Mat rgb(f.height(), f.width(), CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  const cv::Scalar mean = params_.bgr_input
                              ? cv::Scalar(params_.mean_b, params_.mean_g, params_.mean_r)
                              : cv::Scalar(params_.mean_r, params_.mean_g, params_.mean_b);
  cv::dnn::blobFromImage(rgb, net_->blob, params_.scale,
                         cv::Size(params_.input_width_px, params_.input_height_px), mean,
                         params_.bgr_input, false, CV_32F);
  net_->net.setInput(net_->blob);
  net_->net.forward(net_->outputs);
  if (net_->outputs.empty()) return;
  const cv::Mat& o = net_->outputs.front();
  if (!o.isContinuous() || o.type() != CV_32F || o.dims < 2)
    throw std::runtime_error("onnx detector: the output is not a float tensor");
  const int cols = o.size[o.dims - 1];
  const int rows = static_cast<int>(o.total()) / std::max(cols, 1);
  std::vector<Detection> found = suppress_overlaps(
      decode_detections(o.ptr<float>(), rows, cols, params_, f.width(), f.height()), params_);
  for (Detection& d : found) d.pixel_count = depth_pixels_in(input.depth, d.box);
  out.detections = std::move(found);
}

std::unique_ptr<Detector> make_detector(const AboveWaterDetectorParams& above_water,
                                        const OnnxDetectorParams& onnx) {
  if (onnx.enabled) return std::make_unique<OnnxDetector>(onnx);
  return std::make_unique<AboveWaterDetector>(above_water);
}

}  // namespace helmsman::perception

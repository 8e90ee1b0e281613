#pragma once
// A learned detector behind the Detector interface: an ONNX object detector run by
// OpenCV's DNN module. It gives boxes only (no pixel mask); the pipeline then takes the
// depth pixels in each box that stand above the water as the object's cloud.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "helmsman/perception/detector.hpp"

namespace helmsman::perception {

// How the network's output tensor is laid out; the two layouts most exported detectors use.
enum class OnnxOutputLayout : std::uint8_t {
  // [1, N, 5 + C] rows of centre x, centre y, width, height (input pixels), objectness,
  // C class scores (YOLOv5 and its exports); score = objectness * best class score.
  kYoloV5,
  // [1, 1, N, 7] rows of image id, label, score, x_min, y_min, x_max, y_max (0..1 of the
  // image): the SSD DetectionOutput layout (OpenCV's and TensorFlow's SSD exports).
  kSsd,
};

const char* to_string(OnnxOutputLayout l);

struct OnnxDetectorParams {
  bool enabled = false;    // false: the weight-free AboveWaterDetector
  std::string model_path;  // .onnx file (resolved by the config reader)
  OnnxOutputLayout layout = OnnxOutputLayout::kYoloV5;
  int input_width_px = 640;  // the network's input size; the colour image is resized to it
  int input_height_px = 640;
  // Network input = (pixel - mean) * scale per channel, pixel 0-255.
  double scale = 1.0 / 255.0;
  double mean_r = 0.0, mean_g = 0.0, mean_b = 0.0;
  bool bgr_input = false;        // the network wants B, G, R channel order
  double score_threshold = 0.5;  // weaker detections are dropped, 0..1
  double nms_iou = 0.45;         // overlapping boxes of one class above this IoU: one kept
  // The class of each network label (YOLOv5: class index; SSD: label id, often 1-based
  // with 0 = background). Labels beyond the list, or mapped to kUnknown, stay unknown
  // (the shape classifier may still class them).
  std::vector<VesselClass> class_of_label;
  int max_detections = 64;  // the highest-scoring ones are kept, count
};

// Throws std::invalid_argument for out-of-range sizes, thresholds or scale.
void validate(const OnnxDetectorParams& p);

// Decodes one output tensor into full-resolution boxes before non-maximum suppression.
// `data` holds rows x cols floats (the layout's row width: 5 + C or 7); sizes of the
// network input and of the image let boxes be scaled back.
std::vector<Detection> decode_detections(const float* data, int rows, int cols,
                                         const OnnxDetectorParams& p, int image_width_px,
                                         int image_height_px);

// Keeps, per class, the highest-scoring box of each overlapping group (IoU above nms_iou),
// at most max_detections in all, by descending score.
std::vector<Detection> suppress_overlaps(std::vector<Detection> detections,
                                         const OnnxDetectorParams& p);

class OnnxDetector final : public Detector {
 public:
  // Loads the network; throws std::runtime_error naming the file when it cannot.
  explicit OnnxDetector(OnnxDetectorParams params);
  ~OnnxDetector() override;
  OnnxDetector(const OnnxDetector&) = delete;
  OnnxDetector& operator=(const OnnxDetector&) = delete;

  void detect(const DetectorInput& input, DetectorOutput& out) override;

 private:
  struct Network;
  OnnxDetectorParams params_;
  std::unique_ptr<Network> net_;
};

// The detector a configuration asks for: OnnxDetector when `onnx.enabled`, otherwise
// AboveWaterDetector.
std::unique_ptr<Detector> make_detector(const AboveWaterDetectorParams& above_water,
                                        const OnnxDetectorParams& onnx);

}  // namespace helmsman::perception

#include "helmsman/perception/onnx_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "helmsman/config/reader.hpp"
#include "helmsman/perception/params_yaml.hpp"
#include "helmsman/perception/pipeline.hpp"
#include "test_scenes.hpp"

// Built by make_onnx_models.py at build time (see CMakeLists.txt).
#ifndef HELMSMAN_TEST_ONNX_DIR
#error "HELMSMAN_TEST_ONNX_DIR names the folder of the generated test models"
#endif

namespace helmsman::perception {
namespace {

const std::string kModels = HELMSMAN_TEST_ONNX_DIR;
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

OnnxDetectorParams yolo_params() {
  OnnxDetectorParams p;
  p.input_width_px = 128;
  p.input_height_px = 72;
  p.class_of_label = {VesselClass::kTugboat, VesselClass::kOffshoreVessel};
  return p;
}

OnnxDetectorParams ssd_params() {
  OnnxDetectorParams p;
  p.enabled = true;
  p.model_path = kModels + "/const_ssd.onnx";
  p.layout = OnnxOutputLayout::kSsd;
  p.input_width_px = 7;  // the model's input is 7 x 4 (see make_onnx_models.py)
  p.input_height_px = 4;
  p.class_of_label = {VesselClass::kUnknown, VesselClass::kTugboat, VesselClass::kOffshoreVessel};
  return p;
}

TEST(OnnxDecode, YoloRowsAreScaledToTheImageAndThresholded) {
  // cx, cy, w, h (input px), objectness, class 0, class 1.
  const float rows[] = {64,   36, 32, 18, 0.9f, 0.2f, 0.8f,   // offshore, score 0.72
                        10,   10, 4,  4,  0.9f, 0.3f, 0.1f,   // score 0.27: dropped
                        kNan, 10, 4,  4,  0.9f, 0.9f, 0.9f};  // non-finite: dropped
  const auto d = decode_detections(rows, 3, 7, yolo_params(), 768, 432);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].vessel_class, VesselClass::kOffshoreVessel);
  EXPECT_NEAR(d[0].score, 0.72, 1e-6);
  // 6 image pixels per input pixel both ways.
  EXPECT_EQ(d[0].box.u_min, 288);
  EXPECT_EQ(d[0].box.u_max, 480);
  EXPECT_EQ(d[0].box.v_min, 162);
  EXPECT_EQ(d[0].box.v_max, 270);
}

TEST(OnnxDecode, SsdRowsAreFractionsOfTheImageAndLabelsMapToClasses) {
  const float rows[] = {0, 2, 0.6f, 0.25f, 0.5f, 0.75f, 1.2f,   // clamped at the bottom
                        0, 7, 0.9f, 0.0f,  0.0f, 0.1f,  0.1f};  // label beyond the list
  const auto d = decode_detections(rows, 2, 7, ssd_params(), 800, 400);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].vessel_class, VesselClass::kOffshoreVessel);
  EXPECT_EQ(d[0].box.u_min, 200);
  EXPECT_EQ(d[0].box.u_max, 600);
  EXPECT_EQ(d[0].box.v_min, 200);
  EXPECT_EQ(d[0].box.v_max, 400);
  EXPECT_EQ(d[1].vessel_class, VesselClass::kUnknown);
}

TEST(OnnxDecode, RowsOfTheWrongWidthAreAnErrorNotAGuess) {
  const float rows[6] = {};
  EXPECT_THROW(decode_detections(rows, 1, 6, ssd_params(), 100, 100), std::runtime_error);
  EXPECT_THROW(decode_detections(rows, 1, 4, yolo_params(), 100, 100), std::runtime_error);
}

TEST(OnnxDecode, OverlapsOfOneClassKeepTheBestAndOtherClassesStay) {
  Detection a, b, c, far;
  a.box = {0, 0, 100, 100};
  a.score = 0.6;
  b.box = {10, 10, 110, 110};  // IoU 0.68 with a
  b.score = 0.9;
  c = a;
  c.vessel_class = VesselClass::kTugboat;
  far.box = {300, 300, 320, 320};
  far.score = 0.5;
  OnnxDetectorParams p;
  auto kept = suppress_overlaps({a, b, c, far}, p);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.9);  // b, then the tug c, then far
  EXPECT_EQ(kept[1].vessel_class, VesselClass::kTugboat);
  p.max_detections = 1;
  EXPECT_EQ(suppress_overlaps({a, b, c, far}, p).size(), 1u);
}

TEST(OnnxDetector, LoadsAnSsdModelAndReturnsItsBoxes) {
  const camera::Frame f = test::render_scene({});
  PerceptionPipeline pipeline(PerceptionParams{}, std::make_unique<OnnxDetector>(ssd_params()),
                              std::make_unique<ProfileFitBearingEstimator>(ProfileFitParams{}));
  pipeline.process_depth(f);
  pipeline.fit_water(f);
  const DetectorOutput& out = pipeline.detect(f);
  // Rows 1 and 2 of the model; row 3 is below the threshold, row 4 overlaps row 1.
  ASSERT_EQ(out.detections.size(), 2u);
  EXPECT_TRUE(out.labels.empty());
  const Detection& tug = out.detections[0];
  EXPECT_EQ(tug.vessel_class, VesselClass::kTugboat);
  EXPECT_NEAR(tug.score, 0.9, 1e-6);
  EXPECT_NEAR(tug.box.u_min, 0.10 * f.width(), 1.0);
  EXPECT_NEAR(tug.box.v_max, 0.60 * f.height(), 1.0);
  EXPECT_GT(tug.pixel_count, 0);
  EXPECT_EQ(out.detections[1].vessel_class, VesselClass::kOffshoreVessel);
}

TEST(OnnxDetector, AGridModelFindsTheRedTugAndThePipelinePlacesIt) {
  const camera::Scene scene = test::one_body(camera::BodyClass::kTugboat, 3.0, 0.3, 0.4);
  const camera::Frame f = test::render_scene(scene);
  PerceptionParams params;
  params.learned_detector = yolo_params();
  params.learned_detector.enabled = true;
  params.learned_detector.model_path = kModels + "/grid_yolov5.onnx";
  PerceptionPipeline pipeline(params);
  const auto& estimates = pipeline.observe(f);
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_EQ(estimates[0].vessel_class, VesselClass::kTugboat);
  EXPECT_NEAR(estimates[0].position_ne_m.x(), 3.0, 0.25);
  EXPECT_NEAR(estimates[0].position_ne_m.y(), 0.3, 0.25);
  // Open water: nothing red, nothing found.
  EXPECT_TRUE(pipeline.observe(test::render_scene({})).empty());
}

TEST(OnnxDetector, AMissingOrCorruptModelIsAClearErrorNamingTheFile) {
  OnnxDetectorParams p = ssd_params();
  p.model_path = kModels + "/none.onnx";
  try {
    OnnxDetector d(p);
    FAIL() << "loaded a missing model";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("none.onnx"), std::string::npos) << e.what();
  }
  p.model_path = kModels + "/corrupt.onnx";
  std::ofstream(p.model_path) << "not a protobuf";
  EXPECT_THROW(OnnxDetector{p}, std::runtime_error);
  p.model_path.clear();
  EXPECT_THROW(OnnxDetector{p}, std::invalid_argument);
}

TEST(OnnxDetector, ConfigNamesTheModelTheLayoutAndTheLabelClasses) {
  const std::string yaml = "learned_detector:\n  enabled: true\n  model: " + kModels +
                           "/const_ssd.onnx\n  layout: ssd\n  label_classes: unknown, tugboat\n";
  const PerceptionParams p =
      read_perception_params(config::Reader::from_string(yaml, "perception.yaml"));
  EXPECT_TRUE(p.learned_detector.enabled);
  EXPECT_EQ(p.learned_detector.layout, OnnxOutputLayout::kSsd);
  ASSERT_EQ(p.learned_detector.class_of_label.size(), 2u);
  EXPECT_EQ(p.learned_detector.class_of_label[1], VesselClass::kTugboat);
  const auto rejected = [](const std::string& text) {
    EXPECT_THROW(read_perception_params(config::Reader::from_string(text, "perception.yaml")),
                 config::ConfigError)
        << text;
  };
  rejected("learned_detector:\n  label_classes: tug\n");
  rejected("learned_detector:\n  layout: yolov9\n");
  rejected("learned_detector:\n  enabled: true\n  model: " + kModels + "/none.onnx\n");
  rejected("learned_detector:\n  enabled: true\n");
  rejected("learned_detector:\n  nms_iou: 1.5\n");
}

}  // namespace
}  // namespace helmsman::perception

#pragma once
// Stage 1: vessel detection on an aligned RGB-D frame, behind an interface so a learned
// detector can replace the default weight-free one.

#include <memory>
#include <vector>

#include "helmsman/camera/frame.hpp"
#include "helmsman/perception/depth_processing.hpp"
#include "helmsman/perception/types.hpp"
#include "helmsman/perception/water_plane.hpp"

namespace helmsman::perception {

struct Detection {
  ImageBox box;  // full-resolution pixels
  VesselClass vessel_class = VesselClass::kUnknown;
  double score = 0.0;   // 0..1
  int label = -1;       // id in DetectorOutput::labels, -1 = box only (no pixel mask)
  int pixel_count = 0;  // processed-depth pixels of the object, count
};

struct DetectorOutput {
  std::vector<Detection> detections;
  // Per processed-depth pixel: the Detection::label it belongs to, -1 = none. May be
  // empty for a detector that gives boxes only.
  std::vector<int> labels;
};

struct DetectorInput {
  const camera::Frame& frame;  // colour at full resolution
  const DepthImage& depth;     // processed depth (maybe decimated)
  const WaterPlane& water;
};

class Detector {
 public:
  virtual ~Detector() = default;
  // Replaces out's contents, reusing its buffers.
  virtual void detect(const DetectorInput& input, DetectorOutput& out) = 0;
};

// Tells the classes apart by the hue of the hull's chromaticity r/(r+g+b), g/(r+g+b)
// about grey, which neither shading nor haze changes; the paint comes from the class
// table. Every hull-side pixel votes.
struct ColourClassifierParams {
  double hull_band_max_height_m = 0.08;  // pixels below this height are hull side, m
  double min_saturation = 0.06;          // greyer pixels vote for no class, chroma units
  double max_hue_difference_rad = 0.35;  // farther in hue from every class: no vote, rad
  double min_vote_fraction = 0.2;        // fewer votes for the leading class: unknown, 0..1
};

struct AboveWaterDetectorParams {
  double min_height_m = 0.03;           // pixels this far above the water stand on it, m
  double max_height_m = 5.0;            // higher: not a vessel (spray, bridge deck), m
  double link_delta_m = 0.10;           // neighbours join if their depths differ less than this
  double link_delta_per_range2 = 0.01;  // ... plus this times range squared, 1/m
  // Neighbours at the same height (a deck) join across a larger depth jump.
  double flat_link_height_m = 0.015;  // height difference of one flat surface, m
  double flat_link_max_jump_m = 0.6;  // largest depth jump along it, m
  int min_pixels = 8;                 // smaller objects are noise, processed-depth pixels
  // Morphological opening of the standing mask with a horizontal element this wide
  // (OpenCV): narrower specks are dropped; 1 = off, processed pixels.
  int open_width_px = 1;
  double min_peak_height_m = 0.05;  // an object must reach this height somewhere, m
  // Components whose image boxes touch and whose bird's-eye bounds come this close are
  // one object (a deck seen at a grazing angle breaks up row by row), m.
  double merge_gap_m = 0.10;
  // Components stacked in the same image columns (a superstructure above and behind the
  // hull face, the deck between them too flat to see) join up to this apart, m ...
  double stacked_merge_gap_m = 1.0;
  double stacked_min_column_overlap = 0.7;  // ... if this share of the narrower's columns overlap
  ColourClassifierParams colour;
  ClassTable classes;
};

// Default detector, no weights: keeps depth pixels standing above the water plane,
// groups them into connected components (8-neighbour, depth-continuous) on the processed
// depth image, joins components that are one object in the bird's-eye view, boxes each
// and classifies it by hull colour.
class AboveWaterDetector final : public Detector {
 public:
  explicit AboveWaterDetector(AboveWaterDetectorParams params);
  void detect(const DetectorInput& input, DetectorOutput& out) override;

 private:
  AboveWaterDetectorParams params_;
  std::vector<float> height_m_;  // scratch: height above water per processed pixel
  std::vector<int> parent_;      // scratch: union-find forest
};

// Class whose hull paint is nearest in hue to a chromaticity; unknown if grey or far.
VesselClass classify_by_colour(double chroma_r, double chroma_g, const ClassTable& classes,
                               const ColourClassifierParams& params);

}  // namespace helmsman::perception

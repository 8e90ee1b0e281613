#pragma once
// RGB-D frame folders, the way RGB-D data sets are exchanged: per frame NNNNNN_colour.png
// (RGB8), NNNNNN_depth.png (16-bit, millimetres, 0 = no depth) and a JSON sidecar
// NNNNNN.json (intrinsics, stamp, camera pose, file names); where the source knows it,
// ground truth too: NNNNNN_mask.png (16-bit body ids, 0 = none) and the bodies in the
// sidecar. Reading checks every file: a missing sidecar or image, an image of another size
// or type than the sidecar says, a corrupt PNG or a malformed sidecar is a FolderError.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "helmsman/camera/frame.hpp"
#include "helmsman/camera/scene.hpp"

namespace helmsman::frame_folder {

class FolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A body the synthetic camera placed, as an evaluation scores it.
struct TruthBody {
  camera::Body body;   // id (as in the mask), class, pose, dimensions; colour not kept
  bool scored = true;  // false: too occluded to score (a detection of it is no error)
};

struct FolderFrame {
  // stamp, intrinsics, pose, rgb, depth_mm (depth_scale_m 0.001); body_mask with truth
  camera::Frame frame;
  std::string camera_id = "d435i";
  std::optional<std::vector<TruthBody>> truth;
};

// Writes frame `index` into dir (created if missing) and returns the sidecar's path. Depth
// in another unit than 1 mm is converted (rounded, clamped to 65535 mm). Throws FolderError
// when a file cannot be written or a body id does not fit the 16-bit mask.
std::string write_frame(const std::string& dir, int index, const FolderFrame& f);

// The sidecars (NNNNNN.json) of dir in index order; FolderError when dir is no directory or
// holds none.
std::vector<std::string> list_frames(const std::string& dir);

// One frame from its sidecar and the images it names; with_truth false: the ground truth
// (mask, bodies) is not read nor checked (a publisher needs only the frame).
FolderFrame read_frame(const std::string& sidecar_path, bool with_truth = true);

// Every frame of dir, in order.
std::vector<FolderFrame> read_folder(const std::string& dir);

}  // namespace helmsman::frame_folder

# RGB-D frame folders: colour PNG, 16-bit depth PNG in millimetres and a JSON sidecar per
# frame (intrinsics, stamp, camera pose, ground truth where known). PNG through OpenCV's
# imgcodecs (private: the API is camera::Frame).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)

helmsman_library(frame_folder
  SOURCES src/frame_folder.cpp
  PUBLIC helmsman::camera
  PRIVATE opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json helmsman::support)
target_include_directories(helmsman_frame_folder SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

if(HELMSMAN_TESTS)
  helmsman_test(frame_folder_test SOURCES test/frame_folder_test.cpp
    LIBS helmsman::frame_folder helmsman::camera)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
# Only the components the stages use: OpenCV's core and imgproc (the detector's mask
# morphology) and dnn (the learned detector: ONNX models), PCL's segmentation (RANSAC plane, Euclidean clusters), filters (statistical
# outlier removal) and their search/kd-tree; both private, PCL only in src/cloud_stages.cpp.
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus search kdtree filters segmentation)

helmsman_library(perception
  SOURCES
    src/assignment.cpp
    src/bearing.cpp
    src/bev.cpp
    src/cloud_stages.cpp
    src/depth_processing.cpp
    src/detector.cpp
    src/onnx_detector.cpp
    src/pipeline.cpp
    src/point_cloud.cpp
    src/tracker.cpp
    src/types.cpp
    src/water_plane.cpp
    src/world.cpp
  PUBLIC helmsman::camera helmsman::support Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_dnn ${PCL_LIBRARIES})
target_include_directories(helmsman_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS}
  ${PCL_INCLUDE_DIRS})
target_compile_definitions(helmsman_perception PRIVATE ${PCL_DEFINITIONS})

# The loader of PerceptionParams (YAML, class tables from libs/scenario), apart from the
# pipeline so that the pipeline itself stays free of YAML.
add_library(helmsman_perception_config src/params_yaml.cpp)
add_library(helmsman::perception_config ALIAS helmsman_perception_config)
target_link_libraries(helmsman_perception_config
  PUBLIC helmsman::perception helmsman::config helmsman::scenario)
helmsman_warnings(helmsman_perception_config)

if(HELMSMAN_TESTS)
  helmsman_test(perception_config_test SOURCES test/params_yaml_test.cpp
    LIBS helmsman::perception_config SOURCE_DIR)
  helmsman_test(perception_test
    SOURCES test/depth_processing_test.cpp test/detector_test.cpp test/bearing_test.cpp
            test/tracker_test.cpp test/world_test.cpp test/hard_world_test.cpp
    LIBS helmsman::perception)
  # The learned detector's tests load ONNX models that the build makes with Debian's
  # python3-onnx (not a Python found first on PATH: it may lack the module).
  find_program(HELMSMAN_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  set(onnx_dir ${CMAKE_CURRENT_BINARY_DIR}/onnx_models)
  add_custom_command(
    OUTPUT ${onnx_dir}/grid_yolov5.onnx ${onnx_dir}/const_ssd.onnx
    COMMAND ${HELMSMAN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/make_onnx_models.py ${onnx_dir}
    DEPENDS test/make_onnx_models.py
    COMMENT "Building the ONNX test models")
  add_custom_target(perception_onnx_models DEPENDS ${onnx_dir}/grid_yolov5.onnx)
  helmsman_test(perception_onnx_test SOURCES test/onnx_detector_test.cpp
    LIBS helmsman::perception_config)
  add_dependencies(perception_onnx_test perception_onnx_models)
  target_compile_definitions(perception_onnx_test PRIVATE HELMSMAN_TEST_ONNX_DIR="${onnx_dir}")
endif()

helmsman_benchmark(perception_bench SOURCES bench/perception_bench.cpp
  LIBS helmsman::perception_config benchmark::benchmark_main)

find_package(Eigen3 REQUIRED NO_MODULE)

helmsman_library(camera
  SOURCES src/background.cpp src/body_mesh.cpp src/demo_scenes.cpp src/noise.cpp src/sea.cpp
    src/rasteriser.cpp src/rgbd_renderer.cpp
  PUBLIC Eigen3::Eigen)
target_include_directories(helmsman_camera PRIVATE src)

if(HELMSMAN_TESTS)
  helmsman_test(camera_test
    SOURCES test/renderer_test.cpp test/noise_test.cpp test/sea_test.cpp
    LIBS helmsman::camera)
  target_include_directories(camera_test PRIVATE src)
endif()

helmsman_benchmark(camera_bench SOURCES bench/render_bench.cpp
  LIBS helmsman::camera benchmark::benchmark_main)

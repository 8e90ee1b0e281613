find_package(Eigen3 REQUIRED NO_MODULE)

add_library(helmsman_camera
  src/background.cpp
  src/body_mesh.cpp
  src/demo_scenes.cpp
  src/noise.cpp
  src/rasteriser.cpp
  src/rgbd_renderer.cpp)
add_library(helmsman::camera ALIAS helmsman_camera)
target_include_directories(helmsman_camera PUBLIC include PRIVATE src)
target_link_libraries(helmsman_camera PUBLIC Eigen3::Eigen)
helmsman_warnings(helmsman_camera)

if(HELMSMAN_TESTS)
  helmsman_test(camera_test
    SOURCES test/renderer_test.cpp test/noise_test.cpp
    LIBS helmsman::camera)
  target_include_directories(camera_test PRIVATE src)
endif()

if(HELMSMAN_BENCHMARKS)
  add_executable(camera_bench bench/render_bench.cpp)
  target_link_libraries(camera_bench PRIVATE helmsman::camera benchmark::benchmark_main)
  helmsman_warnings(camera_bench)
endif()

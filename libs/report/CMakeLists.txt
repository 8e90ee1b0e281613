# The run report (pure: no DDS): the run folder's strict reader and writer, a small SVG
# plotting layer and the report's figures and HTML page.
add_library(helmsman_report src/csv.cpp src/run_folder_read.cpp src/run_folder_write.cpp
  src/svg.cpp src/obstacle_tracks.cpp src/xy_figure.cpp src/time_figures.cpp
  src/tracks_figure.cpp src/html.cpp)
add_library(helmsman::report ALIAS helmsman_report)
target_include_directories(helmsman_report PUBLIC include)
target_link_libraries(helmsman_report PUBLIC nlohmann_json::nlohmann_json)
helmsman_warnings(helmsman_report)

if(HELMSMAN_TESTS)
  helmsman_test(report_test SOURCES test/report_test.cpp LIBS helmsman::report)
endif()

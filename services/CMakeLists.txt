# One executable per service, each a thin node over the pure libraries.
file(GLOB _service_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _service_dirs)
foreach(_dir IN LISTS _service_dirs)
  if(EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

# The project's target conventions in one place (public headers in include/, an
# executable's testable part in src/, the warning set, the command-line table check), so
# that each CMakeLists names only its sources and links.

# Defines HELMSMAN_SOURCE_DIR / HELMSMAN_BINARY_DIR (the checkout, the build tree) on
# target where the caller's parsed options <prefix>_SOURCE_DIR / <prefix>_BINARY_DIR are set.
macro(_helmsman_dir_definitions target prefix)
  foreach(_dir SOURCE_DIR BINARY_DIR)
    if(${prefix}_${_dir})
      target_compile_definitions(${target} PRIVATE HELMSMAN_${_dir}="${PROJECT_${_dir}}")
    endif()
  endforeach()
endmacro()

# helmsman_library(name SOURCES ... [PUBLIC libs...] [PRIVATE libs...]): the library
# helmsman_<name>, alias helmsman::<name>, its public headers in include/.
function(helmsman_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target helmsman_${name})
  add_library(${target} ${L_SOURCES})
  add_library(helmsman::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC include)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
  helmsman_warnings(${target})
endfunction()

# helmsman_core(target SOURCES ... LIBS ...): the static library of an executable's
# testable part, headers in src/; the executable and its unit test link it.
function(helmsman_core target)
  cmake_parse_arguments(C "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${target} STATIC ${C_SOURCES})
  target_include_directories(${target} PUBLIC src)
  target_link_libraries(${target} PUBLIC ${C_LIBS})
  helmsman_warnings(${target})
endfunction()

# helmsman_executable(exe SOURCES ... [LIBS ...] [SOURCE_DIR] [BINARY_DIR] [CLI args...]):
#   SOURCE_DIR / BINARY_DIR: define HELMSMAN_SOURCE_DIR / HELMSMAN_BINARY_DIR;
#   CLI: the arguments of helmsman_cli_check (cmake/Cli.cmake), required for helmsman-*.
function(helmsman_executable exe)
  cmake_parse_arguments(E "SOURCE_DIR;BINARY_DIR" "" "SOURCES;LIBS;CLI" ${ARGN})
  add_executable(${exe} ${E_SOURCES})
  target_link_libraries(${exe} PRIVATE ${E_LIBS})
  _helmsman_dir_definitions(${exe} E)
  helmsman_warnings(${exe})
  if(E_CLI)
    helmsman_cli_check(${exe} ${E_CLI})
  endif()
endfunction()

# helmsman_benchmark(name SOURCES ... LIBS ... [SOURCE_DIR]): a Google Benchmark
# executable (helmsman_executable), built only with HELMSMAN_BENCHMARKS.
function(helmsman_benchmark name)
  if(HELMSMAN_BENCHMARKS)
    helmsman_executable(${name} ${ARGN})
  endif()
endfunction()

# helmsman_service(name CORE_SOURCES ... CORE_LIBS ... SOURCES ...): the thin DDS node
# helmsman-<name> on libs/node over its core library helmsman_<name>_service (namespace
# helmsman::<name>_service); it finds shipped files through HELMSMAN_SOURCE_DIR and takes
# the node's flags (--domain in the CLI table).
function(helmsman_service name)
  cmake_parse_arguments(S "" "" "CORE_SOURCES;CORE_LIBS;SOURCES" ${ARGN})
  set(core helmsman_${name}_service)
  helmsman_core(${core} SOURCES ${S_CORE_SOURCES} LIBS ${S_CORE_LIBS})
  helmsman_executable(helmsman-${name} SOURCES ${S_SOURCES} LIBS ${core} helmsman::node
    SOURCE_DIR CLI VALUE --domain abc)
endfunction()

# helmsman_fuzz(name LIBS ...): the libFuzzer target <name>_fuzz from fuzz/<name>_fuzz.cpp
# (preset fuzz, clang) and its ctest fuzz.<name> (label fuzz): $HELMSMAN_FUZZ_SECONDS
# (default 20) from the seeds in fuzz/corpus/<name>. New inputs go to the build tree, never
# into the committed seeds.
function(helmsman_fuzz name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name}_fuzz fuzz/${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${F_LIBS})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  helmsman_warnings(${name}_fuzz)
  set(found ${CMAKE_CURRENT_BINARY_DIR}/fuzz_found/${name})
  add_test(NAME fuzz.${name} COMMAND sh -c "mkdir -p '${found}' && exec \"$0\" \
    -max_total_time=\${HELMSMAN_FUZZ_SECONDS:-20} -seed=1 \
    -print_final_stats=1 '${found}' '${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name}'"
    $<TARGET_FILE:${name}_fuzz>)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

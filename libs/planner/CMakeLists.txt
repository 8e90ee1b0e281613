# MILP path planner core (pure: no DDS, no clock). COIN-OR CBC 2.10 through its C++ API.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
pkg_check_modules(OSICLP REQUIRED IMPORTED_TARGET osi-clp)
pkg_check_modules(COINUTILS REQUIRED IMPORTED_TARGET coinutils)
find_package(Threads REQUIRED)
# GLPK (libglpk-dev) is the independent solver of the cross-check test only.
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)

helmsman_library(planner
  SOURCES
    src/cbc_solve.cpp
    src/colregs.cpp
    src/evasive.cpp
    src/face_descent.cpp
    src/formulation.cpp
    src/geometric_seed.cpp
    src/linear_model.cpp
    src/milp_planner.cpp
    src/params_yaml.cpp
    src/pass_search.cpp
    src/path_checker.cpp
    src/problem.cpp
    src/random_layouts.cpp
    src/reference_problems.cpp
    src/receding_planner.cpp
    src/refine.cpp
    src/validation.cpp
  PUBLIC helmsman::config helmsman::geometry helmsman::support
  PRIVATE PkgConfig::CBC PkgConfig::OSICLP PkgConfig::COINUTILS Threads::Threads)
# COIN-OR headers are not warning-clean; treat them as system headers.
get_target_property(_cbc_inc PkgConfig::CBC INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(helmsman_planner SYSTEM PRIVATE ${_cbc_inc})

if(HELMSMAN_TESTS)
  helmsman_test(planner_test
    SOURCES test/path_checker_test.cpp test/milp_planner_test.cpp
            test/receding_planner_test.cpp test/params_yaml_test.cpp
            test/refine_test.cpp test/colregs_test.cpp test/evasive_test.cpp
            test/random_layouts_test.cpp
    LIBS helmsman::planner
    LABEL unit SOURCE_DIR)
  # White-box: the COLREGs test checks the lazy rounds' violation test on the model.
  target_include_directories(planner_test PRIVATE src)
  if(GLPK_INCLUDE_DIR AND GLPK_LIBRARY)
    helmsman_test(planner_cross_check_test
      SOURCES test/cross_check_test.cpp
      LIBS helmsman::planner ${GLPK_LIBRARY}
      LABEL unit)
    # White-box: the test solves the planner's own internal model.
    target_include_directories(planner_cross_check_test PRIVATE src ${GLPK_INCLUDE_DIR})
  else()
    message(WARNING "GLPK not found (apt-get install libglpk-dev): planner cross-check skipped")
  endif()
endif()

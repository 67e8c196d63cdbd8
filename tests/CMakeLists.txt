find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# lambert_add_gtest(<name> <sources...>): one GoogleTest executable linked to lambert_core,
# registered with ctest test by test. Labels: "cpu" or "gpu" (GPU tests run on lavapipe with
# the validation layer on).
function(lambert_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lambert_core lambert_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LAMBERT_BINARY="$<TARGET_FILE:lambert>"
    LAMBERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LAMBERT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  lambert_set_warnings(${name})
  add_dependencies(${name} lambert)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_library(lambert_test_support STATIC support/gpu_fixture.cpp)
target_include_directories(lambert_test_support PUBLIC .)
target_link_libraries(lambert_test_support PUBLIC lambert_core GTest::gtest)
lambert_set_warnings(lambert_test_support)

# ---- CPU tests ----
lambert_add_gtest(test_model_stack cpu test_model_stack.cpp)
lambert_add_gtest(test_normal_matrix cpu test_normal_matrix.cpp)
lambert_add_gtest(test_cli cpu test_cli.cpp)

# ---- GPU tests (lavapipe, validation layer on, zero messages required) ----
lambert_add_gtest(test_lighting gpu test_lighting.cpp)
lambert_add_gtest(test_ellipsoid gpu test_ellipsoid.cpp)
lambert_add_gtest(test_default_scene gpu test_default_scene.cpp)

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

add_library(lambert_test_support STATIC support/gpu_fixture.cpp support/cli.cpp support/process.cpp)
target_include_directories(lambert_test_support PUBLIC .)
target_compile_definitions(lambert_test_support PRIVATE LAMBERT_BINARY="$<TARGET_FILE:lambert>")
target_link_libraries(lambert_test_support PUBLIC lambert_core GTest::gtest)
lambert_set_warnings(lambert_test_support)

# ---- CPU tests ----
lambert_add_gtest(test_model_stack cpu test_model_stack.cpp)
lambert_add_gtest(test_normal_matrix cpu test_normal_matrix.cpp)
lambert_add_gtest(test_reference_camera cpu test_reference_camera.cpp)
lambert_add_gtest(test_stability cpu test_stability.cpp)
target_link_libraries(test_stability PRIVATE lambert_analysis)
lambert_add_gtest(test_stability_lighting cpu test_stability_lighting.cpp)
lambert_add_gtest(test_cli cpu test_cli.cpp)
lambert_add_gtest(test_option_suggest cpu test_option_suggest.cpp ${PROJECT_SOURCE_DIR}/src/app/option_suggest.cpp)
target_include_directories(test_option_suggest PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_option_suggest PRIVATE CLI11::CLI11)
lambert_add_gtest(test_check_shaders cpu test_check_shaders.cpp)
target_link_libraries(test_check_shaders PRIVATE lambert_shaderc)
lambert_add_gtest(test_import_gltf cpu test_import_gltf.cpp)
lambert_add_gtest(test_gltf_accessors cpu test_gltf_accessors.cpp)
lambert_add_gtest(test_import_obj cpu test_import_obj.cpp)
lambert_add_gtest(test_obj_parse cpu test_obj_parse.cpp)
lambert_add_gtest(test_optional_thread cpu test_optional_thread.cpp)
lambert_add_gtest(test_import_bad cpu test_import_bad.cpp)
lambert_add_gtest(test_scene_file cpu test_scene_file.cpp)
# The fuzzers' findings (tests/data/fuzz-regressions/), replayed through their entry point.
lambert_add_gtest(test_fuzz_regressions cpu test_fuzz_regressions.cpp ${PROJECT_SOURCE_DIR}/fuzz/harness.cpp)
target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
lambert_add_gtest(test_variant_choice cpu test_variant_choice.cpp)
lambert_add_gtest(test_term_elimination cpu test_term_elimination.cpp)
target_link_libraries(test_term_elimination PRIVATE SPIRV-Tools-opt)
lambert_add_gtest(test_procedural cpu test_procedural.cpp)
lambert_add_gtest(test_vertex_order cpu test_vertex_order.cpp)
lambert_add_gtest(test_png_encode cpu test_png_encode.cpp)
lambert_add_gtest(test_zlib_deflate cpu test_zlib_deflate.cpp)
lambert_add_gtest(test_output_name cpu test_output_name.cpp)
# Render-farm tasks: frame ranges, shards and their environment, the CPU budget (docs/farm.md).
lambert_add_gtest(test_frame_selection cpu test_frame_selection.cpp)
lambert_add_gtest(test_cpu_budget cpu test_cpu_budget.cpp)
# The goal verdicts of bench perf from made-up rows.
lambert_add_gtest(test_perf_goals cpu test_perf_goals.cpp)
target_link_libraries(test_perf_goals PRIVATE lambert_bench)
target_link_libraries(test_cpu_budget PRIVATE nlohmann_json::nlohmann_json)

# The scene files of assets/ and the docs' example against docs/scene.schema.json, with negative
# controls (tests/schema/check_scene_schema.py; Debian's python3-jsonschema, so /usr/bin/python3).
find_program(LAMBERT_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME scene_schema COMMAND ${LAMBERT_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_scene_schema.py
  ${PROJECT_SOURCE_DIR})
set_tests_properties(scene_schema PROPERTIES LABELS cpu)
# Every mutation of tests/mutation/mutations.py still applies (its text occurs once; its tests
# exist): a refactor that moves the text is caught here, not by the mutation run at the end of CI.
add_test(NAME mutation_texts COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/mutation/run.py --check)
set_tests_properties(mutation_texts PROPERTIES LABELS cpu)

# ---- GPU tests (lavapipe, validation layer on, zero messages required) ----
lambert_add_gtest(test_lighting gpu test_lighting.cpp)
lambert_add_gtest(test_lighting_model gpu test_lighting_model.cpp)
lambert_add_gtest(test_float_target gpu test_float_target.cpp)
lambert_add_gtest(test_vertex_colors gpu test_vertex_colors.cpp)
lambert_add_gtest(test_textures gpu test_textures.cpp)
lambert_add_gtest(test_texture_maps gpu test_texture_maps.cpp)
lambert_add_gtest(test_texture_coordinates gpu test_texture_coordinates.cpp)
# The textured floor of bench accuracy: its footprint reference (CPU) and the filters against it (GPU).
lambert_add_gtest(test_texture_footprint cpu test_texture_footprint.cpp)
target_link_libraries(test_texture_footprint PRIVATE lambert_bench)
lambert_add_gtest(test_texture_filters gpu test_texture_filters.cpp)
target_link_libraries(test_texture_filters PRIVATE lambert_bench)
lambert_add_gtest(test_obj_textures gpu test_obj_textures.cpp)
lambert_add_gtest(test_import_textures cpu test_import_textures.cpp)
lambert_add_gtest(test_import_obj_textures cpu test_import_obj_textures.cpp)
lambert_add_gtest(test_ellipsoid gpu test_ellipsoid.cpp)
lambert_add_gtest(test_default_scene gpu test_default_scene.cpp)
lambert_add_gtest(test_variants gpu test_variants.cpp)
# `lambert bench accuracy --quick` end to end (one test; the bench itself is a program, not a test).
lambert_add_gtest(test_bench_accuracy gpu test_bench_accuracy.cpp)
# `lambert bench perf --quick` end to end at a tiny size (likewise one test, times never asserted).
lambert_add_gtest(test_bench_perf gpu test_bench_perf.cpp)
lambert_add_gtest(test_frustum gpu test_frustum.cpp)
lambert_add_gtest(test_render_area gpu test_render_area.cpp)
lambert_add_gtest(test_take_scene gpu test_take_scene.cpp)
# Reverse-Z on the GPU: the nearer of two parallel surfaces wins where the float depths say so.
lambert_add_gtest(test_depth_precision gpu test_depth_precision.cpp)
target_link_libraries(test_depth_precision PRIVATE lambert_analysis)
lambert_add_gtest(test_closed_culling gpu test_closed_culling.cpp)
lambert_add_gtest(test_lod gpu test_lod.cpp)
lambert_add_gtest(test_bad_corpus gpu test_bad_corpus.cpp)
lambert_add_gtest(test_models gpu test_models.cpp)
lambert_add_gtest(test_extreme gpu test_extreme.cpp)
lambert_add_gtest(test_occlusion gpu test_occlusion.cpp)
lambert_add_gtest(test_extreme_lighting gpu test_extreme_lighting.cpp)
# The stability suite's lighting rows (CPU twins of the GLSL) rendered through the shader itself.
lambert_add_gtest(test_shader_twins gpu test_shader_twins.cpp)
target_link_libraries(test_shader_twins PRIVATE lambert_analysis)
lambert_add_gtest(test_capture gpu test_capture.cpp)
lambert_add_gtest(test_msaa gpu test_msaa.cpp)
lambert_add_gtest(test_camera_options gpu test_camera_options.cpp)
# The farm contract through the CLI: byte-identical frames across tasks, resume, summaries.
lambert_add_gtest(test_farm_cli gpu test_farm_cli.cpp)
target_link_libraries(test_farm_cli PRIVATE nlohmann_json::nlohmann_json)
# Batches: several inputs in one render, against separate runs; the renderer's pipeline cache.
lambert_add_gtest(test_batch gpu test_batch.cpp)
# Reference images: the metric, render --ref, lambert diff, the image readers on broken files.
lambert_add_gtest(test_reference_images gpu test_reference_images.cpp)
target_link_libraries(test_reference_images PRIVATE PNG::PNG)
# A project that uses lambert render --ref as the image check of its CI (tests/reference_ci).
add_test(NAME reference_ci COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reference_ci/run.sh $<TARGET_FILE:lambert>
                                   ${CMAKE_CURRENT_BINARY_DIR}/reference_ci)
set_tests_properties(reference_ci PROPERTIES LABELS gpu TIMEOUT 120)
# Output formats through the CLI, read back with libpng and OpenEXR themselves.
lambert_add_gtest(test_output_formats gpu test_output_formats.cpp)
target_link_libraries(test_output_formats PRIVATE PNG::PNG OpenEXR::OpenEXR)
# --normal-channels through the CLI against face normals and an analytic ray cast (OpenEXR's reader).
lambert_add_gtest(test_normal_channels gpu test_normal_channels.cpp)
target_link_libraries(test_normal_channels PRIVATE OpenEXR::OpenEXR)
lambert_add_gtest(test_feedback gpu test_feedback.cpp)
# Positive controls: rules broken on purpose must be reported (proves the layer is really on).
lambert_add_gtest(test_validation_control gpu test_validation_control.cpp)
lambert_add_gtest(test_driver_choice gpu test_driver_choice.cpp)
lambert_add_gtest(test_page_population gpu test_page_population.cpp)
# Faults and limits through the CLI (Ctrl-C, unwritable outputs, huge inputs) and determinism.
lambert_add_gtest(test_faults gpu test_faults.cpp)
# Untrusted models: confinement of the files they name, no leaks through messages.
lambert_add_gtest(test_confinement gpu test_confinement.cpp)
# ... and budgets: amplification refused before the work, peak memory measured.
lambert_add_gtest(test_budgets gpu test_budgets.cpp)
# ... and runs: prompt exit on signals and --timeout, a FIFO race, atomic outputs.
lambert_add_gtest(test_hostile_runs gpu test_hostile_runs.cpp)
# Every documented failure class through the CLI: its own exit code, never 1.
lambert_add_gtest(test_exit_codes gpu test_exit_codes.cpp)
# The library API (src/lambert/lambert.hpp) against the CLI's pixels.
lambert_add_gtest(test_headless gpu test_headless.cpp)

# ---- the OpenGL fixed-function reference (Mesa through OSMesa, Debian libosmesa6-dev): the GL
# harness checked against the double-precision model (cpu), and lambert's per-vertex mode against
# it pixel by pixel (gpu). cmake/install-deps.sh installs OSMesa, so CI always builds these.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  add_library(lambert_gl_reference STATIC support/gl_fixed_function.cpp)
  target_include_directories(lambert_gl_reference PUBLIC .)
  target_link_libraries(lambert_gl_reference PUBLIC lambert_core PRIVATE PkgConfig::OSMESA)
  lambert_set_warnings(lambert_gl_reference)
  lambert_add_gtest(test_gl_reference cpu test_gl_reference.cpp)
  target_link_libraries(test_gl_reference PRIVATE lambert_gl_reference)
  lambert_add_gtest(test_gl_compare gpu test_gl_compare.cpp)
  target_link_libraries(test_gl_compare PRIVATE lambert_gl_reference)
else()
  message(STATUS "OSMesa not found (pkg-config osmesa; Debian: libosmesa6-dev): the OpenGL fixed-function "
                 "reference tests test_gl_reference and test_gl_compare are not built")
endif()

# ---- install: `cmake --install` to a temporary prefix, the installed binary run from another
# folder, and a consumer project built against the installed package (label "install"). Not in
# sanitizer builds: the installed static libraries would need the sanitizer runtime and its
# suppressions in the consumer too, and the facade runs under the sanitizers in test_headless.
if(NOT LAMBERT_SANITIZE)
  add_subdirectory(install)
endif()

# ---- viewer tests: under a virtual X server (xvfb-run picks a free display) ----
if(LAMBERT_VIEWER)
  add_executable(test_viewer test_viewer.cpp)
  target_link_libraries(test_viewer PRIVATE lambert_core lambert_test_support GTest::gtest_main)
  target_compile_definitions(test_viewer PRIVATE LAMBERT_BINARY="$<TARGET_FILE:lambert>"
    LAMBERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  lambert_set_warnings(test_viewer)
  add_dependencies(test_viewer lambert)
  find_program(XVFB_RUN xvfb-run REQUIRED)
  add_test(NAME viewer_under_xvfb COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_viewer>)
  set_tests_properties(viewer_under_xvfb PROPERTIES LABELS gpu TIMEOUT 300)
endif()

# ---- farm: lambert as the tasks of real schedulers (label "farm", docs/farm.md). GNU parallel over
# --shard I/N and a simulated Kubernetes Indexed Job; a private single-node Slurm (slurm-wlm, munge;
# needs root, as CI is) running a job array, with a cancelled and requeued task. Each starts what
# it needs and fails, never skips, when a scheduler or daemon cannot start. And lavapipe's threads
# in a cgroup with a one-CPU quota (root, a writable cgroup file system).
add_test(NAME farm_cpu_quota COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/cpu_quota_test.sh $<TARGET_FILE:lambert>)
add_test(NAME farm_gnu_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/parallel_test.sh $<TARGET_FILE:lambert>)
add_test(NAME farm_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/slurm_test.sh $<TARGET_FILE:lambert>)
set_tests_properties(farm_cpu_quota farm_gnu_parallel farm_slurm PROPERTIES LABELS farm TIMEOUT 300)

cmake_minimum_required(VERSION 3.20)
project(lambert VERSION 0.1.0 LANGUAGES CXX)

# Options. Defaults build what the README's commands need.
option(LAMBERT_WERROR   "Treat compiler warnings as errors (CI turns this on)" OFF)
option(LAMBERT_TESTS    "Build the GoogleTest suites" ON)
option(LAMBERT_VIEWER   "Build `lambert view` (needs GLFW); OFF gives a headless-only build" ON)
set(LAMBERT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(LAMBERT_FUZZ     "Build only the libFuzzer targets in fuzz/ (needs clang; no Vulkan)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A fuzzing build is the input loaders and their libFuzzer targets, nothing else.
if(LAMBERT_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# Every dependency comes from Debian packages (cmake/install-deps.sh installs them).
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glm CONFIG REQUIRED)
find_package(PNG REQUIRED)                   # reading PNGs (tests, the viewer's screenshot check)
find_package(JPEG REQUIRED)                  # libjpeg62-turbo-dev: JPEG textures (libjpeg-turbo)
find_package(ZLIB REQUIRED)                  # crc32 for the PNG chunks we write
find_package(PkgConfig REQUIRED)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)  # libisal-dev: igzip, the PNG writer's deflate
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)        # libtinygltf (compiled, Debian)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)  # libmeshoptimizer-dev: vertex-cache order at upload
find_package(OpenEXR CONFIG REQUIRED)        # libopenexr-dev: .exr output and `lambert diff` of .exr files

include(GNUInstallDirs)  # install folders (cmake/Install.cmake), the data path of cmake/BuildInfo.cmake
include(cmake/Warnings.cmake)
include(cmake/Shaders.cmake)
include(cmake/BuildInfo.cmake)

# ---- shaders: compiled to SPIR-V at build time and embedded in the binary ----
# The one table of shader modules. A module is lit.vert or lit.frag compiled with the defines
# that change its interface (shaders/interface.glsl): the normal source and where the model is
# evaluated (the presets below), whether the fragment stage receives the position (WORLD_POS),
# whether materials come from the Materials buffer (MATERIALS), whether a vertex-colour
# stream tints them (VERTEX_COLOR) and whether a base colour texture does (TEXTURE); and, only
# for runs that write normal channels, whether the fragment stage writes its shading normal too
# (NORMAL_OUT). Everything else a scene may
# or may not use (each lighting term, each light kind) is a specialization constant of these
# modules. The renderer, check-shaders and the tests find modules in this table by their
# defines (src/render/shader_modules.cpp), never by a list of their own.
set(vertex_presets   "ambient:LIGHTING=0" "rigid:LIGHTING=1" "full:LIGHTING=2" "shader_inverse:LIGHTING=3")
set(fragment_presets "ambient:LIGHTING=0" "diffuse:LIGHTING=1")
set(shader_modules "")
# Every combination of optional module features, each given as SUFFIX=DEFINE: a list of
# "SUFFIX:DEFINES" entries ("-" for none), the suffixes in the order the features are given
# (rigid_vert_pos_mat_col_tex) and the defines as ",DEFINE=1" each. A new feature is one more
# argument here, not one more loop.
function(lambert_feature_combinations out)
  set(combos "-:-")
  foreach(feature IN LISTS ARGN)
    string(REPLACE "=" ";" kv "${feature}")
    list(GET kv 0 suffix)
    list(GET kv 1 define)
    set(next "")
    foreach(combo IN LISTS combos)
      string(REPLACE ":" ";" parts "${combo}")
      list(GET parts 0 s)
      list(GET parts 1 d)
      if(s STREQUAL "-")
        set(s "")
      endif()
      if(d STREQUAL "-")
        set(d "")
      endif()
      list(APPEND next "${combo}" "${s}_${suffix}:${d},${define}=1")
    endforeach()
    set(combos ${next})
  endforeach()
  set(${out} ${combos} PARENT_SCOPE)
endfunction()
# One entry's suffix and defines, "-" read as none.
macro(lambert_split_combination combo suffix_var defines_var)
  string(REPLACE ":" ";" _parts "${combo}")
  list(GET _parts 0 ${suffix_var})
  list(GET _parts 1 ${defines_var})
  if(${suffix_var} STREQUAL "-")
    set(${suffix_var} "")
  endif()
  if(${defines_var} STREQUAL "-")
    set(${defines_var} "")
  endif()
endmacro()

lambert_feature_combinations(lit_features pos=WORLD_POS mat=MATERIALS col=VERTEX_COLOR tex=TEXTURE)
# The other texture maps (emission, specular, ambient) change only the fragment stage per fragment
# and both stages per vertex. Each multiplies a colour that only the Materials buffer holds and is
# read at the base texture's coordinates, so they exist only with MATERIALS and TEXTURE; the
# specular map only where there is a normal (not the ambient preset). The first entry, no map,
# is the module above.
lambert_feature_combinations(map_features emi=EMISSION_MAP spe=SPECULAR_MAP amb=AMBIENT_MAP)
list(REMOVE_AT map_features 0)
# Appends to shader_modules the map variants of module `name` (its defines `defs`).
macro(lambert_add_map_modules name stage source defs allow_specular)
  if("${defs}" MATCHES "MATERIALS=1" AND "${defs}" MATCHES "TEXTURE=1")
    foreach(_map IN LISTS map_features)
      lambert_split_combination("${_map}" _msuffix _mdefs)
      if(NOT ${allow_specular} AND "${_mdefs}" MATCHES "SPECULAR_MAP")
        continue()
      endif()
      list(APPEND shader_modules ${name}${_msuffix} ${stage} ${source} ${defs}${_mdefs})
    endforeach()
  endif()
endmacro()
foreach(stage vert frag)
  if(stage STREQUAL "vert")
    set(presets ${vertex_presets})
  else()
    set(presets ${fragment_presets})
  endif()
  foreach(preset IN LISTS presets)
    string(REPLACE ":" ";" parts "${preset}")
    list(GET parts 0 pname)
    list(GET parts 1 pdefines)
    foreach(combo IN LISTS lit_features)
      lambert_split_combination("${combo}" suffix fdefs)
      set(name "${pname}_${stage}${suffix}")
      set(defs "${pdefines}${fdefs}")
      list(APPEND shader_modules ${name} ${stage} shaders/lit.${stage} ${defs})
      set(normals ON)
      if(pname STREQUAL "ambient")
        set(normals OFF)
      endif()
      if(stage STREQUAL "frag")
        lambert_add_map_modules(${name} frag shaders/lit.frag "${defs}" normals)
      endif()
      # The normal output (NORMAL_OUT): a fragment module with a normal to write; the
      # per-fragment vertex modules pass the normal on already.
      if(stage STREQUAL "frag" AND normals)
        list(APPEND shader_modules ${name}_nrm ${stage} shaders/lit.${stage} ${defs},NORMAL_OUT=1)
        lambert_add_map_modules(${name}_nrm frag shaders/lit.frag "${defs},NORMAL_OUT=1" normals)
      endif()
    endforeach()
  endforeach()
endforeach()
# Per-vertex (Gouraud): the vertex stage shades, so there is no position to pass on, and it
# applies the vertex colour itself; a texture is read by the fragment stage.
lambert_feature_combinations(gouraud_features mat=MATERIALS col=VERTEX_COLOR tex=TEXTURE)
foreach(combo IN LISTS gouraud_features)
  lambert_split_combination("${combo}" suffix fdefs)
  set(normals ON)
  list(APPEND shader_modules gouraud_vert${suffix} vert shaders/lit.vert LIGHTING=2,SHADING=1${fdefs})
  lambert_add_map_modules(gouraud_vert${suffix} vert shaders/lit.vert "LIGHTING=2,SHADING=1${fdefs}" normals)
  list(APPEND shader_modules gouraud_vert${suffix}_nrm vert shaders/lit.vert LIGHTING=2,SHADING=1${fdefs},NORMAL_OUT=1)
  lambert_add_map_modules(gouraud_vert${suffix}_nrm vert shaders/lit.vert "LIGHTING=2,SHADING=1${fdefs},NORMAL_OUT=1" normals)
endforeach()
# The Gouraud fragment stage reads no material: its map modules go with TEXTURE alone.
list(APPEND shader_modules gouraud_frag frag shaders/lit.frag LIGHTING=2,SHADING=1)
list(APPEND shader_modules gouraud_frag_tex frag shaders/lit.frag LIGHTING=2,SHADING=1,TEXTURE=1)
list(APPEND shader_modules gouraud_frag_nrm frag shaders/lit.frag LIGHTING=2,SHADING=1,NORMAL_OUT=1)
list(APPEND shader_modules gouraud_frag_tex_nrm frag shaders/lit.frag LIGHTING=2,SHADING=1,TEXTURE=1,NORMAL_OUT=1)
foreach(_map IN LISTS map_features)
  lambert_split_combination("${_map}" msuffix mdefs)
  list(APPEND shader_modules gouraud_frag_tex${msuffix} frag shaders/lit.frag LIGHTING=2,SHADING=1,TEXTURE=1${mdefs})
  list(APPEND shader_modules gouraud_frag_tex_nrm${msuffix} frag shaders/lit.frag LIGHTING=2,SHADING=1,TEXTURE=1,NORMAL_OUT=1${mdefs})
endforeach()
lambert_add_shader_library(lambert_shaders
  INCLUDES shaders/lighting.glsl shaders/interface.glsl
  VARIANTS ${shader_modules})

# ---- core library: everything but main(), shared by the CLI and the tests ----
add_library(lambert_core STATIC
  src/math/model_stack.cpp
  src/math/normal_matrix.cpp
  src/math/camera.cpp
  src/math/reference.cpp
  src/math/raycast.cpp
  src/math/reference_camera.cpp
  src/vk/barrier.cpp
  src/vk/check.cpp
  src/vk/commands.cpp
  src/vk/context.cpp
  src/vk/driver_choice.cpp
  src/vk/memory.cpp
  src/vk/pipeline.cpp
  src/io/atomic_file.cpp
  src/io/standard_output.cpp
  src/io/open_beneath.cpp
  src/io/huge_pages.cpp
  src/io/pages_ahead.cpp
  src/scene/input_error.cpp
  src/scene/input_files.cpp
  src/scene/limits.cpp
  src/scene/procedural.cpp
  src/scene/default_scene.cpp
  src/scene/draw_list.cpp
  src/scene/mesh_tools.cpp
  src/scene/mesh_shape.cpp
  src/scene/mesh_lod.cpp
  src/scene/gltf_import.cpp
  src/scene/gltf_accessors.cpp
  src/scene/gltf_classic.cpp
  src/scene/gltf_fs.cpp
  src/scene/gltf_textures.cpp
  src/scene/gltf_prescan.cpp
  src/scene/obj_import.cpp
  src/scene/obj_parse_compare.cpp
  src/scene/obj_parse_fast.cpp
  src/scene/mtl_maps.cpp
  src/scene/obj_textures.cpp
  src/scene/obj_parse_reference.cpp
  src/scene/model_import.cpp
  src/scene/json_reader.cpp
  src/scene/bounds.cpp
  src/scene/camera_request.cpp
  src/scene/default_light.cpp
  src/scene/scene_file.cpp
  src/scene/scene_source.cpp
  src/render/variant.cpp
  src/render/shader_features.cpp
  src/render/gpu_mesh.cpp
  src/render/gpu_textures.cpp
  src/render/mesh_layout.cpp
  src/render/draw_constants.cpp
  src/render/renderer.cpp
  src/render/frame_images.cpp
  src/render/frame_loop.cpp
  src/render/offscreen_target.cpp
  src/render/png_sink.cpp
  src/render/capture.cpp
  src/render/output_name.cpp
  src/farm/frame_selection.cpp
  src/farm/cpu_budget.cpp
  src/farm/task_summary.cpp
  src/render/frustum.cpp
  src/render/render_area.cpp
  src/render/empty_frame.cpp
  src/render/vertex_order.cpp
  src/image/image.cpp
  src/image/exr_check.cpp
  src/image/exr_io.cpp
  src/image/image_compare.cpp
  src/image/image_read.cpp
  src/image/png_decode.cpp
  src/image/texture_decode.cpp
  src/image/image_write.cpp
  src/image/output_format.cpp
  src/image/png_encode.cpp
  src/image/zlib_deflate.cpp
  src/image/png_io.cpp
  src/image/png_queue.cpp
  src/lambert/headless.cpp  # the library API, src/lambert/lambert.hpp
)
# Installed as lambert::core (cmake/Install.cmake), whose consumers see only lambert/lambert.hpp:
# the source tree, glm and the GLM_FORCE_* settings (which would change the consumer's own glm
# maths) are the build tree's only. What linking the static library needs stays in the interface.
target_include_directories(lambert_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lambert_core
  PUBLIC Vulkan::Vulkan $<BUILD_INTERFACE:glm::glm> lambert_shaders Threads::Threads
  PRIVATE PNG::PNG JPEG::JPEG ZLIB::ZLIB PkgConfig::ISAL $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> TinyGLTF::TinyGLTF
          tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer OpenEXR::OpenEXR)
target_compile_definitions(lambert_core PUBLIC
  $<BUILD_INTERFACE:GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL>)
# The fast OBJ parser repeats tinyobjloader's number arithmetic; no fused multiply-add may change
# its roundings (scene/obj_parse.hpp).
set_source_files_properties(src/scene/obj_parse_fast.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_source_files_properties(src/lambert/headless.cpp PROPERTIES COMPILE_DEFINITIONS LAMBERT_VERSION="${PROJECT_VERSION}")
lambert_set_warnings(lambert_core)

# ---- analysis: the normal-matrix and depth comparisons of the stability suite (tests only) ----
add_library(lambert_analysis STATIC src/analysis/normal_methods.cpp src/analysis/depth_precision.cpp)
target_link_libraries(lambert_analysis PUBLIC lambert_core)
lambert_set_warnings(lambert_analysis)

# ---- shaderc: GLSL -> SPIR-V at run time (glslang), SPIR-V validation (SPIRV-Tools) and layout
# checks against the C++ structs; for `lambert check-shaders` and shader reload. A library of its
# own so that lambert_core stays free of glslang. glslang::SPIRV links SPIRV-Tools-opt by name.
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
add_library(lambert_shaderc STATIC
  src/shaderc/glsl_compiler.cpp
  src/shaderc/spirv_check.cpp
  src/shaderc/layout_check.cpp
)
target_link_libraries(lambert_shaderc
  PUBLIC lambert_core
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-static)
lambert_set_warnings(lambert_shaderc)
if(LAMBERT_SANITIZE)
  # Debian builds glslang without RTTI, and UBSan's vptr check needs the typeinfo of its classes.
  target_compile_options(lambert_shaderc PRIVATE -fno-sanitize=vptr)
endif()

# ---- bench: `lambert bench accuracy` (scenes, analytic reference, comparison, timing, report) ----
add_library(lambert_bench STATIC
  src/bench/accuracy_scenes.cpp
  src/bench/accuracy_texture.cpp
  src/bench/accuracy_footprint.cpp
  src/bench/accuracy_reference.cpp
  src/bench/accuracy_compare.cpp
  src/bench/accuracy_configs.cpp
  src/bench/frame_timer.cpp
  src/bench/accuracy_run.cpp
  src/bench/accuracy_lod.cpp
  src/bench/accuracy_report.cpp
  src/bench/accuracy_csv.cpp
  src/bench/accuracy_plot.cpp
  # `lambert bench perf`: frames against floors and peers (glmark2, f3d), capture, load
  src/bench/perf_scenes.cpp
  src/bench/perf_batch.cpp
  src/bench/perf_encode.cpp
  src/bench/perf_frames.cpp
  src/bench/perf_sizes.cpp
  src/bench/perf_goals.cpp
  src/bench/perf_process.cpp
  src/bench/perf_peers.cpp
  src/bench/perf_prep.cpp
  src/bench/perf_report.cpp
  src/bench/perf_run.cpp
)
target_link_libraries(lambert_bench PUBLIC lambert_core)
lambert_set_warnings(lambert_bench)

add_executable(lambert
  src/app/main.cpp
  src/app/large_allocations.cpp
  src/app/top_level.cpp
  src/app/option_suggest.cpp
  src/app/data_dirs.cpp
  src/app/cmd_render.cpp
  src/app/cmd_check_shaders.cpp
  src/app/cmd_bench.cpp
  src/app/cmd_bench_perf.cpp
  src/app/size_option.cpp
  src/app/interrupt.cpp
  src/app/limit_options.cpp
  src/app/lod_option.cpp
  src/app/msaa_option.cpp
  src/app/camera_options.cpp
  src/app/number_option.cpp
  src/app/error_exit.cpp
  src/app/farm_options.cpp
  src/app/output_options.cpp
  src/app/reference_check.cpp
  src/app/render_batch.cpp
  src/app/cmd_diff.cpp
  src/app/normal_options.cpp
  src/app/feedback.cpp
)
# --version and the development-build data lookup (cmake/BuildInfo.cmake, src/app/build_info.hpp).
lambert_add_build_info(lambert_build_info EXECUTABLE lambert)
target_link_libraries(lambert PRIVATE lambert_core lambert_shaderc lambert_bench lambert_build_info CLI11::CLI11)
lambert_set_warnings(lambert)

# ---- viewer: the only code that sees GLFW ----
if(LAMBERT_VIEWER)
  find_package(glfw3 CONFIG REQUIRED)
  add_library(lambert_viewer STATIC
    src/viewer/orbit_camera.cpp
    src/viewer/shader_reload.cpp
    src/viewer/swapchain.cpp
    src/viewer/swapchain_presenter.cpp
    src/viewer/viewer.cpp
    src/viewer/window.cpp
  )
  target_link_libraries(lambert_viewer PUBLIC lambert_core lambert_shaderc PRIVATE glfw)
  lambert_set_warnings(lambert_viewer)
  target_sources(lambert PRIVATE src/app/cmd_view.cpp)
  target_link_libraries(lambert PRIVATE lambert_viewer)
  target_compile_definitions(lambert PRIVATE LAMBERT_HAS_VIEWER=1)
endif()

include(cmake/Install.cmake)

if(LAMBERT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

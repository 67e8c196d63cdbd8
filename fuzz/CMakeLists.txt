# libFuzzer targets for lambert's input loaders: fuzz_scene (scene files), fuzz_obj (OBJ + MTL),
# fuzz_gltf (glTF/GLB), and for the image readers of `lambert diff`: fuzz_image (PNG, OpenEXR). Included by the top-level CMakeLists.txt when LAMBERT_FUZZ=ON, which
# then builds nothing else: no Vulkan, no shaders, no GLFW. Needs clang with libFuzzer (Debian:
# clang-14 libclang-rt-14-dev, `bash cmake/install-deps.sh fuzz`):
#
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DLAMBERT_FUZZ=ON
#   cmake --build build-fuzz
#   ./build-fuzz/fuzz/fuzz_obj -max_total_time=60 corpus/ assets/models tests/data/bad/obj
#
# fuzz/run.sh runs all three the way CI does. Everything is built with
# -fsanitize=fuzzer-no-link,address,undefined; the targets link -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LAMBERT_FUZZ=ON needs clang (libFuzzer): CC=clang-14 CXX=clang++-14 cmake -DLAMBERT_FUZZ=ON ...")
endif()

find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/Warnings.cmake)

set(LAMBERT_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
add_compile_options(-fsanitize=fuzzer-no-link ${LAMBERT_FUZZ_FLAGS})
add_link_options(-fsanitize=address,undefined)

# The Vulkan-free part of lambert_core that the loaders need (same sources; a file missing here
# shows up as a link error in this build).
add_library(lambert_loaders STATIC
  ${PROJECT_SOURCE_DIR}/src/math/model_stack.cpp
  ${PROJECT_SOURCE_DIR}/src/math/normal_matrix.cpp
  ${PROJECT_SOURCE_DIR}/src/math/camera.cpp
  ${PROJECT_SOURCE_DIR}/src/io/open_beneath.cpp
  ${PROJECT_SOURCE_DIR}/src/io/huge_pages.cpp
  ${PROJECT_SOURCE_DIR}/src/io/pages_ahead.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/input_error.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/input_files.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/limits.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/procedural.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/mesh_tools.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/gltf_import.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/gltf_accessors.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/gltf_classic.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/gltf_fs.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/gltf_textures.cpp
  ${PROJECT_SOURCE_DIR}/src/image/image.cpp
  ${PROJECT_SOURCE_DIR}/src/image/texture_decode.cpp
  ${PROJECT_SOURCE_DIR}/src/image/png_decode.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/gltf_prescan.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/obj_import.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/obj_parse_compare.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/obj_parse_fast.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/mtl_maps.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/obj_textures.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/obj_parse_reference.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/model_import.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/json_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/bounds.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/camera_request.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/default_light.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene_file.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene_source.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/default_scene.cpp
)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/scene/obj_parse_fast.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(lambert_loaders PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(lambert_loaders PUBLIC glm::glm nlohmann_json::nlohmann_json lambert_parsers PNG::PNG JPEG::JPEG Threads::Threads)
target_compile_definitions(lambert_loaders PUBLIC
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
lambert_set_warnings(lambert_loaders)

# tinygltf and tinyobjloader, instrumented (see parsers.cpp). Their own code is not held to
# lambert's warning set.
add_library(lambert_parsers STATIC parsers.cpp)
target_compile_definitions(lambert_parsers PUBLIC
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYOBJLOADER_USE_DOUBLE)
target_link_libraries(lambert_parsers PUBLIC nlohmann_json::nlohmann_json)

add_library(lambert_fuzz_harness STATIC harness.cpp)
target_include_directories(lambert_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lambert_fuzz_harness PRIVATE LAMBERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(lambert_fuzz_harness PUBLIC lambert_loaders)
lambert_set_warnings(lambert_fuzz_harness)

# The image readers of `lambert diff` (PNG, OpenEXR) and the texture decoder (PNG, JPEG); libpng,
# libjpeg-turbo and OpenEXR are Debian's, not instrumented, lambert's code around them is.
find_package(OpenEXR CONFIG REQUIRED)
add_library(lambert_image_readers STATIC
  ${PROJECT_SOURCE_DIR}/src/image/image.cpp
  ${PROJECT_SOURCE_DIR}/src/image/image_read.cpp
  ${PROJECT_SOURCE_DIR}/src/image/png_decode.cpp
  ${PROJECT_SOURCE_DIR}/src/image/texture_decode.cpp
  ${PROJECT_SOURCE_DIR}/src/image/exr_check.cpp
  ${PROJECT_SOURCE_DIR}/src/image/exr_io.cpp
)
target_include_directories(lambert_image_readers PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(lambert_image_readers PUBLIC PNG::PNG JPEG::JPEG OpenEXR::OpenEXR)
lambert_set_warnings(lambert_image_readers)
add_executable(fuzz_image fuzz_image.cpp)
target_link_libraries(fuzz_image PRIVATE lambert_image_readers)
target_link_options(fuzz_image PRIVATE -fsanitize=fuzzer)
lambert_set_warnings(fuzz_image)

foreach(target scene obj gltf)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE lambert_fuzz_harness)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  lambert_set_warnings(fuzz_${target})
endforeach()

cmake_minimum_required(VERSION 3.20)
project(lambert VERSION 0.1.0 LANGUAGES CXX)

# Options. Defaults build what the README's commands need.
option(LAMBERT_WERROR   "Treat compiler warnings as errors (CI turns this on)" OFF)
option(LAMBERT_TESTS    "Build the GoogleTest suites" ON)
set(LAMBERT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every dependency comes from Debian packages (cmake/install-deps.sh installs them).
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glm CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

include(cmake/Warnings.cmake)
include(cmake/Shaders.cmake)

# ---- shaders: compiled to SPIR-V at build time and embedded in the binary ----
lambert_add_shader_library(lambert_shaders
  INCLUDES shaders/lighting.glsl shaders/interface.glsl
  # Each variant: name, stage, source, comma-separated defines (see src/render/variant.hpp).
  VARIANTS
    ambient_vert  vert shaders/lit.vert LIGHTING=0
    ambient_frag  frag shaders/lit.frag LIGHTING=0
    rigid_vert    vert shaders/lit.vert LIGHTING=1
    full_vert     vert shaders/lit.vert LIGHTING=2
    diffuse_frag  frag shaders/lit.frag LIGHTING=1
)

# ---- core library: everything but main(), shared by the CLI and the tests ----
add_library(lambert_core STATIC
  src/math/model_stack.cpp
  src/math/normal_matrix.cpp
  src/math/camera.cpp
  src/math/reference.cpp
  src/math/raycast.cpp
  src/vk/check.cpp
  src/vk/context.cpp
  src/vk/memory.cpp
  src/vk/pipeline.cpp
  src/scene/procedural.cpp
  src/scene/default_scene.cpp
  src/scene/draw_list.cpp
  src/render/variant.cpp
  src/render/gpu_mesh.cpp
  src/render/draw_constants.cpp
  src/render/renderer.cpp
  src/render/offscreen_target.cpp
  src/image/png_io.cpp
)
target_include_directories(lambert_core PUBLIC src)
target_link_libraries(lambert_core
  PUBLIC Vulkan::Vulkan glm::glm lambert_shaders
  PRIVATE PNG::PNG)
target_compile_definitions(lambert_core PUBLIC
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
lambert_set_warnings(lambert_core)

add_executable(lambert
  src/app/main.cpp
  src/app/cmd_render.cpp
  src/app/size_option.cpp
)
target_link_libraries(lambert PRIVATE lambert_core CLI11::CLI11)
lambert_set_warnings(lambert)

if(LAMBERT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

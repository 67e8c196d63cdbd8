# `cmake --install build --prefix P`: the program, the data it reads at run time, the licence,
# and the library package. The layout (docs/install.md):
#
#   P/bin/lambert
#   P/share/lambert/shaders/...        GLSL sources: check-shaders, the viewer's reload key
#   P/share/lambert/assets/models/...  the models `bench perf` uses, each with its licence
#   P/share/doc/lambert/LICENSE
#   P/include/lambert/lambert.hpp      the library API, self-contained
#   P/lib/liblambert_core.a, liblambert_shaders.a
#   P/lib/cmake/lambert/               lambert-config.cmake, -config-version.cmake, -targets*.cmake
#
# The executable finds share/lambert relative to itself (src/app/data_dirs.hpp), so the tree
# can be installed anywhere; nothing in it refers to the build or source tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS lambert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lambert/shaders)
# Only the models `bench perf` opens (src/bench/perf_command.cpp), each with its licence
# (LICENSE.md: CC BY 4.0), the attribution it requires (README.md, "Legal") and its source.
foreach(model IN ITEMS box/Box.glb metal-rough-spheres-notex/MetalRoughSpheresNoTextures.glb)
  get_filename_component(folder "${model}" DIRECTORY)
  set(dir assets/models/${folder})
  install(FILES assets/models/${model} ${dir}/LICENSE.md ${dir}/README.md ${dir}/SOURCE.txt
          DESTINATION ${CMAKE_INSTALL_DATADIR}/lambert/${dir})
endforeach()
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# ---- the library: lambert::core (and lambert::shaders, which it links) ----
set_target_properties(lambert_core PROPERTIES EXPORT_NAME core)
set_target_properties(lambert_shaders PROPERTIES EXPORT_NAME shaders)
# lambert_core's INSTALL_INTERFACE include folder (CMakeLists.txt) is the header's only one.
install(TARGETS lambert_core lambert_shaders EXPORT lambert-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES src/lambert/lambert.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lambert)
set(lambert_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/lambert)
install(EXPORT lambert-targets NAMESPACE lambert:: DESTINATION ${lambert_cmake_dir})
configure_package_config_file(cmake/lambert-config.cmake.in "${PROJECT_BINARY_DIR}/lambert-config.cmake"
                              INSTALL_DESTINATION ${lambert_cmake_dir})
# 0.x: a new minor version may change the API.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/lambert-config-version.cmake"
                                  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/lambert-config.cmake" "${PROJECT_BINARY_DIR}/lambert-config-version.cmake"
        DESTINATION ${lambert_cmake_dir})

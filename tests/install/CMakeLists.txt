# The installed tree (label "install"): `cmake --install` to a temporary prefix, the installed
# binary run from elsewhere, and a project of its own built against the installed package.
# All of it happens in ${work}, made afresh by install.prefix and removed by install.cleanup.
# The tests share the one install (a ctest fixture): `cmake --install` writes the build folder's
# install_manifest.txt, so two installs at once would race.
set(work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(here "${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME install.prefix COMMAND bash ${here}/install_prefix.sh ${PROJECT_BINARY_DIR} ${work})
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP lambert_installed)

add_test(NAME install.cli_elsewhere COMMAND bash ${here}/cli_elsewhere.sh ${work})
add_test(NAME install.consumer COMMAND bash ${here}/consumer.sh ${work} ${PROJECT_SOURCE_DIR}/tests/consumer
                                       ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER})
set_tests_properties(install.cli_elsewhere install.consumer PROPERTIES FIXTURES_REQUIRED lambert_installed)

add_test(NAME install.cleanup COMMAND ${CMAKE_COMMAND} -E rm -rf ${work})
set_tests_properties(install.cleanup PROPERTIES FIXTURES_CLEANUP lambert_installed)

# `lambert --version` of this build, and of a tree without .git (a tarball) through the very
# script the build runs.
add_test(NAME install.version COMMAND bash ${here}/version.sh $<TARGET_FILE:lambert> ${PROJECT_SOURCE_DIR}
                                      ${PROJECT_VERSION} ${CMAKE_CURRENT_BINARY_DIR}/version-work)

set_tests_properties(install.prefix install.cli_elsewhere install.consumer install.cleanup install.version
                     PROPERTIES LABELS install TIMEOUT 180)

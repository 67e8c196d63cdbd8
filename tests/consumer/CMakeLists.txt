# A project of its own that uses lambert as an installed CMake package, as any other project
# would (docs/install.md):
#
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=<lambert's install prefix>
#   cmake --build B && B/lambert_consumer
#
# tests/install/consumer.sh runs exactly that against a temporary install (ctest: install.consumer).
cmake_minimum_required(VERSION 3.20)
project(lambert_consumer LANGUAGES CXX)

find_package(lambert CONFIG REQUIRED)

add_executable(lambert_consumer main.cpp)
target_link_libraries(lambert_consumer PRIVATE lambert::core)
# The version the package's config-version file announced: lambert::version() must agree.
target_compile_definitions(lambert_consumer PRIVATE PACKAGE_VERSION="${lambert_VERSION}")

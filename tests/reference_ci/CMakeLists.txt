# A project that uses lambert as the image check of its test suite, as a CI would: each test
# renders a scene and compares it with a checked-in reference (`lambert render --ref`), failing
# with exit 8 and leaving a diff image when they differ. lambert's own suite builds and runs this
# project (tests/reference_ci/run.sh, test `reference_ci`).
#
#   cmake -S tests/reference_ci -B build-ci -DLAMBERT=/path/to/lambert && ctest --test-dir build-ci
cmake_minimum_required(VERSION 3.22)
project(reference_ci NONE)
enable_testing()

find_program(LAMBERT lambert REQUIRED)
# The scenes and their references: here lambert's own, whose reference pixels come from the
# lecture's formula (tests/data/reference/make_quads.py), not from a lambert run.
set(data ${CMAKE_CURRENT_SOURCE_DIR}/../data/reference)

add_test(NAME quads COMMAND ${LAMBERT} render ${data}/quads.json --size 64x64 --validation
                            --ref ${data}/quads.png --diff ${CMAKE_CURRENT_BINARY_DIR}/quads-diff.png)

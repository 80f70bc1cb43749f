include(GoogleTest)
# One test binary, tests mirroring the source folders (tests/<folder>/<name>_test.cpp).
file(GLOB_RECURSE TB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER TB_TEST_SOURCES EXCLUDE REGEX "/(bench|fuzz)/")
# Fixtures several test files share: tests/support/*.cpp.
file(GLOB TB_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(tb_tests ${TB_TEST_SOURCES} ${TB_TEST_SUPPORT})
target_link_libraries(tb_tests PRIVATE tb_harness tb_warnings GTest::gtest_main fmt::fmt
  nlohmann_json::nlohmann_json tb_pcl)
# The CLI tests run the real binary.
add_dependencies(tb_tests traitbench)
# Absolute paths in one file only (support/paths.cpp): ccache shares every
# other test object between checkouts.
set_source_files_properties(support/paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "TRAITBENCH_BINARY=\"$<TARGET_FILE:traitbench>\";TRAITBENCH_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_include_directories(tb_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(tb_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

if(TRAITBENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TRAITBENCH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The toolchain check links every package the set-up installs.
target_link_libraries(tb_tests PRIVATE CGAL::CGAL OpenMeshCore embree nanoflann::nanoflann yaml-cpp
  opencv_core opencv_imgproc TBB::tbb PNG::PNG)

# The accuracy gate: the standard suite against results/baselines/<job>/
# (scripts/check_baseline.sh: per-sample paired comparison).
add_test(NAME accuracy_baseline
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_baseline.sh $<TARGET_FILE:traitbench>)
set_tests_properties(accuracy_baseline PROPERTIES TIMEOUT 900)

# The cluster path under a real scheduler: a single-node Slurm on localhost
# runs scripts/slurm/submit.sh over a small dataset (tests/cluster/slurm_test.sh).
# Skipped when slurm-wlm or munge is missing (setup.sh --test installs them).
add_test(NAME slurm_cluster
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:traitbench>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_cluster PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

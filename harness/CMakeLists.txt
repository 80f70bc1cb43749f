# The harness: plans, runs, scores and reports; the traitbench CLI.
# Each command's orchestration is in commands/; main.cpp only declares the command line.
file(GLOB TB_HARNESS_SOURCES CONFIGURE_DEPENDS *.cpp commands/*.cpp)
list(FILTER TB_HARNESS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
tb_library(tb_harness ${TB_HARNESS_SOURCES})
target_link_libraries(tb_harness PUBLIC tb_core tb_methods tb_datasets tb_synthetic
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json TBB::tbb Boost::headers
          opencv_core opencv_imgproc PNG::PNG yaml-cpp)

add_executable(traitbench main.cpp)
target_link_libraries(traitbench PRIVATE tb_harness tb_warnings CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# Reports name the commit they were made from: the source folder, in one
# file only (an absolute path in every compile command defeats ccache
# between checkouts).
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS TRAITBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

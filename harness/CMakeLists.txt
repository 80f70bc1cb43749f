# The harness: plans, runs, scores and reports; the traitbench CLI.
# Each command's orchestration is in commands/; main.cpp only declares the command line.
file(GLOB TB_HARNESS_SOURCES CONFIGURE_DEPENDS *.cpp commands/*.cpp)
list(FILTER TB_HARNESS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")

# Configuration built into the binary (harness/embedded_files.hpp): the
# pipeline files, in the order `traitbench list pipelines` shows them (a new
# pipeline file is one name here), and the audit's knowledge of the papers.
set(TB_PIPELINE_FILES lettuce-kinect eggplant-lw mvs-ornamentals corn-tof corn-kinect mvs-ornamentals-segmentation)
set(TB_EMBEDDED_FILES)
foreach(name IN LISTS TB_PIPELINE_FILES)
  list(APPEND TB_EMBEDDED_FILES harness/pipelines/${name}.yaml)
endforeach()
list(APPEND TB_EMBEDDED_FILES harness/audit/papers.yaml)
tb_embed_files(TB_EMBEDDED_SOURCE FILES ${TB_EMBEDDED_FILES} LISTED_IN "TB_PIPELINE_FILES, harness/CMakeLists.txt"
  FOUND_GLOB pipelines/*.yaml HEADER harness/embedded_files.hpp FUNCTION embedded_files
  COMMENT "Embedding the pipeline files and the audit's paper knowledge")

tb_library(tb_harness ${TB_HARNESS_SOURCES} ${TB_EMBEDDED_SOURCE})
target_link_libraries(tb_harness PUBLIC tb_core tb_methods tb_datasets tb_synthetic
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt TBB::tbb Boost::headers
          opencv_core opencv_imgproc PNG::PNG yaml-cpp tb_vega)

add_executable(traitbench main.cpp)
target_link_libraries(traitbench PRIVATE tb_harness tb_warnings CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# Reports name the commit they were made from: the source folder, in one
# file only (an absolute path in every compile command defeats ccache
# between checkouts).
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS TRAITBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# run.json names the library versions the binary was built with (this file
# only, for the same reason).
set(TB_LIBRARY_VERSIONS "eigen=${Eigen3_VERSION};pcl=${PCL_VERSION};cgal=${CGAL_VERSION};opencv=${OpenCV_VERSION};tbb=${TBB_VERSION};embree=${embree_VERSION};nanoflann=${nanoflann_VERSION};fmt=${fmt_VERSION};yaml-cpp=${yaml-cpp_VERSION};nlohmann-json=${nlohmann_json_VERSION};boost=${Boost_VERSION};openmesh=${OpenMesh_VERSION}")
string(REPLACE ";" "\\;" TB_LIBRARY_VERSIONS_ESCAPED "${TB_LIBRARY_VERSIONS}")
set_source_files_properties(run_provenance.cpp PROPERTIES COMPILE_DEFINITIONS "TB_LIBRARY_VERSIONS=\"${TB_LIBRARY_VERSIONS_ESCAPED}\"")

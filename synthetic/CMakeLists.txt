# Synthetic leaves and plants with exact truth, and the simulated sensors
# that scan them. CGAL (meshing, exact polygon areas and unions) and Embree
# (ray casting) stay private to this library.
file(GLOB TB_SYNTH_SOURCES CONFIGURE_DEPENDS *.cpp)

# The presets' crop files, built into the binary (synthetic/crop_file.hpp),
# in the order `traitbench list presets` shows them: a new preset is a file
# under crops/ and its name here.
set(TB_CROP_FILES eggplant-kinect maranta-mvs dieffenbachia-mvs corn-tof-v3 lettuce-kinect corn-kinect)
set(TB_CROP_PATHS)
foreach(name IN LISTS TB_CROP_FILES)
  list(APPEND TB_CROP_PATHS synthetic/crops/${name}.yaml)
endforeach()
tb_embed_files(TB_CROP_SOURCE FILES ${TB_CROP_PATHS} LISTED_IN "TB_CROP_FILES, synthetic/CMakeLists.txt"
  FOUND_GLOB crops/*.yaml HEADER synthetic/crop_file.hpp FUNCTION embedded_crop_files
  COMMENT "Embedding the presets' crop files")

tb_library(tb_synthetic ${TB_SYNTH_SOURCES} ${TB_CROP_SOURCE})
target_link_libraries(tb_synthetic PUBLIC tb_core PRIVATE fmt::fmt Boost::headers CGAL::CGAL embree TBB::tbb yaml-cpp)

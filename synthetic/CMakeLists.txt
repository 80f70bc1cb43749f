# Synthetic leaves and plants with exact truth, and the simulated sensors
# that scan them. CGAL (meshing, exact polygon areas and unions) and Embree
# (ray casting) stay private to this library.
file(GLOB TB_SYNTH_SOURCES CONFIGURE_DEPENDS *.cpp)

# The presets' crop files, built into the binary (synthetic/crop_file.hpp),
# in the order `traitbench list presets` shows them: a new preset is a file
# under crops/ and its name here.
set(TB_CROP_FILES eggplant-kinect maranta-mvs dieffenbachia-mvs corn-tof-v3 lettuce-kinect corn-kinect)
set(TB_CROP_PATHS)
set(TB_CROP_ABSOLUTE)
foreach(name IN LISTS TB_CROP_FILES)
  list(APPEND TB_CROP_PATHS synthetic/crops/${name}.yaml)
  list(APPEND TB_CROP_ABSOLUTE ${PROJECT_SOURCE_DIR}/synthetic/crops/${name}.yaml)
endforeach()
# A crop file left out of the list would be silently missing from the binary.
file(GLOB TB_FOUND_CROPS RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS crops/*.yaml)
foreach(file IN LISTS TB_FOUND_CROPS)
  if(NOT file IN_LIST TB_CROP_PATHS)
    message(FATAL_ERROR "${file}: add it to TB_CROP_FILES in synthetic/CMakeLists.txt")
  endif()
endforeach()
string(REPLACE ";" "|" TB_CROP_ARG "${TB_CROP_PATHS}")
set(TB_CROP_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/embedded_crops_data.cpp)
add_custom_command(OUTPUT ${TB_CROP_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${TB_CROP_SOURCE} -DFILES=${TB_CROP_ARG}
          -DHEADER=synthetic/crop_file.hpp -DFUNCTION=embedded_crop_files
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${TB_CROP_ABSOLUTE} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the presets' crop files"
  VERBATIM)

tb_library(tb_synthetic ${TB_SYNTH_SOURCES} ${TB_CROP_SOURCE})
target_link_libraries(tb_synthetic PUBLIC tb_core PRIVATE fmt::fmt Boost::headers CGAL::CGAL embree TBB::tbb yaml-cpp)

# Measurement methods behind one interface, and their registry. PCL, CGAL
# and OpenMesh stay private: only the few sources that need them include
# their headers (performance.md: 10-40 s per PCL/CGAL unit).
file(GLOB_RECURSE TB_METHOD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tb_library(tb_methods ${TB_METHOD_SOURCES})
target_link_libraries(tb_methods PUBLIC tb_core PRIVATE fmt::fmt nanoflann::nanoflann TBB::tbb tb_pcl CGAL::CGAL OpenMeshCore)
target_link_libraries(tb_methods PRIVATE opencv_core opencv_imgproc)  # corn-tof raster steps (methods/stem, methods/stage/corn_leaf_cut)

# Readers and writers for point-cloud, mesh and depth files, and dataset manifests.
file(GLOB TB_DATASET_SOURCES CONFIGURE_DEPENDS *.cpp)
tb_library(tb_datasets ${TB_DATASET_SOURCES})
# PCL only for its LZF decoder (binary_compressed PCD), and PRIVATE so that
# its include paths stay out of every target that uses the readers.
target_link_libraries(tb_datasets PUBLIC tb_core PRIVATE fmt::fmt tb_pcl PNG::PNG TBB::tbb)

# The small shared core: clouds, meshes, samples, traits, units, the error type,
# strict YAML reading for configuration files.
tb_library(tb_core atomic_file.cpp csv.cpp format.cpp geometry.cpp parse.cpp traits.cpp turntable.cpp units.cpp yaml.cpp)
target_link_libraries(tb_core PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp)
# PCL's console verbosity (pcl_console.hpp), a library of its own so that
# PCL's include paths and definitions stay off the rest of the core; every
# target that can call PCL (the readers, the methods) reaches it through
# tb_core.
tb_library(tb_pcl_console pcl_console.cpp)
target_link_libraries(tb_pcl_console PRIVATE tb_pcl)
target_link_libraries(tb_core PUBLIC tb_pcl_console)

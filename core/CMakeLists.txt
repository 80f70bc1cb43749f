# The small shared core: clouds, meshes, samples, traits, units, the error type,
# strict YAML reading for configuration files.
tb_library(tb_core atomic_file.cpp csv.cpp format.cpp geometry.cpp parse.cpp traits.cpp turntable.cpp units.cpp yaml.cpp)
target_link_libraries(tb_core PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp)

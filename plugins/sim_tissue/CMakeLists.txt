add_library(softafford_sim_tissue_impl STATIC
  src/grasp.cpp
  src/marker_stream.cpp
  src/sim_tissue_schema.cpp
  src/sim_tissue_world.cpp
  src/world_frames.cpp)
target_link_libraries(softafford_sim_tissue_impl PUBLIC SoftAfford::sdk)
target_include_directories(softafford_sim_tissue_impl PUBLIC src)
softafford_add_plugin(sim_tissue SOURCES src/plugin.cpp LIBRARIES softafford_sim_tissue_impl)

# Sources of core/tracking: the particle filter, its map lookup grid and the walk evaluation.
target_sources(lodestone_core PRIVATE
  tracking/tracking_map.cpp
  tracking/particle_filter.cpp
  tracking/track_run.cpp
)

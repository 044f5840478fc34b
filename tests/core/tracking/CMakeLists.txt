# Tests of core/tracking: the particle filter, its map and the walk evaluation on a synthetic floor.
lodestone_gtest(test_core_tracking test_particle_filter.cpp test_demo_tracking.cpp)

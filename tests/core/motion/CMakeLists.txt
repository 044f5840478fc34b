# Tests of core/motion: odometry from columns, PDR and ground truth with noise.
lodestone_gtest(test_core_motion test_odometry.cpp)

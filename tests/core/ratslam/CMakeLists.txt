# Tests of core/ratslam.
lodestone_gtest(test_core_ratslam
  test_pose_cell_network.cpp
  test_local_view.cpp
  test_experience_map.cpp
  test_ratslam.cpp
  test_robot_run.cpp
)

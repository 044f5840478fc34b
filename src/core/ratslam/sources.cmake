# Sources of core/ratslam.
target_sources(lodestone_core PRIVATE
  ratslam/ratslam_params.cpp
  ratslam/pose_cell_network.cpp
  ratslam/local_view.cpp
  ratslam/magnetic_local_view.cpp
  ratslam/experience_map.cpp
  ratslam/trajectory_metrics.cpp
  ratslam/ratslam.cpp
  ratslam/ratslam_stream.cpp
  ratslam/naive_pose_cells.cpp
  ratslam/ratslam_export.cpp
  ratslam/ratslam_tuning.cpp
)

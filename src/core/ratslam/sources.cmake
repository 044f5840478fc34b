# Sources of core/ratslam.
target_sources(lodestone_core PRIVATE
)

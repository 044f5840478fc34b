# Sources of core/calibration.
target_sources(lodestone_core PRIVATE
)

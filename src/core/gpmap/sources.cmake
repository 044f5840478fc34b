# Sources of core/gpmap: Gaussian-process field maps (model, exact GP, fit, tiled reduced-rank map),
# a site's map, survey plans and change detection.
target_sources(lodestone_core PRIVATE
  gpmap/gp_model.cpp
  gpmap/gp_observations.cpp
  gpmap/gp_exact.cpp
  gpmap/gp_fit.cpp
  gpmap/gp_map.cpp
  gpmap/gp_raster.cpp
  gpmap/gp_site_map.cpp
  gpmap/gp_grid.cpp
  gpmap/survey_plan.cpp
  gpmap/change_detection.cpp
)

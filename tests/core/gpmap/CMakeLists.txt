# Gaussian-process field maps: the reduced-rank map against the exact GP, bad input, the held-out
# scores on the real Kok-Solin walks, a site's map and its walkable grid, survey plans and change
# detection (the demo's moved cabinet).
lodestone_gtest(test_core_gpmap test_gp_map.cpp test_gp_real_walks.cpp test_gp_site_map.cpp test_survey_plan.cpp
                test_change_detection.cpp)

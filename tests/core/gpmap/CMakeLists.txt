# Gaussian-process field maps: the reduced-rank map against the exact GP, bad input, and the
# held-out scores on the real Kok-Solin walks.
lodestone_gtest(test_core_gpmap test_gp_map.cpp test_gp_real_walks.cpp)

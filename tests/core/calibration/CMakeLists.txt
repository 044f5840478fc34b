# Tests of core/calibration.

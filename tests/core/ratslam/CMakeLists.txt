# Tests of core/ratslam.

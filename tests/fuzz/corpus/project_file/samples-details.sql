UPDATE fingerprint_samples SET sample_count = 2, data = X'4C5353310000000000'; DELETE FROM calibrations; INSERT INTO calibration_details(calibration_id) VALUES (7);

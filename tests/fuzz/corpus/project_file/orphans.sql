PRAGMA foreign_keys = OFF; INSERT INTO walks(id, site_id, seq, sample_count, samples) VALUES (9, 99, 0, 0, X'4C53533100000000'); INSERT INTO waypoints VALUES (9, 0, 1, 2, 3);

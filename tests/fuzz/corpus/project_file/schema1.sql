ALTER TABLE sites DROP COLUMN plan_rotation_deg; UPDATE meta SET value = '1' WHERE key = 'schema_version';

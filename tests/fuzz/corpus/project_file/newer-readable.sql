UPDATE meta SET value = '3' WHERE key = 'schema_version'; UPDATE meta SET value = '2' WHERE key = 'min_reader_version';

UPDATE walk_rooms SET first_sample = 2, count = 2 WHERE first_sample = 0;

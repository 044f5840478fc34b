UPDATE walk_rooms SET count = 3 WHERE first_sample = 0;

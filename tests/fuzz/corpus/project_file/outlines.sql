UPDATE rooms SET outline = '[[0,0],[1,2],[null,3]]'; INSERT INTO obstacles VALUES (1, 2, '[]');

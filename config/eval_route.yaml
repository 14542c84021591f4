# A longer drive for eval_mapping through the office world (robot1 starts at (1.5, 3.0), facing +x):
# down room 1, through the door at x = 7 into room 2 and back. [left m/s, right m/s, seconds] triples.
route: [0.4, 0.4, 9.0,
        -0.2, 0.2, 2.0,
        0.3, 0.3, 3.0,
        0.2, -0.2, 2.0,
        0.4, 0.4, 6.0,
        -0.2, 0.2, 4.0,
        0.4, 0.4, 7.0]

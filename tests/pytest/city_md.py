"""shared/CITY.md's landmark table, written out again for the tests: independent of
worlds/generate_city.py and of the judge that read the world file."""

# name, feature class, block B(bx, by), the street it faces (axis, index), the crossroads it
# stands between
LANDMARKS = [
    ("TownHall", "Shape", (-1, 0), ("x", 0), ((0, 0), (0, 1))),
    ("KarStadt", "Symbol", (0, 0), ("y", 1), ((0, 1), (1, 1))),
    ("Lidl", "Symbol", (0, 1), ("y", 1), ((0, 1), (1, 1))),
    ("BurgerKing", "Symbol", (1, 0), ("y", 1), ((1, 1), (2, 1))),
    ("Parking", "Color", (2, 1), ("y", 1), ((2, 1), (3, 1))),
    ("RailwayStation", "Shape", (3, 0), ("x", 3), ((3, 0), (3, 1))),
    ("McDonalds", "Symbol", (1, 2), ("x", 2), ((2, 2), (2, 3))),
    ("Saturn", "Symbol", (0, 2), ("y", 2), ((0, 2), (1, 2))),
]

route: tests/data/routes/station_to_lidl.ril
english: tests/data/routes/station_to_lidl.en
sketch: tests/data/sketches/station_to_lidl.json
start: {x: 6.0, y: 1.0, yaw: 1.570796}          # experiment 1's start: x=3, station on the right
waypoints: [[6, 1], [6, 2], [1, 2]]
length_m: 6.0
destination: {landmark: Lidl, side: right, street: "y=1", between: ["I(1,1)", "I(0,1)"]}
expect: arrive
obstacles: [O1]
reports: []
unrecognisable:
  # The acceptance run "a definite landmark made unrecognisable": the same route in a copy of
  # the world where Burger King's logo is an ordinary building facade
  # (tests/scripts/make_unrecognisable_world.py --landmark BurgerKing --texture facade_3).
  # Its $PASS(BurgerKing, LEFT) cannot be confirmed; segment 4 still ends at the next
  # crossroads (I(1,1)), so the follower falls back on the crossroads count and must say so.
  landmark: BurgerKing
  texture: facade_3
  expect: arrive
  reports: [fallback]
notes: >
  $FOLLOW(Street, TO, CrossRoads) up x=3 to I(3,1), left, west on y=1 with the parking lot on
  the right, $CROSS(Street, AT, CrossRoads) straight over x=2 at I(2,1), Burger King on the left
  and the barrier O1 on the northern half of the street (the robot's right: pass on the southern
  half, about 0.4 m free), straight over I(1,1), the Lidl on the right (the Karstadt faces it on
  the left). Fig. 2's middle, walked the other way. The sketch draws the follow and the crossing
  as straight lines (no sketch element for them).

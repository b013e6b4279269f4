route: tests/data/routes/lidl_around_to_saturn.ril
english: tests/data/routes/lidl_around_to_saturn.en
sketch: tests/data/sketches/lidl_around_to_saturn.json
start: {x: 1.0, y: 2.0, yaw: 0.0}               # street y=1 between I(0,1) and I(1,1), east
waypoints: [[1, 2], [2, 2], [2, 4], [1, 4]]
length_m: 4.0
destination: {landmark: Saturn, side: right, street: "y=2", between: ["I(1,2)", "I(0,2)"]}
expect: arrive
obstacles: []
reports: []
notes: >
  $ROTATE(LEFT, AROUND, Lidl) twice: the robot goes round the Lidl's block B(0,1) counter-
  clockwise, the block on its left all the way: left at I(1,1) onto x=1 north (a building,
  B(1,1), on the right), left at I(1,2) onto y=2 west, Saturn (B(0,2), facade on y=2) on the
  right. The start is between the Lidl (left) and the Karstadt (right). The sketch draws the
  rotations as turns (the sketch has no element for $ROTATE).

route: tests/data/routes/townhall_to_saturn.ril
english: tests/data/routes/townhall_to_saturn.en
sketch: tests/data/sketches/townhall_to_saturn.json
start: {x: 0.0, y: 1.0, yaw: 1.570796}          # Fig. 2's start: x=0, town hall on the left
waypoints: [[0, 1], [0, 4], [1, 4]]
length_m: 4.0
destination: {landmark: Saturn, side: left, street: "y=2", between: ["I(0,2)", "I(1,2)"]}
expect: arrive
obstacles: []
reports: []
notes: >
  A count: "the second right" walking north on x=0. I(0,1) is the first crossroads with a branch
  to the right (y=1 east), I(0,2) the second (y=2 east); x=0 is the city's western edge, so no
  crossroads has a left branch. Turn right at I(0,2), Saturn's logo on the left after 1 m.

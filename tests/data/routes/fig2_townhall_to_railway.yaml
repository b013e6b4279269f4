# The paper's Fig. 2 route (CITY.md, "Routes of the paper in this city").
route: tests/data/golden/fig2_townhall_to_railway.ril
english: tests/data/golden/fig2_townhall_to_railway.en
sketch: tests/data/sketches/fig2_townhall_to_railway.json
start: {x: 0.0, y: 1.0, yaw: 1.570796}          # street x=0 between I(0,0) and I(0,1), north
waypoints: [[0, 1], [0, 2], [6, 2], [6, 1]]      # street centre lines, m
length_m: 8.0
destination: {landmark: RailwayStation, side: left, street: "x=3", between: ["I(3,1)", "I(3,0)"]}
expect: arrive
obstacles: [O1]
reports: []
notes: >
  Right at I(0,1), east along y=1 past KarStadt (right) and Lidl (left), a building (left) and
  Burger King (right) with the barrier O1 on the northern half of the street (pass it on the
  southern half), a building (right) and the parking lot (left), right at I(3,1), south to the
  station on the left. Every $BE(AT, CrossRoads) is an intersection of y=1.

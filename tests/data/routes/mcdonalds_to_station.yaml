route: tests/data/routes/mcdonalds_to_station.ril
english: tests/data/routes/mcdonalds_to_station.en
sketch: tests/data/sketches/mcdonalds_to_station.json
start: {x: 4.0, y: 5.0, yaw: -1.570796}         # street x=2 between I(2,3) and I(2,2), south
waypoints: [[4, 5], [4, 4], [6, 4], [6, 1]]
length_m: 6.0
destination: {landmark: RailwayStation, side: left, street: "x=3", between: ["I(3,1)", "I(3,0)"]}
expect: arrive
obstacles: [O3, O2]
reports: []
notes: >
  Left at I(2,2), east on y=2 past the box O3 in the middle of the street (room on either side)
  with a building on the left (B(2,2)), right at I(3,2), south on x=3 past the cones O2 on the
  eastern half (the robot's left: pass on the western half) with the parking lot's open side on
  the right, straight over I(3,1) (the English "cross the street" is rule 3's $GO(FORWARD)), the
  station on the left. Fig. 2's destination, reached from the north.

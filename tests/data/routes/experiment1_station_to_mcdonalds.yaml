# The paper's experiment 1 (CITY.md, "Routes of the paper in this city").
route: tests/data/sketches/experiment1_station_to_mcdonalds.ril
english: tests/data/sketches/experiment1_station_to_mcdonalds.en
sketch: tests/data/sketches/experiment1_station_to_mcdonalds.json
start: {x: 6.0, y: 1.0, yaw: 1.570796}          # street x=3 between I(3,0) and I(3,1), north
waypoints: [[6, 1], [6, 4], [4, 4], [4, 5]]
length_m: 6.0
destination: {landmark: McDonalds, side: left, street: "x=2", between: ["I(2,2)", "I(2,3)"]}
expect: arrive
obstacles: [O2, O3]
reports: []
notes: >
  Straight over I(3,1) (the English "cross the street" is rule 3's $GO(FORWARD)), north on x=3
  past the cones O2 (eastern half: pass on the western half) with the parking lot's open side
  on the left, left at I(3,2), west on y=2 past the box O3 in the middle of the street (room on
  either side), right at I(2,2), north to McDonald's on the left.

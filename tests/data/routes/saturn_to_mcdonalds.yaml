route: tests/data/routes/saturn_to_mcdonalds.ril
english: tests/data/routes/saturn_to_mcdonalds.en
sketch: tests/data/sketches/saturn_to_mcdonalds.json
start: {x: 1.0, y: 4.0, yaw: 0.0}               # street y=2 between I(0,2) and I(1,2), east
waypoints: [[1, 4], [4, 4], [4, 5]]
length_m: 4.0
destination: {landmark: McDonalds, side: left, street: "x=2", between: ["I(2,2)", "I(2,3)"]}
expect: arrive
obstacles: []
reports: []
notes: >
  A count: "the second left" walking east on y=2. I(1,2) is the first crossroads with a branch
  to the left (x=1 north), I(2,2) the second (x=2 north). Turn left there: McDonald's logo on
  the left after 1 m. O3 (y=2 between I(2,2) and I(3,2)) lies beyond the turn, not on the route;
  a follower that misses the count walks into it.

# generate_route_runs --seed 16 (route 277 of its stream): do not edit, generate again
route: tests/data/routes/generated/gen_16_277.ril
english: tests/data/routes/generated/gen_16_277.en
start: {x: 5, y: 0, yaw: 0.000000}
waypoints: [[5, 0], [6, 0], [6, 1]]
length_m: 2
destination: {landmark: RailwayStation, side: right, street: "x=3", between: ["I(3,0)", "I(3,1)"]}
expect: arrive
obstacles: []
reports: []
forms:
  - "START(Direction,Building,FRONT,Building) LEFT on the start street, mid-block"
  - "FOLLOW(Street,TO,CrossRoads) on the start street, mid-block"
  - "TURN(Direction,INTO,Street) LEFT on the start street, at a crossroads"
  - "PASS(Landmark) on a new street after a left turn"
  - "GO() on a new street after a left turn, at a crossroads, just turned"
  - "STOP(Direction,Landmark,FRONT,Building) RIGHT on a new street after a left turn, at a crossroads, just turned"
notes: >
  Generated: route 277 of seed 16's stream, picked for the forms above; no sketch (the generator draws none).

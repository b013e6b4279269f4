# generate_route_runs --seed 16 (route 728 of its stream): do not edit, generate again
route: tests/data/routes/generated/gen_16_728.ril
english: tests/data/routes/generated/gen_16_728.en
start: {x: 5, y: 2, yaw: 0.000000}
waypoints: [[5, 2], [6, 2], [6, 1]]
length_m: 2
destination: {landmark: RailwayStation, side: left, street: "x=3", between: ["I(3,1)", "I(3,0)"]}
expect: arrive
obstacles: []
reports: []
forms:
  - "START(Direction,Landmark,FRONT,Building) LEFT on the start street, mid-block"
  - "TURN(Direction,AT,CrossRoads) RIGHT on the start street, mid-block"
  - "GO(TO,Landmark) on a new street after a right turn, at a crossroads, just turned"
  - "STOP(Direction,Landmark,FRONT,Building) LEFT on a new street after a right turn, mid-block"
notes: >
  Generated: route 728 of seed 16's stream, picked for the forms above; no sketch (the generator draws none).

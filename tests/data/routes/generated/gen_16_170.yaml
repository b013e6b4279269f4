# generate_route_runs --seed 16 (route 170 of its stream): do not edit, generate again
route: tests/data/routes/generated/gen_16_170.ril
english: tests/data/routes/generated/gen_16_170.en
start: {x: 4, y: 5, yaw: -1.570796}
waypoints: [[4, 5], [4, 2], [5, 2]]
length_m: 4
destination: {landmark: Parking, side: left, street: "y=1", between: ["I(2,1)", "I(3,1)"]}
expect: arrive
obstacles: []
reports: []
forms:
  - "START(Direction,Landmark,FRONT,Building) RIGHT on the start street, mid-block"
  - "FOLLOW(Street,TO,CrossRoads) on the start street, mid-block"
  - "CROSS(Street,AT,CrossRoads) on the start street, at a crossroads"
  - "TURN(Direction,AT,CrossRoads) LEFT after a crossing, mid-block"
  - "PASS(Landmark,Direction) LEFT on a new street after a left turn"
  - "GO(FORWARD) on a new street after a left turn, at a crossroads, just turned"
  - "STOP(Direction,Landmark,FRONT,Building) LEFT on a new street after a left turn, at a crossroads, just turned"
notes: >
  Generated: route 170 of seed 16's stream, picked for the forms above; no sketch (the generator draws none).

# generate_route_runs --seed 16 (route 916 of its stream): do not edit, generate again
route: tests/data/routes/generated/gen_16_916.ril
english: tests/data/routes/generated/gen_16_916.en
start: {x: 5, y: 2, yaw: 3.141593}
waypoints: [[5, 2], [4, 2], [4, 5]]
length_m: 4
destination: {landmark: McDonalds, side: left, street: "x=2", between: ["I(2,2)", "I(2,3)"]}
expect: arrive
obstacles: []
reports: []
forms:
  - "START(Landmark) on the start street, mid-block"
  - "FOLLOW(Street,TO,CrossRoads) on the start street, mid-block"
  - "TURN(Direction) RIGHT on the start street, at a crossroads"
  - "GO(FORWARD,CrossRoads) on a new street after a right turn, at a crossroads, just turned"
  - "CROSS(ACROSS,CrossRoads) on a new street after a right turn, at a crossroads"
  - "STOP(Direction,Landmark,FRONT,Building) LEFT after a crossing, mid-block"
notes: >
  Generated: route 916 of seed 16's stream, picked for the forms above; no sketch (the generator draws none).

# generate_route_runs --seed 16 (route 717 of its stream): do not edit, generate again
route: tests/data/routes/generated/gen_16_717.ril
english: tests/data/routes/generated/gen_16_717.en
start: {x: 1, y: 2, yaw: 3.141593}
waypoints: [[1, 2], [0, 2], [0, 1]]
length_m: 2
destination: {landmark: TownHall, side: right, street: "x=0", between: ["I(0,1)", "I(0,0)"]}
expect: arrive
obstacles: []
reports: []
forms:
  - "START(BETWEEN,Landmark,AND,Landmark) on the start street, mid-block"
  - "FOLLOW(Street,TO,CrossRoads) on the start street, mid-block"
  - "TURN(Direction) LEFT on the start street, at a crossroads"
  - "PASS(Landmark,Direction) RIGHT on a new street after a left turn"
  - "GO() on a new street after a left turn, at a crossroads, just turned"
  - "STOP(Direction,Landmark) RIGHT on a new street after a left turn, at a crossroads, just turned"
notes: >
  Generated: route 717 of seed 16's stream, picked for the forms above; no sketch (the generator draws none).

# generate_route_runs --seed 16 (route 894 of its stream): do not edit, generate again
route: tests/data/routes/generated/gen_16_894.ril
english: tests/data/routes/generated/gen_16_894.en
start: {x: 3, y: 6, yaw: 3.141593}
waypoints: [[3, 6], [2, 6], [2, 4], [1, 4]]
length_m: 4
destination: {landmark: Saturn, side: right, street: "y=2", between: ["I(1,2)", "I(0,2)"]}
expect: arrive
obstacles: []
reports: []
forms:
  - "START(Direction,Building) RIGHT on the start street, mid-block"
  - "TURN(Direction,AT,CrossRoads) LEFT on the start street, mid-block"
  - "GO(FORWARD) on a new street after a left turn, at a crossroads, just turned"
  - "BE(AT,CrossRoads) on a new street after a left turn, at a crossroads, just turned"
  - "TURN(Direction,INTO,Street) RIGHT on a new street after a left turn, at a crossroads"
  - "GO(FORWARD) on a new street after a right turn, at a crossroads, just turned"
  - "STOP(Direction,Landmark) RIGHT on a new street after a right turn, at a crossroads, just turned"
notes: >
  Generated: route 894 of seed 16's stream, picked for the forms above; no sketch (the generator draws none).

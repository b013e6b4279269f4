# generate_route_runs --seed 16 (route 924 of its stream): do not edit, generate again
route: tests/data/routes/generated/gen_16_924.ril
english: tests/data/routes/generated/gen_16_924.en
start: {x: 3, y: 0, yaw: 3.141593}
waypoints: [[3, 0], [0, 0], [0, 1]]
length_m: 4
destination: {landmark: TownHall, side: left, street: "x=0", between: ["I(0,0)", "I(0,1)"]}
expect: arrive
obstacles: []
reports: []
forms:
  - "START(Direction,Building) LEFT on the start street, mid-block"
  - "GO(FORWARD) on the start street, mid-block"
  - "BE(AT,CrossRoads) on the start street, mid-block"
  - "GO(FORWARD) on the start street, at a crossroads"
  - "BE(AT,CrossRoads) on the start street, at a crossroads"
  - "TURN(Direction) RIGHT on the start street, at a crossroads"
  - "GO(FORWARD) on a new street after a right turn, at a crossroads, just turned"
  - "STOP(Direction,Landmark) LEFT on a new street after a right turn, at a crossroads, just turned"
notes: >
  Generated: route 924 of seed 16's stream, picked for the forms above; no sketch (the generator draws none).

# generate_route_runs --seed 16 (route 52 of its stream): do not edit, generate again
route: tests/data/routes/generated/gen_16_52.ril
english: tests/data/routes/generated/gen_16_52.en
start: {x: 1, y: 2, yaw: 3.141593}
waypoints: [[1, 2], [0, 2], [0, 1]]
length_m: 2
destination: {landmark: TownHall, side: right, street: "x=0", between: ["I(0,1)", "I(0,0)"]}
expect: arrive
obstacles: []
reports: []
forms:
  - "START(Direction,Landmark) LEFT on the start street, mid-block"
  - "TURN(Count,Direction) LEFT on the start street, mid-block"
  - "FOLLOW(Street,TO,Landmark) on a new street after a left turn, at a crossroads, just turned"
  - "STOP(Direction,Landmark) RIGHT on a new street after a left turn, mid-block"
notes: >
  Generated: route 52 of seed 16's stream, picked for the forms above; no sketch (the generator draws none).

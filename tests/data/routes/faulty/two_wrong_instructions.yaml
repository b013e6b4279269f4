route: tests/data/routes/faulty/two_wrong_instructions.ril
start: {x: 4.0, y: 5.0, yaw: -1.570796}
waypoints: [[4, 5]]
length_m: 0.0
destination: {landmark: RailwayStation, side: left, street: "x=3", between: ["I(3,1)", "I(3,0)"]}
expect: refuse
obstacles: []
reports: [wrong_instruction, refused]
wrong_instructions:
  - {line: 6, column: 1, message: "unknown command 'JUMP' ('$JUMP(LEFT)'); the instruction is skipped", repaired: false}
  - {line: 7, column: 1, message: "$TURN is missing its Direction; the instruction is skipped", repaired: false}
refusal: {line: 7, column: 1, message: "route refused: the instructions at lines 6 and 7 are both wrong"}
notes: >
  mcdonalds_to_station with two consecutive wrong instructions in place of its $TURN(LEFT). The
  route is refused before the robot moves (executable: false, ril_parse exits 1): the result
  gives the reason naming lines 6 and 7, and the robot stays at the start (the destination is
  what the route meant, for the record: it must not be reached).

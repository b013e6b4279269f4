route: tests/data/routes/faulty/one_wrong_instruction.ril
start: {x: 6.0, y: 1.0, yaw: 1.570796}
waypoints: [[6, 1], [6, 2], [1, 2]]
length_m: 6.0
destination: {landmark: Lidl, side: right, street: "y=1", between: ["I(1,1)", "I(0,1)"]}
expect: arrive
obstacles: [O1]
reports: [wrong_instruction]
wrong_instructions:
  - {line: 6, column: 1, message: "$FOLLOW is missing its Pre; using the default", repaired: true}
notes: >
  station_to_lidl with its $FOLLOW missing the mandatory Pre. ril_parse: error at 6:1
  "$FOLLOW is missing its Pre; using the default (expected: $FOLLOW([Landmark1], Pre,
  Landmark2))", executable, exit 0; the script is station_to_lidl's exactly. The follower runs
  it with the default ($FOLLOW(Street, TO, CrossRoads)) and reports the wrong instruction.

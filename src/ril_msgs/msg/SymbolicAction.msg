# One line of the symbolic script (paper Fig. 4), e.g.
#   3-!VIEW(x,p2);;LOC(p2,RIGHT(LM3,rsys5));;LM3( KarStadt,Symbol)
uint32 segment               # 1-based route segment (START is segment 1; each $GO/$CROSS/$FOLLOW opens one)
string action                # BE_AT, GO, VIEW or CH_ORIENT
string[] variables           # the action's arguments: ["x", "p2"] (x is the robot)
SpatialRelation[] relations
LandmarkRef[] landmarks
string direction             # LEFT, RIGHT, FORWARD, BACKWARD or "" (from the instruction)
uint32 count                 # 0 = not counted
string reference_system      # "rsys5"
string command               # the RIL command it came from: START, STOP, BE, GO, CROSS, PASS, FOLLOW, ROTATE, TURN
string source_instruction    # the instruction as written (RIL, or the English clause)
uint32 line                  # 1-based position of that instruction in the route text
uint32 column
string script                # this line in the Fig. 4 format, without the trailing newline

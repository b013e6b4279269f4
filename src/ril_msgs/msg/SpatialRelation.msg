# One spatial relation of an action, printed REL(subject,REGION(landmarks...,rsys)).
string relation          # TO, FROM, VIA, ALONG, AROUND or LOC
string relation_class    # goal, source, course, shape or location
string region            # LEFT, RIGHT, FORWARD, BACKWARD, AT, NEAR, BETWEEN, ...
string subject           # the action's variable this relation constrains ("d1", "p2")
string[] landmark_ids    # LandmarkRef ids (0, 1 or 2), in order
uint32 count             # the n-th branch/turn ("take the second right"); 0 = not counted
string reference_system  # "rsys5"

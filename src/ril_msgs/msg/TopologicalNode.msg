# A node of the topological route map: a place on the route or a landmark.
uint8 START=0        # where the route begins
uint8 PLACE=1        # a position on the route (a view point or a confirmation)
uint8 DECISION=2     # a place where the orientation changes
uint8 GOAL=3         # the destination
uint8 LANDMARK=4     # a landmark; 'landmark' is set

string id            # "P1" for places, the landmark symbol ("LM3") for landmarks
uint8 kind
string label
uint32 segment       # segment the place belongs to (0 for landmarks)
LandmarkRef landmark

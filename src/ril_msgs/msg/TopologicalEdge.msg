# An edge of the topological route map.
uint8 ROUTE=0        # from one place to the next: the action sequence that leads there
uint8 RELATION=1     # from a place to a landmark: where the landmark is seen from that place

string source        # node id
string target        # node id
uint8 kind
string direction     # ROUTE: heading of the path (FORWARD, LEFT, ...); RELATION: the region (LEFT, AT, ...)
string relation      # RELATION: LOC, TO, ...; ROUTE: ""
uint32 segment
SymbolicAction[] actions   # ROUTE: the actions executed along the edge

# One finding about a sketch (docs/ril.md, "Sketches"): the element it is about and what is wrong.
uint8 INFO=0
uint8 WARNING=1      # read loosely or left out; the rest of the sketch is read
uint8 ERROR=2        # the sketch cannot be read as drawn: the element is left out

uint8 severity
string element       # e.g. 'notifies[2] "lidl"', 'moves[0] "m1" -> moves[1] "m2"', 'stop'; "" = the sketch
string message
string expected      # what would have been readable there ("" if nothing specific)
uint32 line          # JSON syntax errors only: 1-based line and column of the sketch text
uint32 column

# One finding of the route interpreter about the route text.
uint8 INFO=0
uint8 WARNING=1      # a constituent was ignored or repaired; the instruction is still used
uint8 ERROR=2        # a wrong instruction, or the route as a whole was refused

uint8 severity
uint32 line          # 1-based line of the route text (0: the route as a whole)
uint32 column        # 1-based column (characters) on that line (0: the route as a whole)
string message       # what was found
string expected      # what the interpreter expected there ("" if nothing specific)
bool repaired        # true: the interpreter went on with a default or by ignoring the constituent

# The interpreter's reading of one route description.
Header header
string text                  # the route text as received
string language              # "ril" or "en": the front end that read it
SymbolicAction[] actions
Diagnostic[] diagnostics
bool executable              # false: refused (e.g. two consecutive wrong instructions); see diagnostics
uint32 segment_count
string script                # the whole script in the Fig. 4 format (one line per action)

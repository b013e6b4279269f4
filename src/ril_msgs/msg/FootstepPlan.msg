# A footstep plan for the walking controller (frame: odom).
Header header
Footstep[] steps
# -1: a new plan (walked from its first step when standing, else it replaces the steps not yet
# started). k >= 0: replace the current plan from its step k on (k no lower than the next step
# not started); the controller takes it over at the next step boundary.
int32 replace_from

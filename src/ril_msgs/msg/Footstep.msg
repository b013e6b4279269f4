# One step of a footstep plan: the foot that moves and where its sole is put down.
uint8 LEFT=0
uint8 RIGHT=1
uint8 foot           # LEFT or RIGHT: the swing foot
float64 x            # m, target pose of its sole frame (l_sole / r_sole) in odom
float64 y            # m
float64 yaw          # rad
float64 duration     # s, the whole step: weight shift (double support) and swing

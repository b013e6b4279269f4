# A step the walking controller has executed, with the sole pose measured after touch-down.
int32 index          # in the plan
Footstep commanded
float64 x            # m, measured sole pose in odom at the end of the double support after touch-down
float64 y            # m
float64 yaw          # rad
time touchdown       # sim time at the end of the swing

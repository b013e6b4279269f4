# The walking controller's state.
uint8 STANDING=0
uint8 WALKING=1
uint8 STOPPING=2
uint8 FALLEN=3
uint8 DOUBLE_SUPPORT=0
uint8 LEFT_SUPPORT=1       # standing on the left foot only
uint8 RIGHT_SUPPORT=2

Header header              # frame odom
uint8 state
bool ready                 # it takes a plan now (false: not started yet, or its state estimator calibrating, the robot standing)
string fall_reason         # why it has fallen ("" otherwise)
uint8 support
int32 current_step         # plan index of the step under way, -1 if none
int32 next_step            # first step not started
uint32 executed_steps      # how many steps have been executed since the plan began
float64 planned_zmp_x      # m, in odom
float64 planned_zmp_y
float64 measured_zmp_x     # m, in odom (NaN without ground contact)
float64 measured_zmp_y
float64 planned_com_x      # m, in odom
float64 planned_com_y
string last_plan_result    # what the controller said of the last plan it was given
# Where the controller has the soles (odom, its own measure): standing, a new plan's first
# step is checked against these; walking, the feet as last set down.
geometry_msgs/Pose2D left_sole
geometry_msgs/Pose2D right_sole

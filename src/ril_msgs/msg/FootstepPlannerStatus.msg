# What the footstep planner did last (footstep_planner_node, topic ~status).
uint8 SOLVED=0            # the plan reaches the goal
uint8 APPROXIMATE=1       # the goal cannot be reached: the plan ends at the closest stance
uint8 INFEASIBLE_START=2  # a foot of the start stance overlaps an obstacle
uint8 INFEASIBLE_GOAL=3   # no free stance at the goal
uint8 TIMEOUT=4           # no solution within the budget
uint8 NO_MAP=5            # no obstacle map yet, no stance of the robot (tf, walking status), or a walking controller not started
uint8 REFUSED=6           # the walking controller refused the plan

Header header                    # stamp: the sim time the plan was made for; frame odom
geometry_msgs/PoseStamped goal   # the goal planned for
uint8 status
string reason                    # why, for anything but SOLVED; for SOLVED short of epsilon 1, the limit
                                 # that stopped the search and the epsilon reached (empty: converged)
string limit                     # the search's limit that stopped it: none, time_budget, max_expansions,
                                 # max_states (with any status; epsilon: the inflation reached)
string trigger                   # what caused the planning: goal, map, service
int32 replace_from               # the plan's replace_from (see FootstepPlan)
int32 steps                      # in the plan
float64 cost
float64 epsilon                  # heuristic inflation of the plan (1: none)
float64 time_to_first            # s, wall
float64 time_total               # s, wall
int64 expansions
int32 solutions
int32 replans                    # plans made for this goal after the first

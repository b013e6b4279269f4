# The loader's test fixture: the limits of ode_humanoid_sim's humanoid (its
# config/step_limits.yaml, which the walking controller and the footstep planner read) as they
# were when the step limits moved to ril_common. The tests assert these values, not the robot's.
#
# Every limit is of one step, taken in the frame of the stance sole: the sole of the foot that
# stays on the ground during the step (x forward along its heading, y to the left). The swing
# foot is the one that moves; its target is a sole pose (x, y, yaw) in odom. The sole frame is
# on the ground straight below the ankle (REP-120 l_sole / r_sole), 2 cm behind the middle of
# the foot. Lengths in metres, angles in radians, times in seconds.

# Swing sole at most this far ahead of the stance sole (m).
max_forward: 0.08
# Swing sole at most this far behind the stance sole (m).
max_backward: 0.04
# Swing sole at most this far further out sideways than standing_separation (m). Outwards is
# away from the stance foot: +y for a left swing foot, -y for a right one.
max_lateral: 0.05
# Heading of the swing sole at most this far from the stance sole's, either way (rad; 0.35 rad
# is 20 degrees). Turning in place by 90 degrees takes three left-right pairs.
max_yaw: 0.35
# Minimum gap between the outlines of the two feet (m), after the step: the feet must not
# touch. The swing sole must also stay on its own side of the stance sole (a left foot to the
# left of the right one); a step that crosses over breaks this limit too.
min_separation: 0.005
# Sideways distance of the soles standing side by side (m): the hips' spacing. max_lateral
# counts from here; the controller closes the feet to it when it stops.
standing_separation: 0.10
# The foot outline for min_separation: a box foot_length x foot_width (m), centred
# foot_front_offset (m) ahead of the sole frame.
foot_length: 0.16
foot_width: 0.09
foot_front_offset: 0.02
# Duration of one step, weight shift and swing together (s).
min_duration: 0.3
max_duration: 3.0
# How fast a step may be (m/s): the distance the swing sole travels, from where it stood to
# its target, divided by the step's duration. The servos (6 rad/s) set it: a 0.08 m stride
# (0.16 m of travel) needs 0.58 s or more, a 0.06 m one 0.43 s.
max_foot_speed: 0.28

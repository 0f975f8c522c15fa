# Ask the gait node to start (or abort) one cycle of a climbing gait for a step.

uint8 START=0
uint8 ABORT=1

std_msgs/Header header
uint8 command
# LocomotionMode.GAIT_WHOLE_BODY or LocomotionMode.GAIT_REAR_BODY.
uint8 gait
# The step to climb [m]: its height, and the horizontal distance from the robot's body
# frame origin to the riser along the body x axis.
float64 step_height_m
float64 step_distance_m

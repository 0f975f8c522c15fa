# The step (terrain) ahead, published latched by the sim node (or perception).
# A step is a horizontal riser across the path: the ground at z = 0 before it, a flat top
# at z = height_m beyond it.

std_msgs/Header header
# Height of the step top above the ground [m] (0: flat ground).
float64 height_m
# Position of the riser along the x axis of header.frame_id [m].
float64 riser_x_m
# Depth of the top along x [m] (0: it goes on for ever).
float64 depth_m
# Width across the path [m] (0: unbounded).
float64 width_m

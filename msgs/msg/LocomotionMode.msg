# The locomotion mode the transition node is in (thesis 9.2, Fig. 9-2), published latched
# (transient local) on every switch, with the reason and the numbers behind it.

uint8 ROLLING=0
# Backing up until the tracks are clear of the step, before walking.
uint8 PREPARING=1
uint8 WALKING=2
uint8 STOPPED=3

# Gaits (thesis chapter 8); GAIT_NONE when not walking.
uint8 GAIT_NONE=0
uint8 GAIT_WHOLE_BODY=1
uint8 GAIT_REAR_BODY=2

std_msgs/Header header
uint8 mode
uint8 gait
# Why the node is in this mode, for humans ("E_Rr 812.3 J > T_rb 790.0 J").
string reason
# The numbers behind the switch [J]: energies measured and thresholds looked up.
float64 e_rw_j
float64 e_rr_j
float64 t_wb_j
float64 t_rb_j
# Height of the step the decision was made for [m].
float64 step_height_m

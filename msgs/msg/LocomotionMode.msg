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

# Which criterion of Fig. 9-2 switched the robot to walking in this negotiation: set on the
# switch to PREPARING and kept until the next negotiation starts; TRIGGER_NONE before.
uint8 TRIGGER_NONE=0
# E_Rw > T_wb: the whole-negotiation window crossed the whole-body threshold.
uint8 TRIGGER_WHOLE_BODY=1
# E_Rr > T_rb: the rear-body window crossed the rear-body threshold.
uint8 TRIGGER_REAR_BODY=2

# Why the node STOPPED the robot; STOP_NONE in every other mode. `reason` says more in words.
uint8 STOP_NONE=0
# The step has no thresholds for its height, or the gait refused it before moving.
uint8 STOP_CANNOT_NEGOTIATE=1
# The gait failed after it had started.
uint8 STOP_GAIT_FAILED=2
# Rolling made no forward progress for the stall time.
uint8 STOP_STALLED=3
# Backing up did not clear the step in time, or the gait node did not start the gait.
uint8 STOP_TIMEOUT=4
# Stopped from outside (a node died, the user interrupted).
uint8 STOP_EXTERNAL=5

std_msgs/Header header
uint8 mode
uint8 gait
uint8 trigger
uint8 stop_kind
# Why the node is in this mode, for humans ("E_Rr 812.3 J > T_rb 790.0 J").
string reason
# The numbers behind the switch [J]: energies measured and thresholds looked up.
float64 e_rw_j
float64 e_rr_j
float64 t_wb_j
float64 t_rb_j
# Height of the step the decision was made for [m].
float64 step_height_m

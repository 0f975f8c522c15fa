# Electrical and mechanical state of every motor, one sample per control period.
# Parallel arrays like sensor_msgs/JointState: element k of every array is motor `name[k]`.
# All values are on the joint (output) side of the gearbox, SI units. Published by the sim
# node (and, on the real robot, the motor drivers); the energy monitor integrates
# eq. 6.2/6.3 of the thesis from `voltage` and `current` over `header.stamp`.

std_msgs/Header header

# Motor names: the joint a leg motor drives, or the track a track motor drives.
string[] name
# Armature voltage U_a [V] applied by the driver.
float64[] voltage
# Armature current I_a [A] (positive drives positive torque).
float64[] current
# Joint-side torque n K_t I_a [N m] (a track motor: the drive sprocket torque).
float64[] torque
# Joint-side speed [rad/s] (a track motor: the drive sprocket speed).
float64[] speed

# NegotiationEvent messages the publisher has sent up to this sample, those stamped at or
# before it included (0 from a publisher that sends no events, such as motor drivers). DDS
# keeps the order of one topic's messages, not across topics: a lockstep reader acts on this
# sample only once it holds that many events.
uint32 events_published

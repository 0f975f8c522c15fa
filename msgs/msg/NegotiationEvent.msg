# A milestone of a step negotiation (thesis 9.1). Published by the sim node from contacts
# (or by a perception node on the real robot); the energy monitor opens and closes its
# windows on them, the transition node decides on them.

# The front legs (front tracks) first touch the step: the negotiation starts.
uint8 FRONT_REACHED=1
# The rear legs (rear tracks) first touch the step: the rear-body negotiation starts.
uint8 REAR_REACHED=2
# The whole robot is on top of the step: the negotiation is finished.
uint8 FINISHED=3
# Abandon the current negotiation (windows closed and cleared).
uint8 RESET=4

std_msgs/Header header
uint8 event
# Free text for humans: what was detected.
string detail

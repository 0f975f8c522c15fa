# Energy drawn by the motors while rolling at a step (thesis 9.1-9.2), by eq. 6.3 from the
# measured armature voltage and current. Published by the energy monitor at a fixed rate
# and on every negotiation event.
#
# E_Rw, the whole-negotiation energy, is integrated from the moment the front legs reach
# the step (NegotiationEvent.FRONT_REACHED) until the negotiation is finished; E_Rr, the
# rear-body energy, from the moment the rear legs reach the step (REAR_REACHED) until then.
# A new FRONT_REACHED after FINISHED (or a RESET) starts the next negotiation from zero.

# What made the monitor publish this message.
uint8 TRIGGER_PERIODIC=0
uint8 TRIGGER_EVENT=1

std_msgs/Header header
uint8 trigger
# Count of negotiations begun since the node started (1 for the first step).
uint32 negotiation

# Whole-negotiation window: open between FRONT_REACHED and FINISHED.
bool whole_window_open
# Stamp of the event that opened it (zero when it never opened).
builtin_interfaces/Time whole_window_start
# E_Rw [J].
float64 whole_energy_j

# Rear-body window: open between REAR_REACHED and FINISHED.
bool rear_window_open
builtin_interfaces/Time rear_window_start
# E_Rr [J].
float64 rear_energy_j

# Energy of all motors since the node started [J] (RESET clears only the windows).
float64 total_energy_j
# Total drawn power at the last motor sample [W].
float64 power_w

# Per motor, in the order first seen: energy since start [J] (same sum as total_energy_j).
string[] motor_names
float64[] motor_energy_j

# Stamp of the last motor sample integrated.
builtin_interfaces/Time last_sample
# Motor-state messages dropped so far (NaN, size mismatch, stamp going backwards).
uint32 dropped_messages

# Energy monitor node (nodes/src/bin/cricket_energy_monitor.rs), thesis 9.1-9.2: integrates
# every motor's drawn energy (eq. 6.2/6.3 from measured voltage and current) and keeps the
# whole-negotiation window E_Rw and the rear-body window E_Rr. The motor resistances come
# from params/motors.yaml (`motor.leg.resistance_ohm`, `motor.track.resistance_ohm`), which
# the node reads too.
cricket_energy_monitor:
  ros__parameters:
    # How often the energy state is published, on the node's clock (sim time with
    # use_sim_time) [Hz]; it is also published on every negotiation event. 50 Hz: every
    # 5 mm of travel at the thesis's rolling speeds (~0.25 m/s), and every 25 control
    # periods of the 2 ms sim step (9.1), so the transition node decides within 20 ms of
    # a threshold crossing.
    publish_rate_hz: 50.0
    # A gap between motor samples longer than this is reported [s]: 50 periods of the 2 ms
    # control step (9.1); shorter hiccups are normal DDS jitter.
    max_gap_s: 0.1
    # How far behind the newest motor sample an event's stamp may be and still open or
    # close its window at its own stamp [s]. Events and motor states travel on different
    # topics; 2 s covers any delivery delay seen on loopback (first messages after
    # matching take ~0.1 s, see shared/notes/platform-facts.md) with a wide margin.
    event_lookback_s: 2.0
    # Motors whose name contains this are track motors (urdf/cricket.urdf names the track
    # joints `FL_track` ...) and use motor.track.resistance_ohm; the others are leg motors
    # and use motor.leg.resistance_ohm.
    track_motor_match: "_track"
    # History depth of the energy_state publisher: rclpy's default 10 in real time; in
    # lockstep one state per control period (~1 kHz of wall time) goes to `cricket
    # negotiate`, whose summary needs the one at the end of the negotiation, so 1000
    # (about a second of a reader's lag; ~0.5 MB).
    energy_state_depth: 1000
    # Lockstep (`cricket negotiate`): how long [s, wall] a motor state waits for the
    # negotiation events it counts (`MotorStates.events_published`) before it is integrated
    # anyway, with a warning (that run is not reproducible). The sim sends a period's events
    # just before its motor state, so they take milliseconds; only a lost one waits this
    # long. 10 s: far beyond any delay seen, short beside a stuck run's 120 s input wait.
    lockstep_input_wait_s: 10.0

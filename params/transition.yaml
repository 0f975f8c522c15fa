# Transition node (thesis 9.2, Fig. 9-2): read by `locomotion::transition::TransitionParams`
# (section `transition`) for node /cricket_transition. The thresholds T_wb(h), T_rb(h) are
# not here: they are measured walking energies and live in params/thresholds.yaml, or are
# predicted from the model (`thresholds_source`).
/**:
  ros__parameters:
    # Where T_wb(h), T_rb(h) come from: `table`, the walking energies `cricket calibrate`
    # measured in the sim (thesis 9.4; `thresholds_file`), or `predicted`, the energy of
    # the planned gait from the model alone for any height the planner can plan (9.6;
    # `cricket predict`; the node plans the gait when it learns the step, seconds of wall
    # time). The table is the thesis's method, so it is the default.
    thresholds_source: table
    # Wall-clock period [s] after which the node repeats its track command if it has sent
    # none (it answers every odometry message otherwise). It gets a lockstep sim going
    # when its first state was published before the node had matched (that message is
    # lost; the sim would wait its lockstep_wait_s), and keeps a real-time sim's watchdog
    # fed. 50 ms: 5 control periods of the sim (params/sim.yaml, 10 ms).
    cmd_keepalive_s: 0.05
    # Lockstep (`cricket negotiate`): how long [s, wall] the node waits for a period's inputs
    # (its events, the energy state of the period before, the gait status of the period)
    # before it answers it anyway (with a warning: that run is not reproducible). The gait
    # node plans a whole gait (seconds of wall time, more on a loaded machine) before its
    # first answer, so 120 s: only a dead or stuck node reaches it (and `cricket negotiate`
    # reports a dead one by name).
    lockstep_input_wait_s: 120.0
    transition:
      # Switching on. `cricket negotiate --no-transition` sets it false: rolling only, the
      # comparison runs of Fig. 9-6..9-8.
      enabled: true
      # Track (belt) speed while rolling [m/s]. The thesis gives no speed for Cricket in
      # V-REP (the 3-5 m/s of ch. 6 belong to the one-wheel model). 0.2 m/s is a careful
      # approach speed for a 22 kg tracked robot at a step, inside the 0.25 m/s at which
      # the rapier rig climbed 0.2 m steps (shared/notes/platform-facts.md).
      rolling_speed_m_per_s: 0.2
      # Backing-up speed in the preparation phase [m/s]: half the rolling speed, a slow,
      # controlled move away from the riser (9.5 gives no number).
      preparation_speed_m_per_s: 0.1
      # Distance backed up [m]: 9.5, "move backward for a small distance to make rear
      # tracks get apart from the step". 0.01 m: enough for the tracks pressed against the
      # riser to be clear of it, and the gap the whole-body gait is planned for (params/
      # gait.yaml start_gap_m, thesis Fig. 8-3: the gait "starts right in the front of the
      # negotiating step"); every extra mm stretches the rear legs at the first touchdown
      # (docs/gait-tuning.md, "Backing-up distance").
      preparation_distance_m: 0.01
      # Then stand still this long [s] before asking for the gait, so it is planned from a
      # settled state: 0.5 s, the settle time `cricket calibrate` measures the thresholds
      # with (params/gait.yaml calibration_settle_s), so walking starts as it was measured.
      preparation_settle_s: 0.5
      # Backing up that has not covered the distance in this time [s] stops the robot:
      # 100x the nominal 0.1 s (0.01 m at 0.1 m/s), so only a robot that cannot back up at
      # all is stopped.
      preparation_timeout_s: 10.0
      # The gait node must report the requested gait running within this time [s] of
      # simulated time (it plans before it moves; a gait refusing the step answers FAILED).
      gait_start_timeout_s: 5.0
      # Stall: while a negotiation is under way, rolling that advances less than
      # stall_distance_m [m] in stall_time_s [s] is a failed negotiation (thesis 9.3:
      # rolling cannot traverse steps above 3 h_t "due to the track traction forces
      # limitation"; the tracks spin against the riser). 1 cm in 10 s: far below any
      # climbing progress at 0.2 m/s, long enough for a slow climb over the edge.
      stall_distance_m: 0.01
      stall_time_s: 10.0
      # Confirmation window against needless switching (WorkPartner; the authors' earlier
      # paper proposed a time window on the threshold crossing). Off by default, as the
      # thesis's Fig. 9-2 has none. kind: "off", "time" (the crossing must hold
      # duration_s [s]) or "distance" (... while the robot rolls distance_m [m] forward).
      # The lengths are used only when their kind is chosen. Neither is a thesis value:
      # 1 s lets a short power spike at the riser pass; 0.05 m is about a sixth of a
      # track's length (0.32 m), a short roll that often ends a nearly done negotiation.
      confirmation:
        kind: "off"
        duration_s: 1.0
        distance_m: 0.05

# `cricket negotiate` (nodes/src/cli/negotiate.rs): how the four nodes are run and supervised.
/cricket_negotiate:
  ros__parameters:
    negotiate:
      # A run that has not finished after this much simulated time [s] is a failure. The
      # authors' whole-body gait took about 36-42 s (AIM 2016 / CLAWAR 2016, thesis-map
      # notes); this project's gait takes about 196 s at h_t (`cricket calibrate`, slower
      # joint accelerations), plus the approach, the rolling until the energy rule fires
      # and the preparation: 600 s leaves room for all of it.
      sim_time_limit_s: 600.0
      # Wall-clock limit of a run [s] (lockstep runs far faster than real time; this only
      # catches a graph that stopped advancing).
      wall_time_limit_s: 600.0
      # Time [s, wall] for the graph to come up: the first locomotion mode and energy state
      # received. DDS discovery takes about 0.1-1 s here (platform facts).
      startup_timeout_s: 30.0
      # After SIGTERM a node gets this long [s, wall] to exit before SIGKILL.
      stop_grace_s: 3.0
      # After the negotiation is finished, keep listening this long [s, wall] for the last
      # energy state (the monitor publishes one on the FINISHED event).
      settle_s: 0.5
      # History depth of this command's energy_state reader: the lockstep monitor publishes
      # one state per control period (100 Hz of sim time, ~1 kHz of wall time), and the
      # summary needs the one at the end of the negotiation; 1000 covers a second of lag.
      energy_depth: 1000
      # Extra `--ros-args` arguments of each node, so the launch contract can follow the
      # nodes without code changes. The step height is passed to the sim as
      # `-p sim.step.height_m:=H` and every node gets `-p use_sim_time:=true`.
      # In lockstep the energy monitor, gait and transition get `-p lockstep:=true` too, and
      # the sim the peers to wait for (`lockstep_peers`). lockstep_wait_s: the sim waits this
      # long [s, wall] for a period's answer; the gait node plans a whole gait before its
      # first answer (seconds), so 120 s, as lockstep_input_wait_s above.
      # lockstep_pipelined: the sim steps a period while the controllers answer the state
      # before it (a one-control-period actuation delay; the gait node gets
      # lockstep_lookahead_s = sim.control_period_s and commands the plan at the time its
      # targets act). Measured: h_t with transition 228 s of sim in 33.3 s wall (6.9 x)
      # against 43.4 s (5.3 x) without, same modes within 10 ms, energy within 0.2 %; the
      # rolling-only h_t run gave the same numbers to the last digit.
      # lockstep_settle_s 0: the sim's first state goes out once every reader of it has
      # matched on the sim's side; a reader that matches the writer a moment later still gets
      # it (reliable: the writer resends what the reader acknowledges missing), and every node
      # of this graph waits for a period's inputs by stamp, so late is not lost or reordered.
      # Measured on the 3 h_t case: the same numbers as with the sim's default 0.3 s, 0.3 s
      # less wall time.
      sim_args: ["-p", "lockstep:=true", "-p", "lockstep_wait_s:=120.0", "-p", "lockstep_pipelined:=true", "-p", "lockstep_settle_s:=0.0"]
      energy_monitor_args: []
      gait_args: []
      transition_args: []

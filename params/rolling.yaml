# One-wheel rolling model of the thesis, chapter 4 (eq. 4.1-4.45), used for the chapter 6
# energy maps. Read by `locomotion::rolling::RollingParams::load` (section `rolling`).
# The thesis gives r_w, the corner-arc rule, the voltage-law form, the slip threshold and the
# track friction; everything else is chosen here and says why. Nothing is tuned to make a
# figure come out: change a value and the maps change with it.
/**:
  ros__parameters:
    rolling:
      # Wheel radius r_w [m]: Table 5-2, "r_w = 0.098 m based on Cricket's track design".
      wheel_radius_m: 0.098
      # One wheel's share M of the vehicle mass [kg]. The thesis gives no mass; the load is
      # spread evenly on four wheels (ch. 4 assumption), and 30 kg is the vehicle of the
      # rapier rig measured for this project (shared/notes/platform-facts.md: 10 kg body,
      # four 5 kg legs), so M = 30 / 4. The chapter 4-6 study keeps it although
      # urdf/cricket.urdf now weighs the author's 22.334 kg: docs/chapter-6-mass.md says why.
      mass_kg: 7.5
      # Inertia I of the rotating wheel about its axle [kg m^2]: the driven track and drums,
      # taken as a thin ring of 1.5 kg at r_w: I = 1.5 * 0.098^2. The thesis gives none.
      wheel_inertia_kg_m2: 0.0144
      # Contact spring k [N/m]. The point-contact model is only meaningful while the
      # deflection stays small against r_w. The largest deflection of the study is the
      # wheel running into the riser at the top speed, about v sqrt(M / k); keeping it
      # under a quarter of r_w at 5 m/s needs k > M (5 / 0.0245)^2 = 3.1e5. (A first
      # choice of 1.5e4, 4.9 mm static sag, let the wheel sink 9 cm into the riser at
      # 5 m/s and stall there.) Static deflection M g / k = 0.25 mm.
      stiffness_n_per_m: 300000.0
      # Contact damper c [N s/m]: 0.2 of critical damping, 2 * 0.2 * sqrt(k M) = 600; a
      # rubber-like loss. It is the only rolling resistance of the model (thesis ch. 4:
      # "only the rolling resistance due to the wheel deformations is considered").
      damping_n_s_per_m: 600.0
      # Static friction coefficient [-]: 0.87, the track-terrain friction of thesis 7.4.
      friction_static: 0.87
      # Dynamic (sliding) friction coefficient [-]: the thesis uses one without a value;
      # 0.7 (80 % of static) is typical of rubber on a hard dry surface.
      friction_dynamic: 0.7
      # Slip speed scale [m/s]: thesis 4.1, "no slippage when v_contact is smaller than
      # 0.001". Used as the width of the static-to-dynamic blend and of the friction
      # direction's regularisation (see rolling/contact.rs).
      slip_speed_m_per_s: 0.001
      # Proportional gain K_p of the voltage law, eq. 4.2 [V per m/s]. The thesis gives no
      # number; 20 V per m/s means a 1 m/s speed error nearly saturates the 24 V driver.
      speed_gain_v_s_per_m: 20.0
      # The height term of eq. 4.2, "300 h^2" [V s / m^3]: thesis value.
      height_gain_v_s_per_m3: 300.0
      # Corner-arc radius r_c as a share of the step height: thesis ch. 4, r_c = 0.01 h.
      corner_radius_per_height: 0.01
      # Distance d from the start frame G to the step riser [m]: Table 5-2, d = 4 r_w.
      # The wheel starts at x(0) = r_w (thesis 4.1).
      step_distance_m: 0.392
      # The negotiation ends when the wheel centre is this far past the riser [m]: one r_w,
      # the whole wheel standing on the step. The thesis does not say where t_r stops; this
      # makes the rolled distance d for every height (the flat case rolls the same length).
      end_past_riser_m: 0.098
      # Number of other wheels pushing through the body, eq. 4.8 (quadruped) [-].
      other_wheels: 3.0
      # Gravity g: params/sim.yaml sim.gravity_m_s2 (written once, for every model).
      # The study's ranges, thesis 6.1: h in [0, 0.392] m (4 r_w), desired speed 3..5 m/s.
      # Inputs outside them are rejected as errors.
      max_step_height_m: 0.392
      min_speed_m_per_s: 3.0
      max_speed_m_per_s: 5.0
      # A run that has not reached the end by this time is reported as stuck [s]. At 3 m/s
      # the flat run takes 0.13 s; 10 s is far beyond any climb that succeeds.
      time_limit_s: 10.0
      # Integrator: Dormand-Prince 5(4) local tolerances and the largest step [s]. The
      # convergence test halves the tolerances and checks t_r and E move by < 0.1 %.
      rtol: 1.0e-7
      atol: 1.0e-9
      max_step_s: 0.002
      # The wheel's drive motor, on the joint side of its gearbox (locomotion::motor).
      # The thesis says its motor values are "based on the motor design of Cricket" but
      # prints none. Chosen: a 24 V brushed motor, K_t = K_emf (SI units, an ideal motor;
      # the energy balance needs it), R = 0.3 ohm, gear 15:1. Two requirements set it:
      # - top speed: no-load speed 24 / (15 * 0.025) = 64 rad/s = 6.0 m/s at r_w, above
      #   the study's 5 m/s;
      # - climbing: a step above the rolling radius is climbed by friction on the riser,
      #   which needs the wheel torque to lift the wheel's own load, tau / (r_w - M g/k) >
      #   M g, i.e. tau > 6.9 N m (the thesis reports rolling energies for every height up
      #   to 4 r_w, so its wheel did climb). The 30 A driver limit gives 11.25 N m. (A
      #   first choice of 10:1 and 20 A, 5 N m, stalled at the riser of every step above
      #   the rolling radius.)
      motor:
        resistance_ohm: 0.3
        torque_constant_nm_per_a: 0.025
        back_emf_v_s_per_rad: 0.025
        gear_ratio: 15.0
        voltage_limit_v: 24.0
        current_limit_a: 30.0

# Peristaltic step-climbing gait of the 3-link leg with a wheel, thesis 5.2 (Fig. 5-3), and
# its energy by eq. 6.3, for the chapter 6 comparison with rolling. The leg itself (Table
# 5-2 lengths, masses) is params/walking_leg.yaml; the motors are params/motors.yaml
# (`motor.leg` for every joint, see locomotion/src/walking/mod.rs). Read by
# `locomotion::walking::WalkingParams` (section `walking`).
/**:
  ros__parameters:
    walking:
      # Hip (joint 1) x position [m]: above the wheel's start, x = r_w, the start of the
      # rolling model (thesis 4.1: x(0) = r_w), so both modes start from the same place.
      hip_x_m: 0.098
      # Position 2 of the wheel stepping phase (Fig. 5-3b): the wheel is lifted to the step
      # height while moving this far forward of position 1 [m]. The thesis draws position 2
      # above position 1; lifting straight up would fold the leg completely at h = 4 r_w
      # (hip at h_B = 5 r_w, wheel centre at h + r_w = 5 r_w), a singular pose. One r_w
      # forward keeps the wheel's front one r_w clear of the riser.
      lift_forward_m: 0.098
      # Wheel bottom above the step top at position 2 [m]: the thesis lifts it "to the same
      # height as the step" (0); 10 mm keeps the wheel clear of the corner on the straight
      # path from 2 down to 3 (a test checks the wheel never enters the step).
      lift_clearance_m: 0.01
      # Position 3: the wheel centre this far past the riser [m], one r_w: the whole wheel
      # stands on the step, as at the end of the rolling model.
      place_past_riser_m: 0.098
      # Share of the leg cycle's duration t_w spent in the wheel stepping phase [-]; the
      # rest is the body moving phase. The thesis gives no split; equal halves.
      stepping_time_share: 0.5
      # Share of the stepping phase spent lifting (1 -> 2); the rest pushes forward (2 -> 3).
      lift_time_share: 0.5
      # The part of the body this leg moves in the body moving phase [kg]: "the
      # corresponding one quarter of the body" (5.2), a quarter of the 10 kg body of the
      # 30 kg vehicle the chapter 4-6 study keeps (params/rolling.yaml). Lumped at the hip.
      body_share_mass_kg: 2.5
      # Samples per trajectory segment for the energy integral (composite Simpson, even).
      # The convergence test doubles it and checks the energy moves < 0.1 %.
      samples_per_segment: 400
      # Gravity g: params/sim.yaml sim.gravity_m_s2 (written once, for every model).

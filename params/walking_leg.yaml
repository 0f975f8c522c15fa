# The 3-link leg with a wheel of thesis 5.2 (Fig. 5-3a, Table 5-2): the walking model of
# the energy evaluations of chapter 6, built by locomotion::chains::walking_leg.
# Lengths are multiples of the wheel radius r_w, as Table 5-2 gives them.
# Frames: x forward, y left, z up; the hip (joint 1) on the body, the leg hanging along -z
# at zero joint angles, all three joint axes along +y (the leg moves in the x-z plane).
/**:
  ros__parameters:
    walking_leg:
      # r_w: thesis 5.2, "r_w = 0.098 m based on Cricket's track design".
      wheel_radius_m: 0.098
      # l_1 = 3 r_w, Table 5-2 (leg link 1, hip to knee).
      link1_length_rw: 3.0
      # l_2 = 3 r_w, Table 5-2 (leg link 2, knee to wheel axle).
      link2_length_rw: 3.0
      # h_B = 5 r_w, Table 5-2 (body height).
      body_height_rw: 5.0
      # d = 4 r_w, Table 5-2 (horizontal distance from frame G to the step).
      step_distance_rw: 4.0
      # h = 2 r_w, Table 5-2 (step height).
      step_height_rw: 2.0
      # The thesis gives no masses. Chosen to match the 5 kg leg of the 30 kg vehicle the
      # chapter 4-6 study keeps (params/rolling.yaml, mass_kg), lumped onto the model's three
      # bodies: link 1 = shoulder 1.0 + thigh 1.1 kg, link 2 = shank 1.1 +
      # distal segment with track module 1.6 kg, wheel = the 0.2 kg sprocket.
      link1_mass_kg: 2.1
      link2_mass_kg: 2.7
      wheel_mass_kg: 0.2
      # Links are uniform solid cylinders along the leg (chosen: 30 mm diameter, the size
      # of the actuator housings), the wheel a uniform solid disc of this width (chosen as
      # the URDF's 0.05 m track belt width).
      link_radius_m: 0.015
      wheel_width_m: 0.05

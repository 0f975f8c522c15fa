# The terrain maps of issue 21, read by `cricket sim rolling-study --map` and
# `cricket decision-map`: step height x terrain friction (floor and step alike).
/**:
  ros__parameters:
    maps:
      # Friction coefficients of the grid [-]: 0.6 (rubber on wet or dusty concrete) to 1.5
      # (soft rubber on dry rough concrete or carpet), around the thesis's 0.87 (7.4); the
      # range and the 10 values are issue 21's.
      frictions: [0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]
      rolling:
        # h_t / 4 .. 4 h_t in quarter track heights (issue 21): from well below the 0.6 h_t
        # that rolls at 0.87 to the thesis's highest step.
        heights_in_track_heights: [0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.25, 3.5, 3.75, 4.0]
        # Each edge in friction (front pair up, whole robot up, legs leaving home) is
        # bisected between grid values until its bracket is at most this wide [-] (issue 21).
        edge_resolution: 0.01
      decision:
        # The heights of the threshold table, h_t .. 4 h_t in quarter steps (13).
        heights_in_track_heights: [1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.25, 3.5, 3.75, 4.0]

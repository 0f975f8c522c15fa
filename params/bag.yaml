# Bag recording (`cricket bag record`): how MCAP chunks are cut and compressed.
# Read by nodes/src/bag/writer.rs (WriterOptions::from_params) for node /cricket_bag.
/**:
  ros__parameters:
    bag_writer:
      # Uncompressed bytes per MCAP chunk. 768 KiB is the default chunk size of the MCAP C++
      # writer that rosbag2_storage_mcap (Jazzy) uses, so our chunks match `ros2 bag record`.
      # It is also the memory bound of the recorder (one open chunk).
      chunk_size_bytes: 786432
      # What a recorder killed with SIGKILL (OOM killer, power cut) may lose: the open chunk,
      # which the writer closes and hands to the OS before it holds more than max_loss_bytes
      # of messages or its first message is older than max_loss_s less two check periods.
      # 1 s or 1 MB, whichever comes first (issue 20).
      max_loss_s: 1.0
      max_loss_bytes: 1000000
      # How often (s) the recorder asks the writer whether its open chunk has grown too old.
      # 50 ms keeps the age rule within 0.1 s of max_loss_s at 20 wake-ups a second.
      flush_check_period_s: 0.05
      # zstd: what rosbag2's MCAP plugin uses by default; every reader we test (rosbags,
      # mcap, ros2 bag) decodes it.
      compression: zstd
      # 0: compress on the recording thread. The machines have 2 cores and DDS needs the
      # other one; at 1 kHz the compression load is small (see bags/README.md).
      compression_threads: 0
    bag_recorder:
      # Samples each generic subscription keeps (KEEP_LAST depth). At 1 kHz this is 1 s of
      # joint states: the reader side never drops while the writer thread is busy with a
      # chunk (chosen, measured loss-free in scripts/interop/test_bags.py).
      history_depth: 1000
      # How often (s) the recorder looks for new publishers and closes old chunks.
      discovery_period_s: 0.2
      # Messages queued between the DDS readers and the bag writer (memory bound: at most
      # this many messages in flight).
      queue_capacity: 10000
      # With --use-sim-time: /clock messages remembered (with their arrival stamps) to give
      # each sample the sim time of its arrival. 1000 covers 1 s of a 1 kHz clock, far more
      # than a reader task ever lags.
      sim_clock_history: 1000
    bag_player:
      # Samples each replay publisher keeps (KEEP_LAST depth), as for the recorder.
      history_depth: 1000
      # /clock rate (Hz) while playing: 40 Hz is the default of `ros2 bag play --clock`.
      clock_rate_hz: 40.0
      # Longest wait (s) for subscribers with --wait-for-subscribers.
      wait_for_subscribers_timeout_s: 10.0

# Bag recording (`cricket bag record`): how MCAP chunks are cut and compressed.
# Read by nodes/src/bag/writer.rs (WriterOptions::from_params) for node /cricket_bag.
/**:
  ros__parameters:
    bag_writer:
      # Uncompressed bytes per MCAP chunk. 768 KiB is the default chunk size of the MCAP C++
      # writer that rosbag2_storage_mcap (Jazzy) uses, so our chunks match `ros2 bag record`.
      # It is also the memory bound of the recorder (one open chunk).
      chunk_size_bytes: 786432
      # A chunk whose first message is this old (s) is closed and written out even if not
      # full. Chosen so that a recorder killed with SIGKILL loses at most about 1 s of data.
      max_chunk_age_s: 1.0
      # zstd: what rosbag2's MCAP plugin uses by default; every reader we test (rosbags,
      # mcap, ros2 bag) decodes it.
      compression: zstd
      # 0: compress on the recording thread. The machines have 2 cores and DDS needs the
      # other one; at 1 kHz the compression load is small (see bags/README.md).
      compression_threads: 0

# helmsman-recorder service configuration. Every key is optional (the values below are the
# defaults); an unknown key, wrong type or out-of-range value exits with code 2.
#
# The MCAP file (created with its folder). ./helmsman up --record and scenario run --record
# set it to the run folder's recording.mcap. Later parts (split_*) are recording.1.mcap, ...
output: recording.mcap

# Contract topics to record; an empty list records every topic (camera frames only with
# `camera: true`, since they are about 2 MB each).
topics: []
camera: false

compression: zstd        # chunk compression: zstd | lz4 | none
chunk_bytes: 1048576     # a chunk is written once its records reach this size [bytes], 1024..2^28
flush_period_s: 1.0      # ... and at least this often, so a kill loses at most this much [s], 0.05..60
split_bytes: 0           # start a new file beyond this size [bytes]; 0 = never
split_s: 0.0             # start a new file after this much recorded time [s]; 0 = never

# Read by the service skeleton (every service has them):
heartbeat_period_s: 0.5  # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0              # DDS domain id, 0..232 (--domain overrides)

# helmsman-bridge service configuration: the live view for Foxglove (File > Open connection >
# Foxglove WebSocket, ws://localhost:8765). Every key is optional (the values below are the
# defaults); an unknown key, wrong type or out-of-range value exits with code 2.
#
# Where the WebSocket server listens. 127.0.0.1 keeps the live view on this host; 0.0.0.0
# offers it to the network (the protocol has no authentication).
bind_address: 127.0.0.1
port: 8765               # TCP port, 1..65535

# Contract topics to offer; an empty list offers every topic the contract lists the bridge
# on (camera frames only with `camera: true`, since they are about 2 MB each).
topics: []
camera: false

# A client whose unsent data exceeds this misses messages until it catches up; the same
# bound holds for samples waiting for the I/O thread [bytes], 65536..2^32.
max_pending_bytes: 8388608

# Read by the service skeleton (every service has them):
heartbeat_period_s: 0.5  # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0              # DDS domain id, 0..232 (--domain overrides)

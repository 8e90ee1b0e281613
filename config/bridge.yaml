# helmsman-bridge service configuration: the live view for Foxglove (File > Open connection >
# Foxglove WebSocket, ws://localhost:8765; layout deploy/foxglove/helmsman-layout.json) and
# the web dashboard on the same port (http://localhost:8765/). Every key is optional (the
# values below are the defaults); an unknown key, wrong type or out-of-range value exits
# with code 2.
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

# The 3D scene (/scene, foxglove.SceneUpdate), the map fix (/location, foxglove.LocationFix)
# and the dashboard's GET /state are made this often from the latest samples [Hz], 0.5..30.
scene_rate_hz: 5.0
track_points: 2000       # own-ship track kept, a point per 0.1 m travelled, 2..100000
own_ship:                # the hull as drawn in the scene (the Tito Neri)
  length_m: 0.97         # [m], 0.1..400
  beam_m: 0.30           # [m], 0.05..100
datum:                   # WGS84 of NED x = y = 0: the simulator's scenario origin or the
  latitude_deg: 52.0     # gateway's datum (config/simulator.yaml, config/gateway.yaml) [deg]
  longitude_deg: 4.37    # [deg]
  height_m: 0.0          # [m] above the WGS84 ellipsoid
# The dashboard's page; its directory is served as is (files by name, no subdirectories). A
# relative path is looked up like any config file, then in the source tree.
web_index: web/index.html

# Read by the service skeleton (every service has them):
heartbeat_period_s: 0.5  # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0              # DDS domain id, 0..232 (--domain overrides)

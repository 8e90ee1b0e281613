dds.domain=7
classes_file: config/vessels/classes.yaml
camera_pose: frame
vessel_id: own                # own ship's VesselState.vessel_id
state_timeout_s: 0.5          # max |frame stamp - state stamp| with camera_pose: vessel_state [s], 0.01..60
camera_mount:                 # optical centre on the own ship (camera_pose: vessel_state only)
  x_m: 0.30                   # body x, forward [m]
  y_m: 0.0                    # body y, starboard [m]
  z_m: -0.20                  # body z, down: negative = above the waterline [m]
  yaw_rad: 0.0                # about body z, clockwise seen from above [rad]
  pitch_rad: 0.0              # about the camera's right axis, positive looks up [rad]
max_frame_age_s: 1.0          # frames older than this (stamp vs this host's clock) are dropped [s]
max_frame_lead_s: 0.5         # frames stamped further ahead of this host's clock are dropped [s]
publish_tentative: false      # also publish tracks not yet confirmed (tracker.confirm_hits)
pipeline:
  depth:
    decimation:
      factor: 2               # block size per axis [px], 1..8
      min_depth_m: 0.28       # nearer depths dropped (D435i min-Z) [m]
      max_depth_m: 16.0       # farther depths dropped (the D435i reports to ~16 m) [m]
    spatial:
      enabled: true
      alpha: 0.5              # weight of the new pixel in the recursion [0..1]
      delta_m: 0.02           # edge threshold at zero range [m]
      delta_per_range2: 0.008 # extra edge threshold per squared metre of range [1/m]
      iterations: 2           # horizontal + vertical sweeps [count]
    temporal:
      enabled: false          # off: it lags moving vessels
      alpha: 0.4              # weight of the new frame [0..1]
      delta_m: 0.05           # change threshold at zero range [m]
      delta_per_range2: 0.008 # [1/m]
    hole_fill:
      enabled: true
      max_run_px: 4           # longest hole filled [px of the decimated image]
  water:
    refine: true
    inlier_band_m: 0.04       # points this close to the prior plane fit it [m]
    max_range_m: 12.0         # farther points not used [m]
    stride_px: 3              # every n-th pixel per axis [px]
    min_inliers: 200          # fewer: keep the prior [count]
    max_tilt_rad: 0.12        # larger tilt of the fit (and RANSAC's axis tolerance) [rad]
    max_height_change_m: 0.08 # larger move of the plane: rejected [m]
    ransac_distance_m: 0.02   # RANSAC inlier distance (PCL SACSegmentation) [m]
    ransac_iterations: 100    # RANSAC hypotheses [count]
  detector:
    min_height_m: 0.03        # above the water = standing on it [m]
    max_height_m: 5.0         # higher: not a vessel [m]
    link_delta_m: 0.10        # neighbour depth difference that still links [m]
    link_delta_per_range2: 0.01  # ... plus this times range squared [1/m]
    flat_link_height_m: 0.015 # height difference of one flat deck [m]
    flat_link_max_jump_m: 0.6 # largest depth jump along a deck [m]
    min_pixels: 8             # smaller objects are noise [decimated px]
    open_width_px: 1          # opening of the standing mask, horizontal element (OpenCV); 1 = off [decimated px]
    min_peak_height_m: 0.05   # an object reaches this height somewhere [m]
    merge_gap_m: 0.10         # components this close in the bird's-eye view merge [m]
    stacked_merge_gap_m: 1.0  # superstructure behind a hull face merges up to this [m]
    stacked_min_column_overlap: 0.7  # share of the narrower's columns [0..1]
    colour:
      hull_band_max_height_m: 0.08   # hull-side pixels are below this height [m]
      min_saturation: 0.06           # greyer pixels do not vote [chroma units]
      max_hue_difference_rad: 0.35   # farther from every class's hue: no vote [rad]
      min_vote_fraction: 0.2         # fewer votes for the leader: unknown [0..1]
  roi:
    min_height_m: 0.03        # lower cloud points are water [m]
    max_height_m: 5.0         # higher points are not a vessel [m]
  cloud:                      # PCL filters on each detection's cloud
    outlier_removal: true     # StatisticalOutlierRemoval
    outlier_mean_k: 8         # neighbours [count]
    outlier_stddev_mul: 2.5   # drop above mean + this many sigmas [sigmas]
    euclidean_clustering: false # EuclideanClusterExtraction: keep the largest cluster (off: see README)
    cluster_tolerance_m: 0.08   # at zero range [m]
    cluster_tolerance_per_range2: 0.004  # extra per squared metre of range [1/m]
    max_points: 600           # larger clouds thinned evenly first [count]
  shape:                      # class from shape and size, not paint
    enabled: true             # false: the detector's hull-colour class
    min_points: 20            # fewer cloud points: unknown [count]
    min_width_m: 0.18         # narrower across the view: buoy, post [m]
    max_length_m: 2.4         # longer footprint: quay, pontoon [m]
    min_top_m: 0.07           # lower top (95th percentile height): debris [m]
    max_top_m: 0.55           # higher: not a vessel of the table [m]
    top_sigma_m: 0.05         # spread of the measured top about the class's [m]
    max_fit_cost: 90.0        # best fit worse than this: unknown [cost units]
    max_flat_top_share: 0.95  # this share of azimuth bins at the top: a wall or box [0..1]
    flat_top_tolerance_m: 0.03  # within this of the top [m]
    flat_top_min_bins: 8      # bins of two processed pixels needed to judge [count]
    flat_top_min_width_m: 0.45  # ... and wider than this (bow-on vessels show a flat top) [m]
    fragment_pad_m: 0.3       # a smaller vessel report within a larger one's footprint + this: unknown [m]
  cluster:
    half_length_weight: 1.0   # radius term w_L * L/2 (paper 0) [count]
    half_beam_weight: 1.0     # radius term w_B * B/2 (paper 1) [count]
    margin_m: 0.05            # [m]
    noise_sigmas: 2.0         # stereo noise allowance [sigmas]
    noise_per_range2: 0.0036  # stereo depth noise k in sigma = k r^2 [1/m]
    max_height_of_freeboard: 4.0  # higher points are outliers [freeboards]
  bearing:
    coarse_step_rad: 0.0873   # full-circle heading grid (5 deg) [rad]
    fine_step_rad: 0.0044     # finest refinement (0.25 deg) [rad]
    max_bins: 40              # azimuth bins of the range profile [count]
    side_low_m: 0.03          # hull side starts at this height [m]
    side_top_of_freeboard: 0.85        # and ends at this fraction of the freeboard
    superstructure_of_freeboard: 1.25  # superstructure above this [freeboards]
    min_superstructure_points: 6       # fewer: bow/stern cue unused [count]
    range_sigma_floor_m: 0.02          # profile noise floor [m]
    range_sigma_per_range2: 0.002      # profile noise per squared metre [1/m]
    extent_sigma_px: 1.0               # silhouette edge noise [decimated px]
    huber_k: 2.0                       # robust loss knee [sigmas]
    profile_weight: 12.0               # profile's weight vs one edge term [count]
    superstructure_weight: 1.0         # [count]
    pose_iterations: 3                 # centre updates per heading [count]
    refined_basins: 4                  # grid minima refined [count]
  measurement:
    position_sigma_floor_m: 0.03       # single-frame position sigma at zero range [m]
    position_sigma_per_range2: 0.002   # ... plus this times range squared [1/m]
  tracker:
    accel_sigma_m_s2: 0.3       # white-acceleration process noise [m/s^2]
    initial_speed_sigma_m_s: 1.0  # velocity sigma of a new track [m/s]
    gate_chi2: 11.8             # Mahalanobis gate, 2 dof [dimensionless]
    confirm_hits: 3             # hits to confirm a track [count]
    max_tentative_misses: 1     # a tentative track missed this often is dropped [count]
    max_coast_s: 1.0            # a confirmed track without a hit this long is dropped [s]
    max_unseen_coast_s: 120.0   # a slow established track out of view is held this long [s]
    max_unseen_moving_coast_s: 20.0  # one under way out of view coasts on its velocity this long [s]
    established_hits: 20        # hits that establish a slow track (held out of view) [count]
    fragment_pad_m: 0.3         # a detection within an established footprint + this is a fragment [m]
    heading_gain: 0.4           # weight of a new heading measurement [0..1]
    size_gain: 0.2              # weight of a new size measurement [0..1]
    min_speed_for_course_m_s: 0.08  # faster tracks take bow/stern from their course [m/s]
    sure_flip_margin: 4.0       # hull-shape bow/stern choices above this are kept [cost units]
  min_cluster_points: 5         # fewer points after clustering: no estimate [count]
heartbeat_period_s: 0.5       # helmsman/service_status period [s], 0.05..10
dds:
  domain: 0                   # DDS domain id, 0..232 (--domain overrides)
  shared_memory: true         # same-host shared-memory transport (camera frames use it)

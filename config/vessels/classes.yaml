# Vessel class dimensions and paint, one entry per class the paper's detector knows
# (tugboat, offshore vessel). Used by the synthetic camera (shapes, colours) and by
# perception (median clustering keeps points within half the class beam of the median).
# Model scale (about 1:30, like the TU Delft basin fleet). Lengths in metres, colours RGB 0-255.
tugboat:
  # Tito Neri class: 0.97-0.98 m x 0.30-0.33 m (lab documentation, see tito_neri.md).
  length_m: 0.97
  beam_m: 0.30
  # Freeboard and deckhouse sizes are our estimates from photos of the lab model.
  hull_height_m: 0.10
  superstructure_length_m: 0.30
  superstructure_beam_m: 0.20
  superstructure_height_m: 0.18
  superstructure_offset_x_m: 0.15   # wheelhouse forward of midships, as on harbour tugs
  hull_rgb: [200, 40, 35]           # red hull
  superstructure_rgb: [235, 235, 230]
offshore:
  # Offshore supply vessel model: assumed 1.50 m x 0.33 m (a ~45 m x 10 m PSV at 1:30);
  # no published figure for the paper's model, so this is an estimate.
  length_m: 1.50
  beam_m: 0.33
  hull_height_m: 0.12
  superstructure_length_m: 0.40
  superstructure_beam_m: 0.28
  superstructure_height_m: 0.20
  superstructure_offset_x_m: 0.45   # accommodation block forward, open aft deck
  hull_rgb: [30, 60, 140]           # blue hull
  superstructure_rgb: [240, 240, 240]

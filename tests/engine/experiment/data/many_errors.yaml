seed: 1
duration_s: -1
world:
  time_stpe_s: 0.001
  substeps: many
hand:
  left:
    link_lengths_m: [0.045, 0.035]
    tip: {radius_m: 0.5}
object:
  shape: square

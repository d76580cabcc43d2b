%YAML:1.0
---
format: soccer-vision-ball-model
version: 1
description: "one stump"
hog: {window_px: 32, cell_px: 8, block_px: 16, block_stride_px: 8, bins: 9, signed_gradient: 0, energy_cell_px: 8, context: 1.25}
colour: {h_bins: 30, s_bins: 16, v_bins: 16, grey_s: 48, disc_fraction: 0.9, max_distance: 0.4, prototypes: []}
stages:
   - {threshold: 0.5, positive_median: 1.0, stumps: [ 12, 0.25, -1.0, 1.0 ]}

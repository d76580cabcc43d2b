%YAML:1.0
---
# Pipeline config for the Humanoid League frames in ../shared/data/real/bitbots-yoeo (Hamburg
# Bit-Bots' YOEO samples, no camera pose). Tuned once for the source: only the colour ranges differ
# from the defaults.
green:
   h_min: 38
   h_max: 82
   s_min: 75
   s_max: 255
   v_min: 45
   v_max: 245
white:
   h_min: 0
   h_max: 179
   s_min: 0
   s_max: 160
   v_min: 160
   v_max: 255
# The frames have a strong yellow cast: white posts reach S 150, so "coloured" starts higher.
goal_posts:
   # Without a camera pose there is no metric height test to weed out the extra vertical edges.
   value_edges: 0
   hue_saturation_min: 170

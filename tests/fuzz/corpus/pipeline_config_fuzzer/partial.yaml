green: {h_min: 35, h_max: 85}
field_lines:
  min_report_length_m: 0.5

white:
  h_min: 170
  h_max: 10
  v_min: 1e400
ball: [1, 2]
unknown_key: 3

robot_name: "nao \"v6\""
torso_height_m: 0.3
offset_rotation_rad: [0.01, -0.02, 0.005]

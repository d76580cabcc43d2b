%YAML:1.0
---
robot_name: "igus Humanoid Open Platform"
torso_height_m: 0.45000000000000001
neck_in_torso_m: [0, 0, 0.27000000000000002]
head_pitch_in_neck_m: [0, 0, 0.040000000000000001]
camera_in_head_m: [0.050000000000000003, 0, 0.050000000000000003]
camera_mount_pitch_rad: 0
head_yaw_limit_rad: 2
head_pitch_min_rad: -0.59999999999999998
head_pitch_max_rad: 1.2
# Torso-camera offset found by kinematic calibration (rotation: roll, pitch, yaw; Rz*Ry*Rx).
offset_translation_m: [0, 0, 0]
offset_rotation_rad: [0, 0, 0]

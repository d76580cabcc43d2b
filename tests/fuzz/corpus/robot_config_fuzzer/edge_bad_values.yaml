torso_height_m: .nan
neck_in_torso_m: [0, 0]
offset_translation_m: [1e308, 1e308, 1e308]

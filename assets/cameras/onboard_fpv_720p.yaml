# First-person view from under the hub, looking along +x_B.
rig: onboard
width_px: 1280
height_px: 720
fov_y_deg: 75
p_BC: [0.06, 0.0, -0.035]
pitch_down_deg: 12

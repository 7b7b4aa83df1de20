# Small onboard camera sensor (RGB + range) for a controller to read.
rig: onboard
width_px: 64
height_px: 48
fov_y_deg: 75
p_BC: [0.06, 0.0, -0.035]
pitch_down_deg: 12
hud: false  # a sensor's image, for a controller or a policy: nothing drawn over the world

# A small chase camera, so that the video tests render quickly (also under ASan).
rig: chase
width_px: 160
height_px: 90
fov_y_deg: 55
distance_m: 2.2
height_m: 0.9
time_constant_s: 0.35

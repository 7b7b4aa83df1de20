# Default flight-video camera: behind and above the vehicle, smoothed.
rig: chase
width_px: 1280
height_px: 720
fov_y_deg: 55
distance_m: 2.2
height_m: 0.9
time_constant_s: 0.35

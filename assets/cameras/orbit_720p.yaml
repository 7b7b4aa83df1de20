# Slow counter-clockwise orbit around the vehicle.
rig: orbit
width_px: 1280
height_px: 720
fov_y_deg: 50
radius_m: 4.0
height_m: 2.0
rate_rad_s: 0.3

# Fixed camera at a corner of the test area, always looking at the vehicle.
rig: look_at
width_px: 1280
height_px: 720
fov_y_deg: 45
eye_W: [-5.0, -5.0, 3.0]

# Plan view: image right is +x_W, image up is +y_W.
rig: top_down
width_px: 1280
height_px: 720
fov_y_deg: 60
height_m: 8.0

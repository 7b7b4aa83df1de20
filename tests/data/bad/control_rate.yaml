physics_rate_hz: 1000
control_rate_hz: 300

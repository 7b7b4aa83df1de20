reference:
  type: waypoint

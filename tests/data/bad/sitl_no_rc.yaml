controller:
  type: sitl
  stack: betaflight

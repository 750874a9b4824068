planner:
  ros__parameters:
    rate_hz: 20.0
    rate_hzz: 10.0

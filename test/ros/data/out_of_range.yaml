planner:
  ros__parameters:
    rate_hz: -5.0

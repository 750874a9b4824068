planner:
  ros__parameters:
    rate_hz: "fast"

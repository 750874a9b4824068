track_controller:
  ros__parameters:
    no_such_parameter_for_the_planner: 1

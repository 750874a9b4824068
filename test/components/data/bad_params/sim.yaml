# A sim parameter file the schema refuses (ParameterTables.ABadArrayInAParameterFileIsNamed).
sim:
  ros__parameters:
    initial_pose: [0.0, 0.0]

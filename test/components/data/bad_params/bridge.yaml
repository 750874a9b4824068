# A bridge parameter file the schema refuses (ParameterTables.ABadChoiceInAStringArrayIsNamed).
bridge:
  ros__parameters:
    topics: [/odom]
    topic_qos: [fastest]

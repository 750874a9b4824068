# One log record on /rosout, as rcl publishes it (ROS 2 Jazzy rcl_interfaces/msg/Log).

# Severity levels (rcutils' RCUTILS_LOG_SEVERITY_*).
uint8 DEBUG=10
uint8 INFO=20
uint8 WARN=30
uint8 ERROR=40
uint8 FATAL=50

# When the record was made (system time).
builtin_interfaces/Time stamp

# One of the levels above.
uint8 level

# The logger's name (a node's logger: its namespace and name, dots for slashes).
string name

# The text.
string msg

# Where in the source it was logged.
string file
string function
uint32 line

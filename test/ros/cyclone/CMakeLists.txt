# Cyclone DDS interop test (added below)

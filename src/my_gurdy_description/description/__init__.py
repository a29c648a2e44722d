"""The robot description tools: xacro -> URDF generation and checks, the link graph, a URDF reader."""

# What the node is doing: idle, checking, perceiving, planning, executing, succeeded, failed.
string state
string message
# The outcome code of artiplan/outcome.hpp for the last goal (0 while running or on success).
int32 code

# Progress of the target (physics) node.
std_msgs/Header header
uint64 shot_id
# idle, running, done or failed.
string state
# Fraction of the simulated time done, 0..1.
float64 progress
string message

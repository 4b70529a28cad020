# The life of each shot, on /rig/target/status: accepted (by the laser,
# with the shot id every later message of the shot carries), running
# (progress), then exactly one of done or failed (message: why).
# A topic trigger the laser refused is answered refused, with shot_id
# NO_SHOT and the reason; triggers are answered in the order they came.
uint64 NO_SHOT=0
std_msgs/Header header
# run_id * 1000000 + n (n = 1, 2, ... in the run); NO_SHOT: no shot.
uint64 shot_id
# accepted, running, done, failed or refused.
string state
# Fraction of the simulated time done, 0..1.
float64 progress
string message

# An end effector's state, on /robot/end_effector/<side>_gripper/state.
time timestamp
uint32 id
# The flags below are tristate: STATE_FALSE, STATE_TRUE or STATE_UNKNOWN.
uint8 STATE_FALSE = 0
uint8 STATE_TRUE = 1
uint8 STATE_UNKNOWN = 2
uint8 enabled
uint8 calibrated
uint8 ready
uint8 moving
uint8 gripping     # holds an object
uint8 missed       # closed to the end of its travel on nothing
uint8 error
uint8 reverse
float32 position   # percent of the full opening
float32 POSITION_CLOSED = 0.0
float32 POSITION_OPEN = 100.0
float32 force      # percent of the maximum force
float32 FORCE_MIN = 0.0
float32 FORCE_MAX = 100.0
string state       # JSON: further state
string command     # the last command handled, its sender and its sequence
string command_sender
uint32 command_sequence

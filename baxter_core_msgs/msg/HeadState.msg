# The head's state, on /robot/head/head_state.
float32 pan
bool isTurning
bool isNodding
bool isPanEnabled

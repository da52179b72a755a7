# Status of one object, published on /hrc/objects/<object>/status.
Header header
string object       # object name
float64 sim_score   # similarity score of the human's motion towards this object
float64 chance      # estimated chance that the human is going for this object
bool started        # the tracked person started going for the object (intention: Started)
bool done           # the tracked person finished with it (the object rests at its goal)

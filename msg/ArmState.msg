# What a pick_place server's arm is doing: <action>/state, latched, on every change and at 2 Hz
# (the arm's side of a restart: /work/notes/issue-J-arm-contract.md, README "Faults").
Header header
string object     # the object the arm is working on (a goal's, or one it winds down); "" when idle
string phase      # the pick_place phase (as in the feedback); "idle" when idle
bool grasped      # the arm holds the object
bool held         # a hold is on (<action>/hold): the arm does not move
string client     # caller id of the running goal's client; "" when none (idle, or its client is gone)

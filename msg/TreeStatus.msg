# Snapshot of one agent's whole task tree, published every tick on /hrc/<agent>/tree_status.
Header header
string agent          # agent name, e.g. "robot" or "human"
string kind           # robot | human
uint32 index          # agent index: robot-robot ties go to the lower index
uint64 tick           # tick counter of the agent's engine
NodeStatus[] nodes    # every node of the tree, in tree order

# State of one node of an agent's task tree, as seen on one tick.
string name                   # unique node name within the tree
string kind                   # THEN | AND | OR | LEAF
string state                  # INACTIVE | ACTIVE | WORKING | DONE
float64 activation_level      # activation level of the node
float64 activation_potential  # activation potential of the node
string object                 # object the leaf acts on (LEAF only, else empty)
string best_leaf              # leaf holding the maximum potential below this node

# A collision between a robot and a human, published on /hrc/issue (latched): once when it is raised,
# then again with the same id and a fresh stamp every ~issue_repeat (1 s) while it is open, for a
# dialogue that (re)starts meanwhile. Consumers keep one per id.
Header header
string id            # issue id, "<raising agent>-<incarnation>-<n>", unique per run (across restarts)
string node          # the raising robot's leaf
string object        # that leaf's object
string other_node    # the peer's leaf: node itself, or an alternative under the same OR
string other_object  # that leaf's object
string[] agents      # the agents involved: the raising robot first, then the human
string kind          # "collision"

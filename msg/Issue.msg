# A collision between a robot and a human, published on /hrc/issue (one per collision).
Header header
string id            # issue id, "<raising agent>-<n>", unique per run
string node          # the raising robot's leaf
string object        # that leaf's object
string other_node    # the peer's leaf: node itself, or an alternative under the same OR
string other_object  # that leaf's object
string[] agents      # the agents involved: the raising robot first, then the human
string kind          # "collision"

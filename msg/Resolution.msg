# The answer to an Issue, published on /hrc/resolution.
Header header
string issue_id   # id of the Issue this resolves
string node       # the Issue's node
string object     # the Issue's object
string winner     # the agent that keeps the node
string heard      # words heard in the dialogue (empty when nobody answered)

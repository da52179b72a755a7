# One line of the collision dialogue, on /hrc/dialogue (docs/DESIGN.md §5, §7).
# kind is one of the constants below:
#   question   the robot asks about a collision
#   follow_up  the robot asks whether it may take an object the person left
#   said       the robot's other lines: replies, giving the object up
#   heard      what the robot's recogniser heard ('<unclear>': not trusted)
#   answer     what a simulated person said (its own words: ground truth for tests)
# (a string constant takes the rest of its line as its value: no comments after them)
Header header                  # stamp: when it was said or heard
string issue_id                # the issue it belongs to ('' when none)
string speaker                 # who speaks: the robot's agent name, or the person's
string kind                    # one of the constants below
string text                    # the words
string QUESTION=question
string FOLLOW_UP=follow_up
string SAID=said
string HEARD=heard
string ANSWER=answer

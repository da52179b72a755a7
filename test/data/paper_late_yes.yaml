# The paper's run, but the person first says nothing when asked about the cup (the question is
# asked again after the dialogue's answer_timeout, then "yes"): the robot's arm stays held for a
# while (test/fault_kill_fake.test kills robot_tree then, and the restarted tree must take it up).
description: the paper's run, with a late yes
steps:
  - object: cup
    answer: [null, "yes"]
  - object: teapot
  - object: apple
    delay: 1.0
    answer: "no"

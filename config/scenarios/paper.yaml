# The paper's run (§4, §5, Fig. 5), as the human plays it.
# Both go for the cup; asked, the human answers "yes" (the robot keeps it) and takes the teapot.
# Then both go for the apple; asked, the human answers "no" and places it; the robot takes the burger.
# Each step: the object the person goes for once the task allows it, after `delay` seconds, and the
# words said if the robot asks about it (a list gives the answer to a repeated question too).
# Quote answers: YAML reads a bare yes / no as true / false (both are understood).
description: the paper's tea-table run
steps:
  - object: cup
    delay: 1.0          # the robot's tree chooses within a few ticks of starting: it goes first, the
    answer: "yes"       # person a second later (with no delay, a loaded machine let the person win)
  - object: teapot
  - object: apple
    delay: 1.0
    answer: "no"

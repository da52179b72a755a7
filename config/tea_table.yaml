# The paper's tea-table task (Fig. 1): first the drinks, in any order, then the food, in any order.
#   THEN(AND(cup, teapot), AND(apple, burger))
# Positions are in the table frame: origin at the centre of the table top, x from the robot
# towards the human, y to the robot's left, z up; metres. Baxter stands at x < 0.
# The cup and the apple lie nearer the robot than the teapot and the burger, so the robot's
# efficiency ranks the cup before the teapot and the apple before the burger, as in the paper's run.
task:
  name: tea_table
  kind: THEN
  children:
    - name: drinks
      kind: AND
      children:
        - {name: cup, object: cup}
        - {name: teapot, object: teapot}
    - name: food
      kind: AND
      children:
        - {name: apple, object: apple}
        - {name: burger, object: burger}

objects:
  cup:    {start: [-0.15, -0.20, 0.0], goal: [0.00, -0.35, 0.0]}
  teapot: {start: [ 0.20, -0.10, 0.0], goal: [0.00, -0.10, 0.0]}
  apple:  {start: [-0.15,  0.20, 0.0], goal: [0.00,  0.15, 0.0]}
  burger: {start: [ 0.20,  0.25, 0.0], goal: [0.00,  0.35, 0.0]}

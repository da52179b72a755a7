# Four leaves in any order, for two robots and no human (test/two_robots.test).
task:
  name: tidy
  kind: AND
  children:
    - {object: cup}
    - {object: teapot}
    - {object: apple}
    - {object: burger}
objects:
  cup:    {start: [-0.15, -0.20, 0.0], goal: [0.00, -0.35, 0.0]}
  teapot: {start: [ 0.20, -0.10, 0.0], goal: [0.00, -0.10, 0.0]}
  apple:  {start: [-0.15,  0.20, 0.0], goal: [0.00,  0.15, 0.0]}
  burger: {start: [ 0.20,  0.25, 0.0], goal: [0.00,  0.35, 0.0]}

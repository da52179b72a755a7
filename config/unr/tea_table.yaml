# The paper's tea-table task (Fig. 1) in the original UNR task-tree format: first the drinks, in any
# order, then the food, in any order, under a ROOT; one copy per agent, all in this one file.
#   THEN tea_table(AND drinks(cup, teapot), AND food(apple, burger))
# Same tree as ../tea_table.yaml (our nested format); load it with hrc_tree.unr.load_unr.
#
# Entry names are LABEL_T_R_NNN: the label (here our node name, identical in every agent's copy),
# the type digit, the robot digit (agent) and the node number (unique in the file). See README.md.
# Types (mask/type): 0 THEN, 1 OR, 2 AND, 4 ROOT; behaviour leaves 3 BEHAVIOR, 5 PLACE,
#   6 BEHAVIOR_VM (the original's pick-and-place on the vision pipeline), 7 PICK.
# Robots (mask/robot): 0 human, 1 robot (hrc_tree.unr's default agent names, as in the paper).
# The format carries no object poses: pass objects_path=config/tea_table.yaml for the real ones.

NodeList: ['ROOT_4_0_000', 'tea_table_0_0_001', 'drinks_2_0_002', 'cup_6_0_003',
           'teapot_6_0_004', 'food_2_0_005', 'apple_6_0_006', 'burger_6_0_007',
           'ROOT_4_1_008', 'tea_table_0_1_009', 'drinks_2_1_010', 'cup_6_1_011',
           'teapot_6_1_012', 'food_2_1_013', 'apple_6_1_014', 'burger_6_1_015']

Nodes:
# ---------------------------------------------------------------- agent 0 (human)

  ROOT_4_0_000:
    mask:
      type: 4
      robot: 0
      node: 0
    parent: 'NONE'
    children: ['tea_table_0_0_001']
    peers: ['ROOT_4_1_008']
  tea_table_0_0_001:
    mask:
      type: 0
      robot: 0
      node: 1
    parent: ROOT_4_0_000
    children: ['drinks_2_0_002', 'food_2_0_005']
    peers: ['tea_table_0_1_009']
  drinks_2_0_002:
    mask:
      type: 2
      robot: 0
      node: 2
    parent: tea_table_0_0_001
    children: ['cup_6_0_003', 'teapot_6_0_004']
    peers: ['drinks_2_1_010']
  cup_6_0_003:
    mask:
      type: 6
      robot: 0
      node: 3
    parent: drinks_2_0_002
    children: ['NONE']
    peers: ['cup_6_1_011']
    object: cup
  teapot_6_0_004:
    mask:
      type: 6
      robot: 0
      node: 4
    parent: drinks_2_0_002
    children: ['NONE']
    peers: ['teapot_6_1_012']
    object: teapot
  food_2_0_005:
    mask:
      type: 2
      robot: 0
      node: 5
    parent: tea_table_0_0_001
    children: ['apple_6_0_006', 'burger_6_0_007']
    peers: ['food_2_1_013']
  apple_6_0_006:
    mask:
      type: 6
      robot: 0
      node: 6
    parent: food_2_0_005
    children: ['NONE']
    peers: ['apple_6_1_014']
    object: apple
  burger_6_0_007:
    mask:
      type: 6
      robot: 0
      node: 7
    parent: food_2_0_005
    children: ['NONE']
    peers: ['burger_6_1_015']
    object: burger

# ---------------------------------------------------------------- agent 1 (robot)

  ROOT_4_1_008:
    mask:
      type: 4
      robot: 1
      node: 8
    parent: 'NONE'
    children: ['tea_table_0_1_009']
    peers: ['ROOT_4_0_000']
  tea_table_0_1_009:
    mask:
      type: 0
      robot: 1
      node: 9
    parent: ROOT_4_1_008
    children: ['drinks_2_1_010', 'food_2_1_013']
    peers: ['tea_table_0_0_001']
  drinks_2_1_010:
    mask:
      type: 2
      robot: 1
      node: 10
    parent: tea_table_0_1_009
    children: ['cup_6_1_011', 'teapot_6_1_012']
    peers: ['drinks_2_0_002']
  cup_6_1_011:
    mask:
      type: 6
      robot: 1
      node: 11
    parent: drinks_2_1_010
    children: ['NONE']
    peers: ['cup_6_0_003']
    object: cup
  teapot_6_1_012:
    mask:
      type: 6
      robot: 1
      node: 12
    parent: drinks_2_1_010
    children: ['NONE']
    peers: ['teapot_6_0_004']
    object: teapot
  food_2_1_013:
    mask:
      type: 2
      robot: 1
      node: 13
    parent: tea_table_0_1_009
    children: ['apple_6_1_014', 'burger_6_1_015']
    peers: ['food_2_0_005']
  apple_6_1_014:
    mask:
      type: 6
      robot: 1
      node: 14
    parent: food_2_1_013
    children: ['NONE']
    peers: ['apple_6_0_006']
    object: apple
  burger_6_1_015:
    mask:
      type: 6
      robot: 1
      node: 15
    parent: food_2_1_013
    children: ['NONE']
    peers: ['burger_6_0_007']
    object: burger

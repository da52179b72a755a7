"""hrc_tree: human-robot collaborative hierarchical task execution (activation spreading)."""

"""Thin rospy nodes wiring the core to topics, services and actions; the only package that imports rospy."""

"""PyBullet world of the Baxter deployment (no ROS)."""

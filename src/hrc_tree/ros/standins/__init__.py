"""Stand-ins for what a real deployment has and a test or a demo lacks: an arm without a simulator
(fake_arm), a person without a camera (human_script), and a person with a body in the simulator
(sim_human). The nodes a real Baxter runs are in hrc_tree.ros; nothing there imports these."""

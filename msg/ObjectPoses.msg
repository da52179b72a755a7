# Poses of named objects (names[i] has poses[i]), in header.frame_id.
Header header
string[] names
geometry_msgs/Pose[] poses

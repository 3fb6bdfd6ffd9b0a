"""ROS glue shared by the nodes: message converters and parameter declaration (no core logic)."""

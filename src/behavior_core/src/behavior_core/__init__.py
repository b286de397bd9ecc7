"""behavior_core's Python side: leaf_timeline (what a running executor's leaves did, and when)."""

# One persistent detection of the behavior scene (tracked over images; paper, "Behavior scene").
uint64 id                      # unique for the scene's lifetime, never reused
string class_name              # e.g. door_lever, sports_ball/yellow
bool stable                    # detection frequency and mean confidence above the scene's thresholds
float32 confidence             # mean over the history window
float32 frequency              # detections per second over the history window
float64 age                    # s since it was first seen
float64 last_seen_age          # s since its latest detection
geometry_msgs/Point position   # filtered centroid, in SceneState.header.frame_id (world)

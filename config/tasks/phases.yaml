# The phases each kind of task is timed by (the paper's results tables: approach, unlatch, open,
# traverse for a door). A phase runs from the first start of its `from` leaf (empty: the behavior's
# first leaf) to the start of the next phase's; the last phase ends when its `until` leaf last ends
# (empty: the behavior's last leaf). A list names the leaf of each door kind: the first that ran counts.
# Read by behavior_progress (the demo's summary) and by the trials.
door:
  - {phase: approach, from: ""}
  - {phase: unlatch, from: Turn lever}
  - {phase: open, from: [Pull door open, Push door ajar], until: [Pull door open, Push door wide]}
carry:
  - {phase: pick, from: ""}
  - {phase: carry, from: Walk ahead}

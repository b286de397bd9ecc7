"""What a running executor's leaves did and when, from its ~leaf_events (every start and end, as it
happens) and its ~tree_state (names, node types, logged reasons, the tree's shape and whether it has
run to its end).

One reader of both for every Python tool: the headless demo's progress lines (behavior_progress),
the trials' phase times and Gantt charts, the integration tests' watch. It holds no ROS connection:
the caller feeds it messages with the time they arrived, so it is tested without a master.
"""
import json

# behavior_msgs/TreeSnapshot status bits and NodeLogEntry levels (kept here: no message import).
STATUS_EXECUTING = 8
STATUS_FAILED = 16
WARN = 2
# behavior_msgs/LeafEvent.event
STARTED, SUCCEEDED, FAILED, HALTED, BEHAVIOR_COMPLETE = range(5)
EVENT_WORDS = {STARTED: "started", SUCCEEDED: "succeeded", FAILED: "failed", HALTED: "halted",
               BEHAVIOR_COMPLETE: "complete"}


class LeafRun:
    """One execution of a leaf: name, node type, start and end (s; end None while it runs) and
    outcome ("running", "succeeded" or "failed")."""

    __slots__ = ("node_id", "name", "type", "start", "end", "outcome")

    def __init__(self, node_id, name, node_type, start):
        self.node_id, self.name, self.type = node_id, name, node_type
        self.start, self.end, self.outcome = start, None, "running"

    def as_list(self):
        return [self.name, self.type, self.start, self.end, self.outcome]


class LeafTimeline:
    def __init__(self):
        self.names = {}  # node id -> name (payloads carry only what changed: names accumulate)
        self.types = {}  # node id -> node type
        self.reasons = {}  # node id -> its latest warning or error (why it failed)
        self.runs = []  # LeafRun, in start order
        self.running = {}  # node id -> its LeafRun
        self.evented = set()  # node ids the event stream has told of (their runs come from it alone)
        self.first_failed = None  # (node id, name) of the first leaf that failed
        self.failed = {}  # node id -> name of every leaf that failed, in the order they failed
        self.halted = None  # (name, reason) when automatic execution stopped at a failed leaf
        self.finished = False  # the tree has run to its end with nothing executing
        self.finish_time = None
        self.top_level = []  # ids of the root's children, in order (the behavior's steps)
        self.top_of = {}  # node id -> the top-level node it is under (itself for a top-level node)

    def name(self, node_id):
        return self.names.get(node_id, "#%d" % node_id)

    def on_event(self, event, now):
        """Reads one LeafEvent that arrived at now (s). Returns (time, name, word, reason) to show."""
        word = EVENT_WORDS.get(event.event, "event %d" % event.event)
        if event.event == BEHAVIOR_COMPLETE:
            self.finished, self.finish_time = True, now
            return (now, "", word, None)
        self.names.setdefault(event.node_id, event.name)
        self.types.setdefault(event.node_id, event.type)
        self.evented.add(event.node_id)
        reason = event.reason or None
        if event.event == STARTED:
            self.finished = False
            self.start_run(event.node_id, now)
        elif event.event in (SUCCEEDED, FAILED):
            run = self.running.pop(event.node_id, None) or self.start_run(event.node_id, now, keep=False)
            run.end, run.outcome = now, word
            if event.event == FAILED:
                if reason:
                    self.reasons[event.node_id] = reason
                if self.first_failed is None:
                    self.first_failed = (event.node_id, event.name)
                self.failed.setdefault(event.node_id, event.name)
        elif event.event == HALTED:
            self.halted = (event.name, reason or self.reasons.get(event.node_id))
        return (now, event.name, word, reason)

    def start_run(self, node_id, now, keep=True):
        run = LeafRun(node_id, self.name(node_id), self.types.get(node_id, ""), now)
        self.runs.append(run)
        if keep:
            self.running[node_id] = run
        return run

    def on_snapshot(self, snapshot, now):
        """Reads one TreeSnapshot that arrived at now (s): names, types, reasons, the tree's shape;
        leaves seen executing that no event told of (the events before this reader connected) get a
        run from now. Returns (time, name, "started", None) for each of those."""
        seen = []
        for payload in snapshot.full_payloads:
            try:
                self.names[payload.id] = json.loads(payload.definition_json).get("name", "")
            except (ValueError, AttributeError):
                pass
            self.types[payload.id] = payload.type
            for entry in payload.log:
                # The tree's own closing "failed" says less than the reason logged before it.
                generic = entry.text.startswith("failed") and payload.id in self.reasons
                if entry.level >= WARN and not generic:
                    self.reasons[payload.id] = entry.text
        for run in self.runs:  # runs seen before their node's payload arrived get its name now
            if run.name.startswith("#") and run.node_id in self.names:
                run.name, run.type = self.names[run.node_id], self.types.get(run.node_id, run.type)
        self.read_structure(snapshot)
        executing = False
        for node_id, count, bits in zip(snapshot.ids, snapshot.child_counts, snapshot.status_bits):
            if bits & STATUS_EXECUTING and count == 0:
                executing = True
                if node_id not in self.evented and node_id not in self.running:
                    seen.append((now, self.start_run(node_id, now).name, "started", None))
            elif node_id in self.running and node_id not in self.evented:
                run = self.running.pop(node_id)
                run.end, run.outcome = now, "failed" if bits & STATUS_FAILED else "succeeded"
            if bits & STATUS_FAILED:
                if self.first_failed is None:
                    self.first_failed = (node_id, self.name(node_id))
                self.failed.setdefault(node_id, self.name(node_id))
        if not self.evented:  # no event stream: the samples say (a restarted executor may undo it)
            done = snapshot.root_id != 0 and snapshot.next_node_id == 0 and not executing
            if done and not self.finished:
                self.finish_time = now
            self.finished = done
        return seen

    def read_structure(self, snapshot):
        """The root's children and, for every node under one, which: from the depth-first ids and
        child counts."""
        self.top_level, self.top_of = [], {}
        index = 1
        for _ in range(snapshot.child_counts[0] if snapshot.ids else 0):
            if index >= len(snapshot.ids):
                break
            top = snapshot.ids[index]
            self.top_level.append(top)
            pending = 1
            while pending and index < len(snapshot.ids):
                self.top_of[snapshot.ids[index]] = top
                pending += snapshot.child_counts[index] - 1
                index += 1

    def failure_reason(self):
        if self.first_failed is None:
            return None
        return self.reasons.get(self.first_failed[0])

    def first_start(self, name):
        """When a leaf of that name first started (s, the clock runs were timed by), or None."""
        return next((run.start for run in self.runs if run.name == name), None)

    def executing_names(self):
        return sorted(run.name for run in self.running.values())

    def as_lists(self):
        """Every leaf run as [name, type, start, end, outcome] (JSON-ready)."""
        return [run.as_list() for run in self.runs]


def phase_times(runs, phases, origin=None):
    """Phase durations from leaf runs ([name, type, start, end, outcome] lists, in start order).
    phases: dicts {phase, from, until} as config/tasks/phases.yaml holds them: a phase runs from the
    first start of its `from` leaf (empty: the first leaf's) to the start of the next phase's, the last
    to the last end of its `until` leaf (empty: the last leaf's end); `from` and `until` may list leaf
    names (one per kind of task: the first of them that ran counts). origin: when the first phase
    starts if not at the first leaf's start (when the behavior was started). Returns [(phase, seconds,
    or None when a boundary leaf never ran or the run ended before it)]."""
    if not runs:
        return [(p["phase"], None) for p in phases]
    starts, ends = {}, {}
    for name, _type, start, end, _outcome in runs:
        starts.setdefault(name, start)
        if end is not None:
            ends[name] = end

    def first_of(names, times):
        names = [names] if isinstance(names, str) else names
        return next((times[n] for n in names if n in times), None)

    first = runs[0][2] if origin is None else origin
    marks = [first_of(p["from"], starts) if p.get("from") else first for p in phases]
    until = phases[-1].get("until") if phases else None
    finished = [end for _n, _t, _s, end, _o in runs if end is not None]
    marks.append(first_of(until, ends) if until else (max(finished) if finished else None))
    result = []
    for i, p in enumerate(phases):
        low, high = marks[i], marks[i + 1]
        result.append((p["phase"], None if low is None or high is None or high < low else high - low))
    return result

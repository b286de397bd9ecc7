# Who holds this robot's authority lease: the one operator whose structural edits, field writes,
# loads and saves the executor accepts (everyone else may watch). Published latched on every change
# and once a second on the executor's ~authority_state.
string holder            # operator id; "" when nobody holds it
float64 held_for         # s since the holder was granted the lease
float64 expires_in       # s (wall time) until the lease lapses unless its holder renews it or edits
float64 lease_duration   # s a lease lasts from its last renewal or accepted edit
bool allowlist           # true: only the operator ids in ~authority/operators may hold it
string last_event        # what changed last, e.g. "bob took over from alice: alice's laptop froze"

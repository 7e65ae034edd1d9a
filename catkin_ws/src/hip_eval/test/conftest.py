"""Settings for hip_eval's tests, made before any of them imports Ray."""

import os

# Ray's nodes and drivers on 127.0.0.1: the clusters these tests start stay on this
# machine's loopback (Ray otherwise takes the address of the default route's interface).
os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")

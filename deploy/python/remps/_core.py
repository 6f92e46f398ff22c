"""Loads remps._remps, refusing inside an environment hosted by remps.

remps, remps-actor and the other executables run environments written in
Python in an interpreter of their own (the module ``remps_host`` exists
there). They already hold remps's C++ core; a second copy of it loaded into
the same process would register the same protobuf types twice.
"""

import sys


def core():
    if "remps_host" in sys.modules:
        raise ImportError(
            "remps's C++ core is not available inside an environment that remps "
            "runs; an environment module may use remps.spaces and numpy only")
    from remps import _remps
    return _remps

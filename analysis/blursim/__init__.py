"""Analysis side of blursim: drives the ``blursim`` command and reads the files it writes.

The package never links against or imports the simulator; it talks to it only through the
command line, config files and output files (ARCHITECTURE.md, "who may include whom"), so the
two sides can change independently as long as that contract holds.
"""

from blursim.binary import BinaryNotFoundError, find_binary
from blursim.errors import EXIT_MEANINGS, BlursimError, BlursimTimeoutError, ProtocolError
from blursim.runner import ResolvedConfig, RunResult, check_config, info, resolve_config, run
from blursim.stats import Distribution, Histogram, Provenance, Stats, StatsError, load, load_csv

__version__ = "0.1.0"

__all__ = [
    "EXIT_MEANINGS",
    "BinaryNotFoundError",
    "BlursimError",
    "BlursimTimeoutError",
    "Distribution",
    "Histogram",
    "ProtocolError",
    "Provenance",
    "ResolvedConfig",
    "RunResult",
    "Stats",
    "StatsError",
    "check_config",
    "find_binary",
    "info",
    "load",
    "load_csv",
    "resolve_config",
    "run",
]

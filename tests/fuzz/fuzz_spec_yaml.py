"""atheris (libFuzzer for Python) harness: a sweep or study file, loaded as `python -m blursim
sweep` and `study` load one. Every input is tried as both; each must give a spec whose points
expand, or the package's own usage error naming the file (tests/python/test_spec_fuzz.py's
check_loads, which hypothesis drives in the normal test run). Run by scripts/fuzz.sh (target
spec_yaml) with the bundled sweep and study files as seeds (tests/fuzz/corpus/spec_yaml).
"""

import sys
from pathlib import Path

import atheris

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
with atheris.instrument_imports(include=["blursim", "yaml"]):
    from test_spec_fuzz import check_loads


def test_one_input(data: bytes) -> None:
    check_loads(data, study=False)
    check_loads(data, study=True)


if __name__ == "__main__":
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()

"""atheris (libFuzzer for Python) harness: a sweep or study file, loaded as `python -m blursim
sweep` and `study` load one. Every input is tried as both; each must give a spec whose points
expand, or the package's own usage error naming the file (tests/python/test_spec_fuzz.py's
check_loads, which hypothesis drives in the normal test run). Run by scripts/fuzz.sh (target
spec_yaml) with the bundled sweep and study files as seeds (tests/fuzz/corpus/spec_yaml).
"""

import atexit
import shutil
import sys
import tempfile
from pathlib import Path

import atheris

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
# Our loaders are instrumented; YAML itself is read by libyaml (C, strict_yaml.Loader), which
# coverage cannot see but which is what lets the target reach 10^6 inputs in under an hour.
with atheris.instrument_imports(include=["blursim"]):
    from blursim import strict_yaml
    from test_spec_fuzz import check_loads, spec_folder

FOLDER = spec_folder(Path(tempfile.mkdtemp(prefix="blursim-spec-fuzz-")))
atexit.register(shutil.rmtree, FOLDER, ignore_errors=True)


def test_one_input(data: bytes) -> None:
    check_loads(data, study=False, folder=FOLDER)
    check_loads(data, study=True, folder=FOLDER)


if __name__ == "__main__":
    if strict_yaml.Loader is not getattr(strict_yaml.yaml, "CSafeLoader", None):
        sys.exit("fuzz_spec_yaml: this PyYAML has no libyaml (CSafeLoader); reinstall PyYAML")
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()

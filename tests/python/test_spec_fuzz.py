"""Sweep and study files fuzzed (hypothesis): whatever the YAML says, loading it either gives a
spec whose points expand, or raises the package's own error (a usage error, exit status 2) with
the file's name in the message; never another exception.

Two generators: documents built from the files' own keys with random values (they reach the
checks behind the schema), and the bundled sweep and study files with random bytes replaced,
inserted or deleted (they reach the YAML reader's corners). About a second of examples in the
normal suite; scripts/fuzz.sh runs many more (BLURSIM_FUZZ_EXAMPLES).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from blursim.errors import AnalysisError
from blursim.study_spec import PART_KEYS, STUDY_KEYS, VARIANT_KEYS, load_study
from blursim.sweep_spec import SCENE_KEYS, load_spec

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = int(os.environ.get("BLURSIM_FUZZ_EXAMPLES", "60"))
CONFIG_KEYS = [
    "scene",
    "seed",
    "frame.width",
    "frame.spp",
    "shading.mode",
    "cache.capacity_quads",
    "aas.epsilon",
]
# The points of one spec are expanded only up to this many (axes multiply).
MAX_EXPANDED = 10_000
FUZZ_SETTINGS = settings(
    max_examples=EXAMPLES,
    deadline=None,
    database=None,
    derandomize="BLURSIM_FUZZ_EXAMPLES" not in os.environ,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)

scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(2**64), max_value=2**64),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["", "ds", "aas", "supersample", "part.yaml", "base.yaml", "a/b", ".x", "~"]),
    st.text(max_size=8),
)
words = st.sampled_from(
    list(STUDY_KEYS)
    + list(PART_KEYS)
    + list(VARIANT_KEYS)
    + list(SCENE_KEYS)
    + CONFIG_KEYS
    + ["headline", "reference", "frame.widht", "sweep", "x"]
)
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.one_of(words, st.text(max_size=4)), inner)
    ),
    max_leaves=12,
)
documents = st.dictionaries(words, values, max_size=8)


def bundled(pattern: str) -> list[bytes]:
    return [p.read_bytes() for p in sorted((REPO / "configs").glob(pattern))]


YAML_BITS = [b":", b"- ", b"{", b"\n", b"&a ", b"*a", b"!!binary "]
seeds = bundled("sweeps/*.yaml")[:4] + bundled("studies/*.yaml")


@st.composite
def mutated(draw: st.DrawFn) -> bytes:
    data = bytearray(draw(st.sampled_from(seeds)))
    for _ in range(draw(st.integers(min_value=1, max_value=6))):
        at = draw(st.integers(min_value=0, max_value=len(data)))
        edit = draw(st.sampled_from(["replace", "insert", "delete"]))
        chunk = draw(st.binary(min_size=1, max_size=4) | st.sampled_from(YAML_BITS))
        if edit == "replace":
            data[at : at + len(chunk)] = chunk
        elif edit == "insert":
            data[at:at] = chunk
        else:
            del data[at : at + len(chunk)]
    return bytes(data)


def spec_folder(folder: Path) -> Path:
    """A folder with the base config and the part sweep the documents may name."""
    (folder / "base.yaml").write_text("frame: {width: 8}\n")
    (folder / "part.yaml").write_text("base: base.yaml\naxes: {frame.spp: [1, 2]}\n")
    return folder


def check_loads(text: bytes, *, study: bool, folder: Path | None = None) -> None:
    """``text`` as a sweep (or study) file in ``folder`` (from spec_folder; a new one if None)."""
    if folder is None:
        with tempfile.TemporaryDirectory(prefix="blursim-spec-fuzz-") as tmp:
            check_loads(text, study=study, folder=spec_folder(Path(tmp)))
        return
    path = folder / ("study.yaml" if study else "sweep.yaml")
    path.write_bytes(text)
    try:
        if study:
            spec = load_study(path, CONFIG_KEYS)
            for part in spec.parts:
                expand(part.spec)
        else:
            expand(load_spec(path, CONFIG_KEYS))
    except AnalysisError as exc:
        assert exc.exit_status == 2, exc
        assert folder.name in str(exc), exc  # names the file (the study's or a part's)


def expand(spec) -> None:
    count = 1
    for axis in spec.axes:
        count *= len(axis.values)
    if count <= MAX_EXPANDED:
        spec.expand()


@FUZZ_SETTINGS
@given(documents, st.booleans())
def test_generated_documents_load_or_fail_cleanly(document: dict, study: bool) -> None:
    text = yaml.safe_dump(document, allow_unicode=True, sort_keys=False).encode()
    check_loads(text, study=study)


@FUZZ_SETTINGS
@given(mutated(), st.booleans())
# Findings, kept: a NUL byte (the YAML reader's character check ran outside the error handling).
@example(b"\x00name: x\nbase: base.yaml\n", False)
def test_damaged_bundled_files_load_or_fail_cleanly(text: bytes, study: bool) -> None:
    check_loads(text, study=study)

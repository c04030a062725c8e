"""Point labels: configurations that share a derived label ("AAS 64") are told apart by the
config keys that differ among them, so no plot merges them."""

from __future__ import annotations

import pandas

from blursim.dataset import distinct_labels


def test_shared_labels_get_the_keys_that_differ() -> None:
    frame = pandas.DataFrame(
        {
            "config.scene": ["a.yaml", "b.yaml", "a.yaml", "a.yaml", "a.yaml"],
            "config.shading.mode": ["aas", "aas", "aas", "ds", "aas"],
            "config.aas.epsilon": [0.1, 0.1, 0.2, 0.1, 0.1],
            "config.timing.mode": ["functional"] * 4 + ["cycle"],
            "config.frame.spp": [16.0] * 5,
        }
    )
    labels = distinct_labels(frame, ["AAS 64", "AAS 64", "AAS 64", "DS 1k", "AAS 64"])
    assert labels == [
        "AAS 64, epsilon=0.1, timing.mode=functional",
        "AAS 64, epsilon=0.1, timing.mode=functional",  # another scene only
        "AAS 64, epsilon=0.2, timing.mode=functional",
        "DS 1k",
        "AAS 64, epsilon=0.1, timing.mode=cycle",
    ]


def test_unique_labels_are_left_alone() -> None:
    frame = pandas.DataFrame(
        {"config.shading.mode": ["ds", "aas"], "config.cache.capacity_quads": [1024, 64]}
    )
    assert distinct_labels(frame, ["DS 1k", "AAS 64"]) == ["DS 1k", "AAS 64"]

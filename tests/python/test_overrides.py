"""Config overrides become ``--set key=value`` arguments with YAML spellings."""

from __future__ import annotations

import pytest

from blursim.overrides import parse_assignment, set_arguments, yaml_scalar


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (True, "true"),
        (False, "false"),
        (None, "null"),
        (4, "4"),
        (0.25, "0.25"),
        ("lru", "lru"),
        ([1, 2], "[1, 2]"),
        ({"a": 1}, '{"a": 1}'),
    ],
)
def test_yaml_scalar(value: object, text: str) -> None:
    assert yaml_scalar(value) == text


def test_mapping_keeps_order_and_formats_values() -> None:
    args = set_arguments({"cache.ways": 4, "aas.enabled": True, "cache.policy": "lru"})
    assert args == [
        "--set",
        "cache.ways=4",
        "--set",
        "aas.enabled=true",
        "--set",
        "cache.policy=lru",
    ]


def test_strings_pass_through_and_value_may_contain_equals() -> None:
    assert set_arguments(["a.b=1", "c=x=y"]) == ["--set", "a.b=1", "--set", "c=x=y"]


def test_none_is_no_overrides() -> None:
    assert set_arguments(None) == []


@pytest.mark.parametrize("bad", ["noequals", "=3", " =3"])
def test_malformed_assignment(bad: str) -> None:
    with pytest.raises(ValueError, match="key=value"):
        parse_assignment(bad)


def test_a_single_string_is_rejected() -> None:
    # Iterating "a=1" would give characters; say so instead.
    with pytest.raises(TypeError):
        set_arguments("a=1")

"""Reading a YAML file strictly, keeping where every value came from.

Sweep files are hand-written, so a typo must stop the sweep with the file, line and column of
the mistake and the closest valid spelling, before any simulator process starts. PyYAML's
plain ``safe_load`` forgets positions and silently keeps the last of two duplicate keys; here
we walk the composed node tree instead, so every value keeps its mark and duplicates are errors.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from blursim.errors import EXIT_USAGE, AnalysisError

# libyaml's parser (PyYAML's C binding, in its wheels) where PyYAML has it: the same documents and
# the same Python constructor as the pure-Python one, some ten times faster, which is what lets
# the spec fuzzer (tests/fuzz/fuzz_spec_yaml.py) reach its 10^6 inputs.
Loader: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class SpecError(AnalysisError, ValueError):
    """A file that does not follow its schema; the message starts with ``file:line:column``.

    A usage error (exit status 2), like a config the simulator rejects."""

    exit_status = EXIT_USAGE


@dataclass(frozen=True)
class Node:
    """A YAML node with the file it came from, so errors can point at it."""

    node: yaml.Node
    source: Path
    loader: yaml.SafeLoader  # or CSafeLoader: both construct through SafeConstructor

    @property
    def where(self) -> str:
        mark = self.node.start_mark
        return f"{self.source}:{mark.line + 1}:{mark.column + 1}"

    def error(self, message: str) -> SpecError:
        return SpecError(f"{self.where}: {message}")

    @property
    def kind(self) -> str:
        if isinstance(self.node, yaml.MappingNode):
            return "mapping"
        if isinstance(self.node, yaml.SequenceNode):
            return "list"
        value = self.value()
        if value is None:
            return "null"
        return {bool: "boolean", int: "integer", float: "number", str: "string"}.get(
            type(value), type(value).__name__
        )

    def value(self) -> Any:
        """The plain Python value of this node (and everything under it)."""
        try:
            return self.loader.construct_object(self.node, deep=True)
        except yaml.YAMLError as exc:
            problem = getattr(exc, "problem", None) or exc
            raise self.error(f"this value cannot be read: {problem}") from None

    def is_mapping(self) -> bool:
        return isinstance(self.node, yaml.MappingNode)

    def is_list(self) -> bool:
        return isinstance(self.node, yaml.SequenceNode)

    def items(self) -> Iterator[tuple[str, Node, Node]]:
        """(key, key node, value node) of a mapping; keys must be distinct strings."""
        if not self.is_mapping():
            raise self.error(f"expected a mapping, found a {self.kind}")
        seen: dict[str, Node] = {}
        for key_node, value_node in self.node.value:
            key = Node(key_node, self.source, self.loader)
            name = key.value()
            if not isinstance(name, str):
                raise key.error(f"keys must be strings, found {name!r}")
            if name in seen:
                raise key.error(f"duplicate key `{name}` (first given at {seen[name].where})")
            seen[name] = key
            yield name, key, Node(value_node, self.source, self.loader)

    def elements(self) -> list[Node]:
        if not self.is_list():
            raise self.error(f"expected a list, found a {self.kind}")
        return [Node(n, self.source, self.loader) for n in self.node.value]


def did_you_mean(name: str, known: Iterable[str]) -> str:
    """``"; did you mean `x`?"`` for the closest known name, or an empty string."""
    close = difflib.get_close_matches(name, list(known), n=1, cutoff=0.6)
    return f"; did you mean `{close[0]}`?" if close else ""


def check_keys(mapping: Node, allowed: Iterable[str], what: str) -> dict[str, tuple[Node, Node]]:
    """The entries of ``mapping`` by key; an unknown key is an error naming the known ones."""
    allowed = list(allowed)
    out: dict[str, tuple[Node, Node]] = {}
    for name, key, value in mapping.items():
        if name not in allowed:
            raise key.error(
                f"unknown key `{name}` in {what}{did_you_mean(name, allowed)} "
                f"(known keys: {', '.join(allowed)})"
            )
        out[name] = (key, value)
    return out


def load(path: Path) -> Node:
    """The root node of a one-document YAML file; syntax errors name the file and line."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SpecError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError(f"{path}: cannot be read ({exc})") from None
    try:
        # The loader's constructor already checks the characters (a NUL, a control character).
        loader = Loader(text)
        root = loader.get_single_node()
    except yaml.reader.ReaderError as exc:
        # libyaml counts the position in bytes of the UTF-8 text, PyYAML's reader in characters.
        before = text[: exc.position]
        if Loader is not yaml.SafeLoader:
            before = text.encode("utf-8")[: exc.position].decode("utf-8", "ignore")
        line = before.count("\n") + 1
        column = len(before) - before.rfind("\n")
        raise SpecError(
            f"{path}:{line}:{column}: character #x{exc.character:04x} is not allowed in YAML; "
            "remove it (the file should be plain text)"
        ) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark else str(path)
        raise SpecError(f"{where}: YAML syntax error: {exc.problem or exc}") from None
    except yaml.YAMLError as exc:
        raise SpecError(f"{path}: YAML error: {exc}") from None
    if root is None:
        raise SpecError(f"{path}:1:1: the file is empty")
    return Node(root, path, loader)

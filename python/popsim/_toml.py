"""Python values as TOML text: what Scenario.set, Scenario.from_dict and sweep() hand to the
scenario reader, which then checks them exactly as it checks a file."""
from __future__ import annotations

import json
import math
import re
import tomllib
from typing import Any, Mapping

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")
_BARE_WORD = re.compile(r"^[^\[\]{}\"'=,#\s]+$")


def key_text(key: str) -> str:
    if not isinstance(key, str):
        raise TypeError(f"scenario keys are strings, got {key!r}")
    return key if _BARE_KEY.match(key) else json.dumps(key, ensure_ascii=False)


def value_text(value: Any, where: str = "value") -> str:
    """One TOML value: booleans, integers, floats (shortest round trip, so the same double),
    strings, sequences (numpy arrays too) as arrays and mappings as inline tables."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        value = value.tolist()  # numpy arrays and scalars as Python values
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)  # shortest round trip; always has '.', 'e' or is inf/nan
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # a TOML basic string
    if isinstance(value, Mapping):
        items = ", ".join(f"{key_text(k)} = {value_text(v, f'{where}.{k}')}"
                          for k, v in value.items())
        return "{" + items + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(value_text(v, f"{where}[{k}]") for k, v in enumerate(value)) + "]"
    raise TypeError(f"{where}: {type(value).__name__} cannot be a scenario value (numbers, "
                    "strings, booleans, lists and dicts can)")


def document_text(document: Mapping[str, Any]) -> str:
    """A whole scenario: plain values first, then one [table] per mapping (nested ones as
    [a.b])."""
    lines: list[str] = []

    def table(mapping: Mapping[str, Any], path: str) -> None:
        for key, value in mapping.items():
            if not isinstance(value, Mapping):
                lines.append(f"{key_text(key)} = {value_text(value, path + str(key))}")
        for key, value in mapping.items():
            if isinstance(value, Mapping):
                name = f"{path}{key_text(key)}"
                lines.append(f"[{name}]")
                table(value, name + ".")

    if not isinstance(document, Mapping):
        raise TypeError(f"a scenario is a dict of its sections, got {type(document).__name__}")
    table(document, "")
    return "\n".join(lines) + "\n"


def sweep_value_text(value: Any) -> str:
    """A swept value as the command line would be given it: a string that is a plain word and
    no other TOML value stays bare (so folders and sweep.csv read as for --sweep), anything
    else is TOML text."""
    if isinstance(value, str) and _BARE_WORD.match(value):
        try:
            tomllib.loads(f"v = {value}")
        except tomllib.TOMLDecodeError:
            return value
    return value_text(value)

"""popsim.Scenario: a scenario file, TOML text or dict (the keys of docs/scenario.md), with
overrides on top. It is checked when a command runs it, for what that command uses, exactly as
the command line checks a file: a bad value raises ScenarioError with the command line's
message."""
from __future__ import annotations

import os
import tomllib
from typing import Any, Mapping, Optional, Union

from . import _popsim
from ._toml import document_text, value_text

PathLike = Union[str, "os.PathLike[str]"]
_MISSING = object()


def _keyword_key(name: str) -> str:
    """Keyword overrides spell the dots of a key as double underscores: agents__N=1000."""
    return name.replace("__", ".")


class Scenario:
    """One experiment: the game, protocol, delays, initial state, rate policy, time grid and the
    engines' settings, as in a scenario file (docs/scenario.md lists every key and default).

    Build one with Scenario.from_file(path), Scenario.from_toml(text) or
    Scenario.from_dict({...}); change it with set(). Every function that takes keyword
    overrides spells the dots of a key as double underscores (agents__N=1000 is agents.N)."""

    __slots__ = ("_handle",)

    def __init__(self, handle: "_popsim.ScenarioHandle"):
        """Use the from_* constructors."""
        if not isinstance(handle, _popsim.ScenarioHandle):
            raise TypeError("use Scenario.from_file, Scenario.from_toml or Scenario.from_dict")
        self._handle = handle

    @classmethod
    def from_file(cls, path: PathLike, **overrides: Any) -> "Scenario":
        """The scenario file at `path` (TOML), with keyword overrides (time__horizon=10).
        Raises ScenarioError naming the file (and the line) when it is missing or not TOML."""
        return cls(_popsim.ScenarioHandle.from_file(os.fspath(path))).set(**overrides)

    @classmethod
    def from_toml(cls, text: str, *, source: str = "<string>", **overrides: Any) -> "Scenario":
        """A scenario from TOML text; `source` names it in messages (with the line)."""
        return cls(_popsim.ScenarioHandle.from_text(text, source, True)).set(**overrides)

    @classmethod
    def from_dict(cls, scenario: Mapping[str, Any], **overrides: Any) -> "Scenario":
        """A scenario from a dict with the keys of a file: {"game": {"kind": "rps"},
        "rate": {"lambda": 0.5}, ...}; lists and numpy arrays for arrays. The "game" entry may
        instead be a Game (Game.from_callable). Messages name the key ("<dict>: key
        'protocol.rho': ..."), without a line."""
        if not isinstance(scenario, Mapping):
            raise TypeError(f"a scenario is a dict of its sections, got "
                            f"{type(scenario).__name__}")
        content = dict(scenario)
        game = content.pop("game", None)
        custom = isinstance(game, _popsim.Game)
        if game is not None and not custom:
            content["game"] = game
        made = cls(_popsim.ScenarioHandle.from_text(document_text(content), "<dict>", False))
        if custom:
            made.set_game(game)
        return made.set(**overrides)

    def set(self, key: Union[str, Mapping[str, Any], None] = None, value: Any = _MISSING,
            /, **overrides: Any) -> "Scenario":
        """Overrides keys, as the command line's --set KEY=VALUE: set("rate.lambda", 0.5),
        set({"rate.lambda": 0.5, "agents.N": 10**4}) or set(rate__lambda=0.5). Changes this
        scenario and returns it, so calls chain (copy() first for a variant). A wrong key or
        value raises ScenarioError when a command reads the scenario, with the message of
        --set."""
        items: list[tuple[str, Any]] = []
        if isinstance(key, Mapping):
            if value is not _MISSING:
                raise TypeError("set(mapping) takes no value")
            items += list(key.items())
        elif key is not None:
            if value is _MISSING:
                raise TypeError(f"set({key!r}) needs a value")
            items.append((key, value))
        elif value is not _MISSING:
            raise TypeError("set(None, value): the key is missing")
        items += [(_keyword_key(name), v) for name, v in overrides.items()]
        for name, v in items:
            if not isinstance(name, str):
                raise TypeError(f"scenario keys are strings, got {name!r}")
            if isinstance(v, _popsim.Game):
                if name != "game":
                    raise TypeError(f"a Game can only be set as 'game', not {name!r}")
                self.set_game(v)
            else:
                self._handle.set(name, value_text(v, name))
        return self

    def set_game(self, game: "_popsim.Game") -> "Scenario":
        """Uses `game` (Game.from_callable) in place of the [game] section; returns self."""
        if not isinstance(game, _popsim.Game):
            raise TypeError(f"set_game needs a popsim.Game, got {type(game).__name__}")
        self._handle.set_game(game)
        return self

    def copy(self) -> "Scenario":
        """An independent copy (documents are shared until one of them is changed)."""
        return Scenario(self._handle.copy())

    def to_toml(self) -> str:
        """The scenario as TOML text, overrides included, which Scenario.from_toml reads back to
        the same scenario (numbers in shortest round-trip form; keys sorted; comments dropped).
        A scenario whose game is a Game object has no TOML form (ScenarioError)."""
        return self._handle.to_toml()

    def to_dict(self) -> dict:
        """The scenario as a dict, as Scenario.from_dict takes it (through to_toml)."""
        return tomllib.loads(self.to_toml())

    @property
    def name(self) -> str:
        """The scenario's name (key `name`; a file's stem, else "scenario")."""
        return self._handle.name()

    @property
    def source(self) -> str:
        """The file it was read from, or "<string>" / "<dict>" (or from_toml's source)."""
        return self._handle.source

    @property
    def game(self) -> Optional["_popsim.Game"]:
        """The Game object set in place of [game], or None."""
        return self._handle.game

    def __repr__(self) -> str:
        return f"<popsim.Scenario {self.source}>"


def as_scenario(scenario: Union[Scenario, PathLike]) -> Scenario:
    """A Scenario, or the file a path names."""
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return Scenario.from_file(scenario)
    raise TypeError(f"expected a popsim.Scenario or a scenario file, got "
                    f"{type(scenario).__name__}")

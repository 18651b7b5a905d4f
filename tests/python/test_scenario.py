"""popsim.Scenario: the three ways in, overrides, to_toml's round trip, and errors that carry
the command line's message."""
import re
import shlex
import tomllib

import numpy as np
import pytest

import popsim
from conftest import FIG1, ROOT

# Every scenario file of tools/scenarios/ (bench files, with their [[games]], are no scenarios).
SCENARIO_FILES = [p for p in sorted((ROOT / "tools" / "scenarios").glob("*/*.toml"))
                  if "[[games]]" not in p.read_text()]


def test_file_text_and_dict_give_the_same_scenario():
    text = FIG1.read_text()
    from_file = popsim.Scenario.from_file(FIG1)
    from_text = popsim.Scenario.from_toml(text)
    from_dict = popsim.Scenario.from_dict(tomllib.loads(text))
    assert from_file.name == from_text.name == from_dict.name == "fig1"
    assert from_file.to_toml() == from_text.to_toml() == from_dict.to_toml()
    paths = [popsim.meanfield(s).x for s in (from_file, from_text, from_dict)]
    assert np.array_equal(paths[0], paths[1]) and np.array_equal(paths[0], paths[2])


def test_a_text_without_a_name_is_called_scenario():
    assert popsim.Scenario.from_toml('[game]\nkind = "rps"\n').name == "scenario"
    assert popsim.Scenario.from_dict({"game": {"kind": "rps"}}).name == "scenario"
    assert popsim.Scenario.from_toml('name = "mine"\n[game]\nkind = "rps"\n').name == "mine"


def test_every_form_of_set_is_the_command_lines_set(cli, tmp_path):
    forms = [popsim.Scenario.from_file(FIG1).set("rate.lambda", 0.5).set("agents.N", 1000),
             popsim.Scenario.from_file(FIG1).set({"rate.lambda": 0.5, "agents.N": 1000}),
             popsim.Scenario.from_file(FIG1).set(rate__lambda=0.5, agents__N=1000),
             popsim.Scenario.from_file(FIG1, rate__lambda=0.5, agents__N=1000)]
    texts = {s.to_toml() for s in forms}
    assert len(texts) == 1
    assert tomllib.loads(texts.pop())["rate"]["lambda"] == 0.5
    cli("meanfield", FIG1, "--set", "rate.lambda=0.5", "--out", tmp_path / "mf")
    assert popsim.meanfield(forms[0]).to_csv() == (tmp_path / "mf" / "trajectory.csv").read_text()


def test_set_changes_the_scenario_and_copy_keeps_the_original():
    base = popsim.Scenario.from_file(FIG1)
    variant = base.copy()
    assert variant.set("rate.lambda", 0.25) is variant
    assert base.to_dict()["rate"]["lambda"] == 1.0
    assert variant.to_dict()["rate"]["lambda"] == 0.25


@pytest.mark.parametrize("path", SCENARIO_FILES, ids=lambda p: p.name)
def test_to_toml_reads_back_to_the_same_scenario(path):
    scenario = popsim.Scenario.from_file(path)
    text = scenario.to_toml()
    assert tomllib.loads(text) == tomllib.loads(path.read_text())  # every value, exactly
    again = popsim.Scenario.from_toml(text)
    assert again.to_toml() == text
    assert again.name == scenario.name


def test_to_toml_keeps_every_double_and_python_values():
    values = {"name": 'quote " and \\ backslash', "game": {"kind": "rps", "a": 0.1 + 0.2,
                                                             "b": 2},
              "initial": {"x": np.array([0.6, 0.30000000000000004, 0.09999999999999998])},
              "agents": {"N": np.int64(1000), "seed": 7}, "time": {"horizon": 1e-300 * 1e300},
              "ensemble": {}}
    scenario = popsim.Scenario.from_dict(values)
    back = tomllib.loads(scenario.to_toml())
    assert back["game"]["a"] == 0.1 + 0.2
    assert back["initial"]["x"] == [0.6, 0.30000000000000004, 0.09999999999999998]
    assert back["agents"] == {"N": 1000, "seed": 7}
    assert back["name"] == values["name"] and back["ensemble"] == {}
    assert "0.30000000000000004" in scenario.to_toml() and "0.1\n" not in scenario.to_toml()
    assert popsim.Scenario.from_toml(scenario.to_toml()).to_toml() == scenario.to_toml()


def test_values_that_are_no_toml_raise_type_error():
    with pytest.raises(TypeError, match="rate.lambda: object cannot be a scenario value"):
        popsim.Scenario.from_file(FIG1).set("rate.lambda", object())
    with pytest.raises(TypeError, match="dict of its sections"):
        popsim.Scenario.from_dict(5)
    with pytest.raises(TypeError, match="needs a value"):
        popsim.Scenario.from_file(FIG1).set("rate.lambda")


def bad_input_cases():
    """The cases of tests/bad_inputs/ that a Python call can reproduce: a command on the file,
    with --set options."""
    commands = {"check", "meanfield", "simulate", "ensemble", "validate"}
    for path in sorted((ROOT / "tests" / "bad_inputs").glob("*.toml")):
        header = path.read_text(errors="replace")
        match = re.search(r"^# args: (.*)$", header, re.M)
        words = shlex.split(match.group(1)) if match else []
        if len(words) < 2 or words[0] not in commands or words[1] != "{}":
            continue
        options = words[2:]
        if len(options) % 2 or any(o != "--set" for o in options[::2]):
            continue
        if any("=" not in value for value in options[1::2]):
            continue
        yield pytest.param(path, words[0], [v.split("=", 1) for v in options[1::2]],
                           id=path.name)


def toml_or_word(text):
    """What --set makes of VALUE: a TOML value, else a bare word (a string)."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


@pytest.mark.parametrize("path,command,overrides", bad_input_cases())
def test_bad_inputs_raise_the_command_lines_message(cli, path, command, overrides):
    words = [command, path] + [w for key, value in overrides for w in ("--set", f"{key}={value}")]
    done = cli(*words, *([] if command == "check" else ["--out", "out"]), check=False)
    assert done.returncode == 2, done.stderr
    # Bad input ("error") is a ScenarioError; a failure while running ("failed") a RuntimeFailure.
    kind, message = done.stderr.strip().removeprefix("popsim: ").split(": ", 1)
    expected = {"error": popsim.ScenarioError, "failed": popsim.RuntimeFailure}[kind]
    with pytest.raises(expected) as raised:
        scenario = popsim.Scenario.from_file(path)
        for key, value in overrides:
            scenario.set(key, toml_or_word(value))
        getattr(popsim, command)(scenario)
    assert str(raised.value) == message


def test_a_file_error_names_file_line_and_key(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('[game]\nkind = "rps"\n\n[protocol]\nrho = 5.0\n')
    with pytest.raises(popsim.ScenarioError) as raised:
        popsim.check(popsim.Scenario.from_file(path))
    error = raised.value
    assert (error.file, error.line, error.key) == (str(path), 5, "protocol.rho")
    assert str(error) == f"{path}:5: key 'protocol.rho': {error.reason}"
    assert "largest admissible value is 0.25" in error.reason
    assert isinstance(error, ValueError)


def test_set_and_dict_errors_name_the_key():
    scenario = popsim.Scenario.from_file(FIG1).set("protocol.rho", -1.0)
    with pytest.raises(popsim.ScenarioError, match=r"^command line: key '--set protocol.rho'"):
        popsim.meanfield(scenario)
    with pytest.raises(popsim.ScenarioError) as raised:
        popsim.meanfield(popsim.Scenario.from_dict({"game": {"kind": "rps"},
                                                    "protocol": {"rho": -1.0}}))
    assert str(raised.value).startswith("<dict>: key 'protocol.rho': ")
    assert (raised.value.key, raised.value.line) == ("protocol.rho", None)
    with pytest.raises(popsim.ScenarioError, match=r"^<dict>: key 'game.colour': unknown key"):
        popsim.check(popsim.Scenario.from_dict({"game": {"kind": "rps", "colour": 1}}))


def test_a_text_error_names_its_line():
    with pytest.raises(popsim.ScenarioError, match=r"^<string>:3: key 'game.a'"):
        popsim.check(popsim.Scenario.from_toml('[game]\nkind = "rps"\na = -1.0\n'))
    with pytest.raises(popsim.ScenarioError, match=r"^notes.toml:1: not valid TOML"):
        popsim.Scenario.from_toml("[game\n", source="notes.toml")

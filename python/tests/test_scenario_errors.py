"""Loading scenarios and bad input: every error is an occnav.InputError (a ValueError) carrying
file, line, key and value, with the CLI's message; nothing crashes the interpreter."""

import pytest

import occnav
from conftest import PAPER, STRAIGHT_YAML, run_cli


def test_load_file_and_text_agree():
    a = occnav.load_scenario(PAPER)
    b = occnav.load_scenario_text(PAPER.read_text(), "paper.yaml")
    assert a.name == b.name == "paper"
    assert a.to_yaml() == b.to_yaml()
    assert a.reference_path.shape[1] == 2
    assert len(a.obstacles) == len(b.obstacles) > 0
    assert occnav.load_scenario(a) is a


def test_error_carries_file_line_key_value(tmp_path, occnav_binary):
    bad = STRAIGHT_YAML.replace("max_accel: 2.0", "max_accel: -3")
    path = tmp_path / "bad.yaml"
    path.write_text(bad)
    with pytest.raises(occnav.InputError) as e:
        occnav.load_scenario(path)
    err = e.value
    assert isinstance(err, ValueError)
    assert err.file == str(path)
    assert err.line == 6  # the max_accel line of STRAIGHT_YAML
    assert err.key == "robot.max_accel"
    assert err.value.startswith("-3")
    # The same message as the command line, which exits 2.
    cli = run_cli(occnav_binary, "validate", path)
    assert cli.returncode == 2
    assert str(err) in cli.stderr


def test_text_error_names_the_given_name():
    with pytest.raises(occnav.InputError) as e:
        occnav.load_scenario_text(STRAIGHT_YAML + "colour: red\n", "inline.yaml")
    assert e.value.file == "inline.yaml"
    assert e.value.line == 9
    assert e.value.key == "colour"
    assert "unknown key" in str(e.value)


def test_missing_file_and_garbage():
    with pytest.raises(occnav.InputError):
        occnav.load_scenario("/nonexistent/scene.yaml")
    for text in ["", "[1, 2", "name: [", "\x00\x01", "robot: 3\nname: x\n", "- - - -"]:
        with pytest.raises(occnav.InputError):
            occnav.load_scenario_text(text)


def test_bad_planner_and_params_are_input_errors():
    sc = occnav.load_scenario_text(STRAIGHT_YAML)
    with pytest.raises(occnav.InputError, match="unknown planner 'nope'"):
        occnav.run(sc, planner="nope")
    with pytest.raises(occnav.InputError) as e:
        occnav.run(sc, planner="tracker", params={"lookahead": -1.0})
    assert e.value.key == "planner.lookahead" and "out of range" in str(e.value)
    with pytest.raises(occnav.InputError) as e:
        occnav.run(sc, planner="tracker", params={"no_such_key": 1})
    assert "unknown planner parameter 'no_such_key'" in str(e.value)
    with pytest.raises(occnav.InputError):
        occnav.run(sc, planner="cmpc", params={"consensus_steps": 2.5})
    with pytest.raises(occnav.InputError):
        occnav.run(sc, planner="tracker", params={"lookahead": object()})
    with pytest.raises(occnav.InputError):
        occnav.run(sc, planner="tracker", params=[("lookahead", 1.0)])


def test_wrong_types_raise_not_crash():
    with pytest.raises(TypeError):
        occnav.run(42)
    with pytest.raises(TypeError):
        occnav.Episode("not a scenario")
    with pytest.raises(TypeError):
        occnav.run(occnav.load_scenario_text(STRAIGHT_YAML), planner=None)


def test_bad_suites_and_databases(tmp_path):
    with pytest.raises(occnav.InputError):
        occnav.load_suite({"name": "s", "planners": ["tracker"], "scenarios": [{"file": "missing.yaml"}],
                           "colour": 1})
    with pytest.raises(occnav.InputError):
        occnav.load_suite(tmp_path / "none.yaml")
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"not sqlite at all")
    # The library reports a file that is not SQLite as an internal error (the CLI too): an
    # exception either way, never a crash.
    with pytest.raises((occnav.InputError, RuntimeError)):
        occnav.open_results(junk)
    with pytest.raises(occnav.InputError):
        occnav.open_results(tmp_path / "missing.db")

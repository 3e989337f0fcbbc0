"""occnav from Python: scenarios, planners, episodes, sweeps and tables.

The same C++ core as the ``occnav`` command line (the extension ``occnav._occnav``): an episode
run here gives the same trace and metrics as ``occnav run`` for the same scenario, planner
configuration and seed. C++ runs with the GIL released; a planner written in Python
(:func:`register_planner`) is called with it re-acquired, one call at a time.

    >>> import occnav
    >>> sc = occnav.load_scenario("scenarios/paper.yaml")
    >>> r = occnav.run(sc, planner="cmpc", params={"consensus_steps": 8}, seed=1)
    >>> r.metrics["collision"], r.trace["v_lat"].max()

Bad input raises :class:`InputError` (a ``ValueError``) carrying ``file``, ``line``, ``column``,
``key`` and ``value``, with the message the command line prints.
"""

from __future__ import annotations

import inspect as _inspect
import json as _json
import numbers as _numbers
import os as _os
from dataclasses import dataclass as _dataclass
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as _np

from . import _occnav
from ._occnav import Episode, InputError, Result, ResultsDb, Scenario, Suite

__version__ = _occnav.__version__
git_commit = _occnav.git_commit

__all__ = [
    "Episode", "InputError", "Param", "Result", "Results", "Scenario", "Suite", "compare", "load_scenario",
    "load_scenario_text", "load_suite", "metric_keys", "open_results", "planner", "planners",
    "register_planner", "run", "run_suite", "table",
]

PathLike = Union[str, "_os.PathLike[str]"]


def _input_error(message: str, key: str = "", value: str = "", file: str = "") -> InputError:
    e = InputError(message)
    e.file, e.line, e.column, e.key, e.value = file, 0, 0, key, value
    return e


# ---- scenarios ---------------------------------------------------------------------------------

def load_scenario(source: Union[PathLike, Scenario]) -> Scenario:
    """Loads and validates a scenario file (strict: unknown keys, wrong types and out-of-range
    values raise InputError naming file, line, key and value). A Scenario is returned as is."""
    if isinstance(source, Scenario):
        return source
    return _occnav._load_scenario_file(_os.fspath(source))


def load_scenario_text(text: str, name: str = "<text>") -> Scenario:
    """Loads a scenario from YAML text; ``name`` stands for the file in error messages."""
    return _occnav._load_scenario_text(text, name)


# ---- planners ----------------------------------------------------------------------------------

def planners() -> list:
    """Every registered planner (built-in first, then those registered from Python) as dicts:
    name, paper_name, description, external, params (key, kind, default, unit, min, max,
    choices, doc)."""
    return _occnav._planners()


def planner(name: str) -> dict:
    """One planner's description (see planners()); InputError for an unknown name."""
    for p in planners():
        if p["name"] == name:
            return p
    raise _input_error(f"unknown planner '{name}' (registered: {', '.join(p['name'] for p in planners())})",
                       key="planner", value=name)


def _value_text(key: str, v: Any) -> str:
    """A parameter value as the text `--set planner.KEY=VALUE` takes (numbers round-trip exactly)."""
    if isinstance(v, (bool, _np.bool_)):
        return "true" if v else "false"
    if isinstance(v, _numbers.Integral):
        return str(int(v))
    if isinstance(v, _numbers.Real):
        return repr(float(v))
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple, _np.ndarray)):
        items = []
        for x in v:
            if isinstance(x, (bool, _np.bool_)) or not isinstance(x, _numbers.Real):
                raise _input_error(f"params: key '{key}': list entries must be numbers, got {x!r}", key, repr(x))
            items.append(repr(float(x)))
        return "[" + ", ".join(items) + "]"
    raise _input_error(f"params: key '{key}': expected a number, bool, string or list, got {v!r}", key, repr(v))


def _overrides(params: Optional[Mapping[str, Any]]) -> list:
    if params is None:
        return []
    if not isinstance(params, Mapping):
        raise _input_error(f"params must be a dict {{key: value}}, got {type(params).__name__}", "params")
    return [(str(k), _value_text(str(k), v)) for k, v in params.items()]


@_dataclass(frozen=True)
class Param:
    """A declared parameter of a Python planner: its default (its type sets the kind: float →
    number, int → integer, bool → bool, list → list of numbers, str → choice), unit, inclusive
    range, the choices of a choice parameter, and a one-line doc."""

    default: Any
    unit: str = ""
    min: float = -1e300
    max: float = 1e300
    choices: Sequence[str] = ()
    doc: str = ""

    def declaration(self, key: str) -> dict:
        d = self.default
        if isinstance(d, (bool, _np.bool_)):
            kind, default = "bool", float(bool(d))
        elif isinstance(d, _numbers.Integral):
            kind, default = "integer", float(d)
        elif isinstance(d, _numbers.Real):
            kind, default = "number", float(d)
        elif isinstance(d, str):
            kind, default = "choice", d
            if not self.choices:
                raise _input_error(f"parameter '{key}': a string default needs choices", key, d)
        elif isinstance(d, (list, tuple)):
            kind, default = "list", [float(x) for x in d]
        else:
            raise _input_error(f"parameter '{key}': unsupported default {d!r}", key, repr(d))
        return {"key": key, "kind": kind, "default": default, "unit": self.unit, "min": float(self.min),
                "max": float(self.max), "choices": list(self.choices), "doc": self.doc}


def register_planner(name: str, cls: Callable[[dict], Any], paper_name: Optional[str] = None,
                     description: Optional[str] = None) -> None:
    """Registers a planner written in Python under ``name``; it then runs in run(), compare()
    and run_suite() like a built-in one and is measured with the same metrics.

    ``cls(params)`` is called once per episode with the resolved parameters (a dict); the object
    needs ``plan(obs)`` returning ``(v, omega)`` or a dict with ``v``, ``omega`` and optionally
    ``branches`` (arrays of rows x, y[, theta]), ``risk_regions`` (rows branch, x, y, r) and
    ``guidance_path``; ``reset(seed)`` is called before the first plan when present. ``obs`` is
    the dict Episode.observation() returns (visible obstacles only). Parameters are declared by
    a class attribute ``parameters = {key: Param(...) or a default}``; ``paper_name`` and the
    first line of the docstring describe it in planners() and tables.

    Its plan() time is measured like any planner's (including waiting for the GIL); calls are
    serialised, so sweeps with jobs > 1 run Python planners one call at a time. Its determinism
    is the planner's business. Registering a name again replaces it; built-in names are refused,
    and so is registering while an episode or sweep runs.
    """
    if not callable(cls):
        raise _input_error(f"register_planner: '{name}' needs a class or factory", "cls", repr(cls))
    declared = getattr(cls, "parameters", {}) or {}
    if not isinstance(declared, Mapping):
        raise _input_error(f"register_planner: {name}.parameters must be a dict", "parameters")
    decls = [(p if isinstance(p, Param) else Param(p)).declaration(str(k)) for k, p in declared.items()]
    doc = (getattr(cls, "__doc__", None) or "").strip().splitlines()
    _occnav._register_planner(name, paper_name or getattr(cls, "paper_name", name),
                              description if description is not None else (doc[0] if doc else ""), decls, cls)
    _refresh_docs()


# ---- episodes ----------------------------------------------------------------------------------

def run(scenario: Union[Scenario, PathLike], planner: str = "cmpc", params: Optional[Mapping[str, Any]] = None,
        seed: Optional[int] = None, steps: bool = True, wall_clock_limit: float = 0.0,
        stall_time: float = 10.0) -> Result:
    """Runs one episode and returns its Result: ``metrics`` (dict), ``trace`` (dict of NumPy
    arrays, trace.csv's columns), ``events``, ``steps`` (per-step plans: branches, risk regions,
    occluded regions; when ``steps``), ``params`` (resolved), ``status``.

    ``params`` override the planner's parameters like ``--set planner.KEY=VALUE`` (after the
    scenario's ``planners:`` section); ``seed`` replaces the scenario's. The same call gives the
    same metrics as ``occnav run`` bit for bit (measured times aside).
    """
    sc = load_scenario(scenario)
    return _occnav._run(sc, planner, _overrides(params), seed, bool(steps), float(wall_clock_limit),
                        float(stall_time))


def compare(scenario: Union[Scenario, PathLike], planners: Optional[Iterable[str]] = None,
            seed: Optional[int] = None, steps: bool = False) -> dict:
    """Runs each planner (default: every registered one) on the scenario like ``occnav compare``;
    returns {name: Result} in order."""
    sc = load_scenario(scenario)
    names = list(planners) if planners is not None else [p["name"] for p in _occnav._planners()]
    for n in names:  # every name checked before anything runs
        _occnav._resolve_params(n, sc, [])
    return {n: run(sc, n, seed=seed, steps=steps) for n in names}


# ---- sweeps and tables -------------------------------------------------------------------------

def load_suite(source: Union[PathLike, Mapping[str, Any], Suite], name: str = "<python>") -> Suite:
    """Loads a suite: a file, YAML text (a string with a newline), or a dict in the suite format
    (scenario files then resolve against the current folder). Strict like the CLI."""
    if isinstance(source, Suite):
        return source
    if isinstance(source, Mapping):
        # JSON is YAML: the dict goes through the same strict loader as a file.
        return _occnav._load_suite_text(_json.dumps(source), _os.path.join(_os.getcwd(), name))
    if isinstance(source, str) and "\n" in source:
        return _occnav._load_suite_text(source, _os.path.join(_os.getcwd(), name))
    return _occnav._load_suite_file(_os.fspath(source))


def run_suite(suite: Union[PathLike, Mapping[str, Any], Suite], db: PathLike, jobs: int = 1,
              retry_failed: bool = False, scenes: Optional[int] = None,
              progress: Optional[Callable[[dict], None]] = None) -> dict:
    """Runs a suite's cases into the SQLite results database ``db`` (like ``occnav sweep``:
    parallel on ``jobs`` threads, resuming, every episode committed on its own) and returns the
    summary (cases, skipped, ran, failed, interrupted, elapsed_s, db). ``scenes`` caps every
    generated source (like ``reproduce --scenes``). ``progress(dict)`` is called after each
    episode. Ctrl-C stops after the episodes in flight and raises KeyboardInterrupt."""
    s = load_suite(suite)
    parent = _os.path.dirname(_os.fspath(db))
    if parent:
        _os.makedirs(parent, exist_ok=True)
    return _occnav._run_suite(s, _os.fspath(db), int(jobs), bool(retry_failed), scenes, progress)


def metric_keys() -> list:
    """The metric keys, in the fixed order of results and databases."""
    return _occnav._metric_keys()


class Results:
    """A results database opened to read: rows() as dicts, arrays() as NumPy columns, table()."""

    def __init__(self, path: PathLike):
        self._db = _occnav._open_results(_os.fspath(path))

    @property
    def path(self) -> str:
        return self._db.path

    @property
    def suite_name(self) -> str:
        return self._db.suite_name

    def __len__(self) -> int:
        return len(self._db._rows())

    def rows(self) -> list:
        """Every episode in case order: case_id, planner, scenario, family, seed, params and grid
        (dicts), status, error, wall_s, started_at, finished_at and every metric."""
        out = []
        for r in self._db._rows():
            r["params"] = _json.loads(r["params_json"] or "{}")
            r["grid"] = _json.loads(r["grid_json"] or "{}")
            out.append(r)
        return out

    def arrays(self) -> dict:
        """The rows as {column: NumPy array} (numbers as float64, text as str arrays)."""
        rows = self._db._rows()
        keys = [k for k in (rows[0].keys() if rows else []) if not k.endswith("_json")]
        out = {}
        for k in keys:
            vals = [r[k] for r in rows]
            out[k] = _np.array(vals, dtype=float) if all(isinstance(v, (int, float)) for v in vals) else _np.array(vals)
        return out

    def experiments(self) -> list:
        """One entry per sweep invocation (the manifest: commit, build, CPU, times)."""
        return _json.loads(self._db._experiments_json())

    def table(self, layout: str = "comparison", format: str = "md", family: str = "", scenario: str = ""):
        """Table I (``comparison``) or II (``ablation``) as text (md, csv, tex, json) or, with
        format="rows", as dicts with 95% intervals."""
        return _occnav._table(self._db, layout, format, family, scenario)


def open_results(path: PathLike) -> Results:
    """Opens a results database written by run_suite or ``occnav sweep`` (InputError when it is
    missing or not an occnav database)."""
    return Results(path)


def table(source: Union[PathLike, Results, Sequence[Mapping[str, Any]]], layout: str = "comparison",
          format: str = "md", family: str = "", scenario: str = ""):
    """The paper's table from a database (path or Results) or from rows (as Results.rows()
    gives them, possibly filtered): text in md, csv, tex or json, or dicts with format="rows"."""
    if isinstance(source, Results):
        src = source._db
    elif isinstance(source, (str, _os.PathLike)):
        src = Results(source)._db
    else:
        src = [dict(r, params_json=_json.dumps(r.get("params", {})), grid_json=_json.dumps(r.get("grid", {})))
               if "params_json" not in r else r for r in source]
    return _occnav._table(src, layout, format, family, scenario)


# ---- docstrings from the declared parameters ---------------------------------------------------

def _param_line(p: dict) -> str:
    rng = ""
    if p["kind"] in ("number", "integer", "list") and (p["min"] > -1e299 or p["max"] < 1e299):
        rng = f", range [{p['min']:g}, {p['max']:g}]"
    if p["kind"] == "choice":
        rng = ", one of " + "/".join(p["choices"])
    unit = f" {p['unit']}" if p["unit"] else ""
    return f"      {p['key']} ({p['kind']}, default {p['default']!r}{unit}{rng}): {p['doc']}"


def planner_docs() -> str:
    """Every planner with its declared parameters, as text (also in help(occnav.run))."""
    lines = ["Planners and their parameters (params={key: value}):", ""]
    for info in _occnav._planners():
        ext = ", Python" if info["external"] else ""
        lines.append(f"  {info['name']} ({info['paper_name']}{ext}): {info['description']}")
        lines += [_param_line(p) for p in info["params"]]
        lines.append("")
    return "\n".join(lines)


_RUN_DOC = _inspect.cleandoc(run.__doc__)


def _refresh_docs() -> None:
    run.__doc__ = _RUN_DOC + "\n" + planner_docs()


_refresh_docs()

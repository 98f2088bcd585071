"""stwo: backhaul-aware multi-UAV path planning (STWO and its baselines) from Python.

The planners are the C++ library's (stwo._core), run through the same code as
the `stwo` command line: a Result's to_json() is the text of
`stwo plan --no-timing --out`, byte for byte. Bad input raises ValueError with
the command line's message, options named as the keyword arguments (uavs=, not
--uavs); an option of the wrong type raises TypeError. numpy is required.
See docs/PYTHON.md.

    import stwo
    s = stwo.default_scenario(uavs=40)
    r = stwo.plan(s, method="stwo")
    r.metrics["peak_load"], r.paths[0].shape, r.link_loads.shape
    rows = stwo.compare(s, methods=["vanilla", "stwo"])
"""

import json as _json
import numbers as _numbers
import os as _os
import re as _re

try:  # the arrays of a Result are numpy arrays: refuse now, not at the first plan
    import numpy as _np
except ImportError as _e:
    raise ImportError(f"stwo needs numpy ({_e}): install it (Debian: apt-get install python3-numpy; "
                      "or pip install numpy) for this python") from _e

from . import _core
from ._core import Result, Scenario

__all__ = ["Result", "Scenario", "load_scenario", "default_scenario", "plan", "compare", "METHODS", "OPTIONS"]
__version__ = _core.VERSION

# The paper's four methods, the default of compare(); every method and its
# label are in _core.METHOD_REGISTRY.
METHODS = tuple(m["name"] for m in _core.METHOD_REGISTRY if m["paper"])


def load_scenario(path_or_dict):
    """A scenario from a JSON file (str or path-like) or from a dict of the
    file's shape (docs/FORMATS.md). Checked at once, as `stwo plan` checks it."""
    if isinstance(path_or_dict, Scenario):
        return path_or_dict
    if isinstance(path_or_dict, dict):
        # allow_nan=False: NaN and infinity are not JSON, so not scenarios.
        return _core.scenario_from_text(_json.dumps(path_or_dict, allow_nan=False), "scenario dict")
    if isinstance(path_or_dict, (str, _os.PathLike)):
        return _core.load_scenario_file(_os.fspath(path_or_dict))
    raise TypeError(f"load_scenario: expected a path or a dict, got {type(path_or_dict).__name__}")


# The command line's names in the native part's messages, as the keyword
# arguments a Python caller passed ("--uavs" -> "uavs", "--no-tables" -> "tables=False").
_FLAGS = {"--uavs": "uavs", "--seed": "seed", "--rate-mbps": "rate_mbps", "--agg-core-gbps": "agg_core_gbps",
          "--bs-agg-gbps": "bs_agg_gbps", "--horizon": "horizon", "--allow-wait": "allow_wait",
          "--handover-cost": "handover_cost", "--own-traffic": "own_traffic",
          "--table-memory-mb": "table_memory_mb", "--no-tables": "tables=False",
          "--method": "method", "--methods": "methods"}
_FLAG_RE = _re.compile(r"(?<![\w-])(" + "|".join(sorted(map(_re.escape, _FLAGS), key=len, reverse=True)) + r")(?![\w-])")


def _native(call, *args, **kwargs):
    try:
        return call(*args, **kwargs)
    except ValueError as e:
        raise ValueError(_FLAG_RE.sub(lambda m: _FLAGS[m.group(1)], str(e))) from None


# Each option's kind: int, float or bool; None is "not given" where allowed.
_KINDS = {"uavs": "int", "seed": "int", "rate_mbps": "float", "agg_core_gbps": "float", "bs_agg_gbps": "float",
          "horizon": "int", "allow_wait": "bool", "handover_cost": "float", "own_traffic": "bool",
          "table_memory_mb": "float", "tables": "bool"}
_NONE_OK = {"uavs", "seed", "rate_mbps", "agg_core_gbps", "bs_agg_gbps", "horizon", "handover_cost"}
_INT_MAX = {"uavs": 2**31 - 1, "horizon": 2**31 - 1, "seed": 2**63 - 1}


def _checked(where, name, value):
    """`value` converted for the native part, or TypeError/ValueError naming `name`."""
    kind = _KINDS[name]
    if value is None and name in _NONE_OK:
        return None
    is_bool = isinstance(value, (bool, _np.bool_))
    if kind == "bool":
        if not is_bool:
            raise TypeError(f"{where}: {name} must be True or False, got {type(value).__name__} {value!r}")
        return bool(value)
    if kind == "int":
        if is_bool or not isinstance(value, _numbers.Integral):
            raise TypeError(f"{where}: {name} must be an int, got {type(value).__name__} {value!r}")
        value = int(value)
        if abs(value) > _INT_MAX[name]:
            raise ValueError(f"{where}: {name} must be at most {_INT_MAX[name]}, got {value}")
        return value
    if is_bool or not isinstance(value, _numbers.Real):
        raise TypeError(f"{where}: {name} must be a number, got {type(value).__name__} {value!r}")
    return float(value)


def default_scenario(uavs=None, seed=None):
    """The paper's default scenario (embedded), with `uavs` UAVs drawn from its
    generator with `seed` when given (as `stwo scenario --uavs N --seed S`)."""
    where = "default_scenario"
    return _native(_core.default_scenario, uavs=_checked(where, "uavs", uavs), seed=_checked(where, "seed", seed))


# plan()'s and compare()'s options: `stwo plan`'s overrides and search settings.
OPTIONS = ("uavs", "seed", "rate_mbps", "agg_core_gbps", "bs_agg_gbps", "horizon", "allow_wait",
           "handover_cost", "own_traffic", "table_memory_mb", "tables")


def _scenario(scenario):
    return scenario if isinstance(scenario, Scenario) else load_scenario(scenario)


def _plan(where, scenario, methods, options, option="methods"):
    unknown = sorted(set(options) - set(OPTIONS))
    if unknown:
        raise TypeError(f"{where}: unknown option {unknown[0]!r} (options: {', '.join(OPTIONS)})")
    for m in methods:
        if not isinstance(m, str):
            raise TypeError(f"{where}: {option} must be {'a string' if option == 'method' else 'strings'}, "
                            f"got {type(m).__name__} {m!r}")
    checked = {name: _checked(where, name, value) for name, value in options.items()}
    return _native(_core.plan_methods, _scenario(scenario), methods, option, **checked)


def plan(scenario, method="stwo", **options):
    """Plans every UAV of `scenario` (a Scenario, path or dict) with one method:
    a name of `stwo methods` (METHODS: the paper's four); returns a Result. The GIL is released
    while planning. Options, as `stwo plan`'s:

      uavs=N, seed=S        regenerate N UAVs / with seed S from uav_generator
      rate_mbps=R           every UAV's rate
      agg_core_gbps=C, bs_agg_gbps=C   every link of that kind
      horizon=H, allow_wait=True       motion.horizon, motion.allow_wait
      handover_cost=H, own_traffic=True cost.handover_cost, cost.count_own_traffic
      table_memory_mb=M     memory for the exact cost-to-go tables (default 3072)
      tables=False          plain heuristic only (--no-tables)
    """
    return _plan("plan", scenario, [method], options, "method")[0]


def compare(scenario, methods=None, *, as_frame=False, **options):
    """Runs several methods (all four by default) on the same scenario, like
    `stwo compare --format json`: a list of {"method", "metrics", "stats"}
    dicts, one per method. `options` are plan()'s. With as_frame=True, a
    pandas DataFrame instead, one row per method, metrics and stats flattened
    into columns (pandas must be installed)."""
    if methods is None:
        methods = list(METHODS)
    elif isinstance(methods, str):
        methods = methods.split(",")
    elif not isinstance(methods, (list, tuple)):
        raise TypeError(f"compare: methods must be a list of strings or one comma-separated string, "
                        f"got {type(methods).__name__} {methods!r}")
    results = _plan("compare", scenario, list(methods), options)
    rows = [{"method": r.method, "metrics": r.metrics, "stats": r.stats} for r in results]
    if not as_frame:
        return rows
    import pandas  # optional: only this form needs it

    return pandas.json_normalize(rows)

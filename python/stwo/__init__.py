"""stwo: backhaul-aware multi-UAV path planning (STWO and its baselines) from Python.

The planners are the C++ library's (stwo._core), run through the same code as
the `stwo` command line: a Result's to_json() is the text of
`stwo plan --no-timing --out`, byte for byte. Bad input raises ValueError with
the command line's message. See docs/PYTHON.md.

    import stwo
    s = stwo.default_scenario(uavs=40)
    r = stwo.plan(s, method="stwo")
    r.metrics["peak_load"], r.paths[0].shape, r.link_loads.shape
    rows = stwo.compare(s, methods=["vanilla", "stwo"])
"""

import json as _json
import os as _os

from . import _core
from ._core import Result, Scenario

__all__ = ["Result", "Scenario", "load_scenario", "default_scenario", "plan", "compare", "METHODS", "OPTIONS"]
__version__ = _core.VERSION

METHODS = ("vanilla", "signal", "optical", "stwo")


def load_scenario(path_or_dict):
    """A scenario from a JSON file (str or path-like) or from a dict of the
    file's shape (SPEC §6). Checked at once, as `stwo plan` checks it."""
    if isinstance(path_or_dict, Scenario):
        return path_or_dict
    if isinstance(path_or_dict, dict):
        # allow_nan=False: NaN and infinity are not JSON, so not scenarios.
        return _core.scenario_from_text(_json.dumps(path_or_dict, allow_nan=False), "scenario dict")
    if isinstance(path_or_dict, (str, _os.PathLike)):
        return _core.load_scenario_file(_os.fspath(path_or_dict))
    raise TypeError(f"load_scenario: expected a path or a dict, got {type(path_or_dict).__name__}")


def default_scenario(uavs=None, seed=None):
    """The paper's default scenario (embedded), with `uavs` UAVs drawn from its
    generator with `seed` when given (as `stwo scenario --uavs N --seed S`)."""
    return _core.default_scenario(uavs=uavs, seed=seed)


# plan()'s and compare()'s options: `stwo plan`'s overrides and search settings.
OPTIONS = ("uavs", "seed", "rate_mbps", "agg_core_gbps", "bs_agg_gbps", "horizon", "allow_wait",
           "handover_cost", "own_traffic", "table_memory_mb", "tables")


def _scenario(scenario):
    return scenario if isinstance(scenario, Scenario) else load_scenario(scenario)


def _plan(where, scenario, methods, options, option="--methods"):
    unknown = sorted(set(options) - set(OPTIONS))
    if unknown:
        raise TypeError(f"{where}: unknown option {unknown[0]!r} (options: {', '.join(OPTIONS)})")
    return _core.plan_methods(_scenario(scenario), methods, option, **options)


def plan(scenario, method="stwo", **options):
    """Plans every UAV of `scenario` (a Scenario, path or dict) with one method:
    vanilla, signal, optical or stwo; returns a Result. The GIL is released
    while planning. Options, as `stwo plan`'s:

      uavs=N, seed=S        regenerate N UAVs / with seed S from uav_generator
      rate_mbps=R           every UAV's rate
      agg_core_gbps=C, bs_agg_gbps=C   every link of that kind
      horizon=H, allow_wait=True       motion.horizon, motion.allow_wait
      handover_cost=H, own_traffic=True cost.handover_cost, cost.count_own_traffic
      table_memory_mb=M     memory for the exact cost-to-go tables (default 3072)
      tables=False          plain heuristic only (--no-tables)
    """
    if not isinstance(method, str):
        raise TypeError(f"plan: method must be a string, got {type(method).__name__}")
    return _plan("plan", scenario, [method], options, "--method")[0]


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
    results = _plan("compare", scenario, list(methods), options)
    rows = [{"method": r.method, "metrics": r.metrics, "stats": r.stats} for r in results]
    if not as_frame:
        return rows
    import pandas  # optional: only this form needs it

    return pandas.json_normalize(rows)

"""The Python API (docs/PYTHON.md) against the command line: the same bytes, the same
messages, numpy arrays of the documented shapes."""
import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import stwo


@pytest.mark.parametrize("method", stwo.METHODS)
def test_to_json_is_the_cli_result_file_byte_for_byte(cli, tmp_path, method):
    r = stwo.plan(stwo.default_scenario(uavs=12, seed=3), method=method)
    run = cli("plan", "--uavs", 12, "--seed", 3, "--method", method, "--no-timing", "--out", "r.json")
    assert run.returncode == 0, run.stderr
    assert r.to_json() == (tmp_path / "r.json").read_text()


def test_a_scenario_file_with_overrides_gives_the_cli_bytes(cli, tmp_path):
    assert cli("scenario", "--uavs", 9, "--out", "s.json").returncode == 0
    s = stwo.load_scenario(tmp_path / "s.json")
    r = stwo.plan(s, "optical", rate_mbps=1500, agg_core_gbps=60, horizon=300, allow_wait=True)
    run = cli("plan", "--scenario", "s.json", "--method", "optical", "--rate-mbps", 1500,
              "--agg-core-gbps", 60, "--horizon", 300, "--allow-wait", "--no-timing", "--out", "r.json")
    assert run.returncode == 0, run.stderr
    assert r.to_json() == (tmp_path / "r.json").read_text()
    # A dict of the same content plans the same.
    d = json.loads((tmp_path / "s.json").read_text())
    r2 = stwo.plan(d, "optical", rate_mbps=1500, agg_core_gbps=60, horizon=300, allow_wait=True)
    assert r2.to_json() == r.to_json()


def test_arrays_have_the_documented_shapes_and_agree_with_the_file():
    r = stwo.plan(stwo.default_scenario(uavs=10), "stwo")
    f = json.loads(r.to_json())
    assert len(r.paths) == len(r.serving) == len(r.rsrp) == len(f["uavs"]) == 10
    for k, u in enumerate(f["uavs"]):
        steps = u["arrival"] - u["departure"] + 1
        assert r.paths[k].dtype == np.int32 and r.paths[k].shape == (steps, 2)
        assert r.serving[k].dtype == np.int32 and r.serving[k].shape == (steps,)
        assert r.rsrp[k].dtype == np.float64 and r.rsrp[k].shape == (steps,)
        assert r.paths[k].tolist() == u["path"]
        assert r.serving[k].tolist() == u["serving_bs"]
        assert r.rsrp[k].tolist() == u["rsrp_dbm"]
        assert r.uav_ids[k] == u["id"]
    assert r.link_names == [l["name"] for l in f["links"]]
    assert r.link_loads.dtype == np.float64
    assert r.link_loads.shape == (len(f["links"]), f["metrics"]["makespan"] + 1)
    assert r.link_loads.tolist() == [l["load_gbps"] for l in f["links"]]
    assert r.link_capacities.tolist() == [l["capacity_gbps"] for l in f["links"]]
    # Peak load is the largest load / capacity.
    assert r.metrics["peak_load"] == pytest.approx((r.link_loads / r.link_capacities[:, None]).max())
    assert r.metrics == f["metrics"]
    assert r.stats["expansions"] == f["stats"]["expansions"] and r.stats["wall_ms"] >= 0
    assert r.method == "stwo"
    assert json.loads(r.to_json(timing=True))["stats"]["wall_ms"] == r.stats["wall_ms"]


def test_compare_matches_the_cli_compare_json(cli):
    rows = stwo.compare(stwo.default_scenario(uavs=15), methods=["vanilla", "stwo"])
    run = cli("compare", "--uavs", 15, "--methods", "vanilla,stwo", "--format", "json")
    assert run.returncode == 0, run.stderr
    expected = json.loads(run.stdout)["results"]
    assert [r["method"] for r in rows] == ["vanilla", "stwo"]
    for got, want in zip(rows, expected):
        assert set(got) == {"method", "metrics", "stats"}
        assert got["method"] == want["method"]
        assert got["metrics"] == want["metrics"]
        assert got["stats"]["expansions"] == want["stats"]["expansions"]
    assert [r["method"] for r in stwo.compare(stwo.default_scenario(uavs=3))] == list(stwo.METHODS)


def test_default_scenario_is_the_cli_scenario(cli, tmp_path):
    assert cli("scenario", "--uavs", 7, "--seed", 5, "--out", "s.json").returncode == 0
    assert stwo.default_scenario(uavs=7, seed=5).to_json() == (tmp_path / "s.json").read_text()
    assert len(json.loads(stwo.default_scenario().to_json())["uavs"]) == 120  # the paper's N


def test_handover_and_own_traffic_options_give_the_cli_bytes(cli, tmp_path):
    r = stwo.plan(stwo.default_scenario(uavs=10), "stwo", handover_cost=120, own_traffic=True)
    run = cli("plan", "--uavs", 10, "--method", "stwo", "--handover-cost", 120, "--own-traffic", "--no-timing",
              "--out", "r.json")
    assert run.returncode == 0, run.stderr
    assert r.to_json() == (tmp_path / "r.json").read_text()
    cost = json.loads(r.to_json())["scenario"]["cost"]
    assert cost["handover_cost"] == 120 and cost["count_own_traffic"] is True
    plain = stwo.plan(stwo.default_scenario(uavs=10), "stwo")
    assert r.metrics["handovers"] < plain.metrics["handovers"]


def test_options_change_the_plan():
    base = stwo.default_scenario(uavs=8)
    r = stwo.plan(base, "vanilla", rate_mbps=2000)
    assert {u["rate_mbps"] for u in json.loads(r.to_json())["uavs"]} == {2000}
    assert len(stwo.plan(base, "vanilla", uavs=5).paths) == 5
    assert json.loads(stwo.plan(base, "vanilla", bs_agg_gbps=25).to_json())["links"][0]["capacity_gbps"] == 25
    # Without tables every path is still optimal: the first UAV (no load before
    # it) costs the same; later ones may differ, as ties may pick other paths.
    with_tables = json.loads(stwo.plan(base, "stwo").to_json())
    without = json.loads(stwo.plan(base, "stwo", tables=False).to_json())
    assert without["uavs"][0]["cost"] == pytest.approx(with_tables["uavs"][0]["cost"], rel=1e-9)
    assert without["stats"]["expansions"] > 10 * with_tables["stats"]["expansions"]


def test_errors_raise_value_error_with_the_cli_message(cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # relative paths, named as given, like the CLI's
    bad = json.loads(stwo.default_scenario(uavs=2).to_json())
    bad["base_stations"][2]["backhaul"][1] = "AGG9-CORE"
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    run = cli("plan", "--scenario", "bad.json", "--method", "stwo", "--out", "r.json")
    assert run.returncode == 1
    message = run.stderr.strip().removeprefix("stwo: error: ")
    assert "unknown link" in message
    with pytest.raises(ValueError) as e:
        stwo.load_scenario("bad.json")
    assert str(e.value) == message
    with pytest.raises(ValueError, match=r"^scenario dict: base_stations\[2\] \(BS3\)\.backhaul\[1\]: unknown link"):
        stwo.load_scenario(bad)

    cases = [
        (("plan", "--method", "astar"), lambda: stwo.plan(stwo.default_scenario(uavs=2), "astar")),
        (("plan", "--uavs", 0, "--method", "stwo"), lambda: stwo.plan(stwo.default_scenario(), uavs=0)),
        (("plan", "--uavs", 2, "--horizon", 20, "--method", "stwo"),
         lambda: stwo.plan(stwo.default_scenario(), uavs=2, horizon=20)),
        (("plan", "--scenario", "missing.json", "--method", "stwo"),
         lambda: stwo.load_scenario("missing.json")),
    ]
    for args, call in cases:
        run = cli(*args, "--out", "r.json")
        assert run.returncode in (1, 2), run.stderr
        with pytest.raises(ValueError) as e:
            call()
        # The CLI's message, its flags named as the keyword arguments given here.
        want = run.stderr.strip().removeprefix("stwo: error: ").replace("--method", "method").replace("--uavs", "uavs")
        assert str(e.value) == want, args
    (tmp_path / "not-json.json").write_text("{")
    with pytest.raises(ValueError, match="^not-json.json: malformed JSON"):
        stwo.load_scenario("not-json.json")
    with pytest.raises(ValueError):
        stwo.load_scenario({"grid": {"width": 1, "height": 1, "resolution_m": float("nan")}})
    with pytest.raises(ValueError, match="^table_memory_mb must be a positive number"):
        stwo.plan(stwo.default_scenario(uavs=2), table_memory_mb=0)
    with pytest.raises(ValueError, match=r"^methods: unknown method \"x\""):
        stwo.compare(stwo.default_scenario(uavs=2), methods=["stwo", "x"])
    with pytest.raises(TypeError, match="unknown option 'speed'"):
        stwo.plan(stwo.default_scenario(uavs=2), speed=3)
    with pytest.raises(TypeError):
        stwo.load_scenario(42)


def test_planning_releases_the_gil():
    scenario = stwo.default_scenario(uavs=60)
    span = {}

    def work():  # plans until at least 0.3 s have passed, however fast one plan is
        span["start"] = time.perf_counter()
        while time.perf_counter() - span["start"] < 0.3:
            stwo.plan(scenario, "stwo", tables=False, uavs=3)
        span["end"] = time.perf_counter()

    ticks = []
    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    assert span["end"] - span["start"] > 0.2, "the plan should take long enough to observe"
    inside = [x for x in ticks if span["start"] + 0.05 < x < span["end"] - 0.05]
    # With the GIL held for the whole call this thread could not run at all meanwhile.
    assert len(inside) > 10, f"{len(inside)} ticks of this thread during {span['end'] - span['start']:.2f} s"


def test_scenario_and_result_describe_themselves():
    s = stwo.default_scenario(uavs=3)
    assert s.name == "paper-default" and s.source == "default scenario"
    assert "paper-default" in repr(s)
    r = stwo.plan(s, "signal")
    assert repr(r).startswith("<stwo.Result signal, 3 UAVs")
    assert r.scenario.to_json() == s.to_json()
    assert stwo.__version__


def test_compare_as_frame_is_one_row_per_method():
    pandas = pytest.importorskip("pandas")  # optional; installed by scripts/install-deps.sh
    scenario = stwo.default_scenario(uavs=5)
    rows = stwo.compare(scenario, methods="vanilla,optical")
    frame = stwo.compare(scenario, methods="vanilla,optical", as_frame=True)
    assert isinstance(frame, pandas.DataFrame)
    assert frame["method"].tolist() == ["vanilla", "optical"]
    assert frame["metrics.peak_load"].tolist() == [r["metrics"]["peak_load"] for r in rows]
    assert frame["metrics.peak_load_by_kind.bs_agg"].tolist() == [
        r["metrics"]["peak_load_by_kind"]["bs_agg"] for r in rows]
    assert frame["stats.expansions"].tolist() == [r["stats"]["expansions"] for r in rows]


@pytest.mark.parametrize("call, where, name", [
    (lambda s: stwo.plan(s, method=3), "plan", "method"),
    (lambda s: stwo.plan(s, "stwo", uavs="x"), "plan", "uavs"),
    (lambda s: stwo.plan(s, "stwo", uavs=2.5), "plan", "uavs"),
    (lambda s: stwo.plan(s, "stwo", uavs=True), "plan", "uavs"),
    (lambda s: stwo.plan(s, "stwo", seed="1"), "plan", "seed"),
    (lambda s: stwo.plan(s, "stwo", rate_mbps="fast"), "plan", "rate_mbps"),
    (lambda s: stwo.plan(s, "stwo", horizon=[3]), "plan", "horizon"),
    (lambda s: stwo.plan(s, "stwo", allow_wait="yes"), "plan", "allow_wait"),
    (lambda s: stwo.plan(s, "stwo", tables=None), "plan", "tables"),
    (lambda s: stwo.plan(s, "stwo", table_memory_mb=None), "plan", "table_memory_mb"),
    (lambda s: stwo.compare(s, methods=["stwo", 4]), "compare", "methods"),
    (lambda s: stwo.compare(s, methods=7), "compare", "methods"),
    (lambda s: stwo.compare(s, handover_cost={}), "compare", "handover_cost"),
    (lambda s: stwo.default_scenario(uavs="9"), "default_scenario", "uavs"),
])
def test_a_wrong_option_type_raises_a_type_error_naming_the_parameter(call, where, name):
    with pytest.raises(TypeError) as e:
        call(stwo.default_scenario(uavs=2))
    message = str(e.value)
    assert message.startswith(f"{where}: {name} must be "), message
    assert "\n" not in message and "incompatible" not in message and "--" not in message, message


def test_options_accept_numpy_scalars_and_refuse_out_of_range_ints():
    s = stwo.default_scenario(uavs=2)
    r = stwo.plan(s, "vanilla", uavs=np.int64(3), rate_mbps=np.float32(500), allow_wait=np.bool_(False))
    assert len(r.paths) == 3
    with pytest.raises(ValueError, match=r"^plan: uavs must be at most 2147483647, got 10000000000$"):
        stwo.plan(s, uavs=10**10)


def test_messages_name_the_keyword_arguments_not_the_cli_flags():
    s = stwo.default_scenario(uavs=2)
    for kwargs, want in [({"uavs": -1}, "uavs must be positive, got -1"),
                         ({"seed": -1}, "seed must be >= 0"),
                         ({"rate_mbps": 0}, "rate_mbps must be a positive number"),
                         ({"agg_core_gbps": -2.0}, "agg_core_gbps must be a positive number"),
                         ({"bs_agg_gbps": float("nan")}, "bs_agg_gbps must be a positive number"),
                         ({"horizon": 0}, "horizon must be positive"),
                         ({"handover_cost": -1}, "handover_cost must be a number >= 0"),
                         ({"table_memory_mb": -3}, "table_memory_mb must be a positive number")]:
        with pytest.raises(ValueError) as e:
            stwo.plan(s, "stwo", **kwargs)
        assert str(e.value) == want, kwargs
    with pytest.raises(ValueError, match=r'^method: unknown method "astar"'):
        stwo.plan(s, "astar")
    with pytest.raises(ValueError, match=r"^uavs must be positive, got 0$"):
        stwo.default_scenario(uavs=0)
    # A scenario without a generator: the advice names the keyword arguments.
    d = json.loads(s.to_json())
    del d["uav_generator"]
    with pytest.raises(ValueError) as e:
        stwo.plan(d, "stwo", uavs=3)
    assert "uavs and seed need a uav_generator" in str(e.value) and "--" not in str(e.value)


def test_import_without_numpy_fails_at_import_with_a_clear_message(tmp_path):
    # A numpy that cannot be imported, first on the path.
    (tmp_path / "numpy").mkdir()
    (tmp_path / "numpy" / "__init__.py").write_text("raise ImportError(\"No module named 'numpy'\")\n")
    package = os.path.dirname(os.path.dirname(os.path.abspath(stwo.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), package]))
    run = subprocess.run([sys.executable, "-c", "import stwo"], capture_output=True, text=True, env=env)
    assert run.returncode == 1
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: stwo needs numpy (No module named 'numpy'): install it"), run.stderr


def test_the_method_registry_is_the_cli_one(cli):
    run = cli("methods", "--format", "json")
    assert run.returncode == 0, run.stderr
    rows = json.loads(run.stdout)
    assert rows == stwo._core.METHOD_REGISTRY
    assert stwo.METHODS == tuple(r["name"] for r in rows if r["paper"])

"""docs/PYTHON.md's example runs as written: its ```python blocks, in order, in
one namespace (like a notebook), draw the link-load figure."""
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]


def python_blocks(markdown):
    return re.findall(r"^```python\n(.*?)^```", markdown, flags=re.S | re.M)


def test_the_python_page_example_runs_and_draws_the_figure(tmp_path, monkeypatch):
    blocks = python_blocks((ROOT / "docs" / "PYTHON.md").read_text())
    assert len(blocks) >= 3
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for block in blocks:
        exec(compile(block, "docs/PYTHON.md", "exec"), namespace)
    png = (tmp_path / "python-link-load.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    assert (tmp_path / "stwo-result.json").read_text() == namespace["results"]["stwo"].to_json()
    assert [row["method"] for row in namespace["rows"]] == ["vanilla", "signal", "stwo"]

"""Exit 0 when two sweep CSV files agree in every column but the timing ones.

    same_csv.py A.csv B.csv

Timing columns (wall_ms and its statistics, every column whose name starts
with "wall_ms") are the only ones allowed to differ between a sharded run on a
cluster and a local run. Prints the first difference otherwise.
"""
import csv
import sys


def rows_without_timing(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"same_csv.py: {path} is empty")
    keep = [i for i, name in enumerate(rows[0]) if not name.startswith("wall_ms")]
    return [[row[i] for i in keep] for row in rows]


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: same_csv.py A.csv B.csv")
    a, b = (rows_without_timing(p) for p in sys.argv[1:])
    if len(a) != len(b):
        sys.exit(f"same_csv.py: {len(a)} rows in {sys.argv[1]}, {len(b)} in {sys.argv[2]}")
    for n, (ra, rb) in enumerate(zip(a, b)):
        if ra != rb:
            sys.exit(f"same_csv.py: row {n} differs:\n  {ra}\n  {rb}")
    print(f"same_csv.py: {sys.argv[1]} and {sys.argv[2]} agree ({len(a) - 1} rows, timing aside)")


if __name__ == "__main__":
    main()

"""Tables as a list of rows (dicts with the same keys): CSV for machines, Markdown for people."""

import csv
from collections.abc import Sequence
from pathlib import Path


def write_csv(path: Path, rows: Sequence[dict]) -> None:
    with path.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def markdown(rows: Sequence[dict], formats: dict[str, str] | None = None) -> str:
    """A GitHub-flavoured Markdown table; ``formats`` maps a column to a format spec."""
    formats = formats or {}
    keys = list(rows[0])
    cells = [[_fmt(row[k], formats.get(k)) for k in keys] for row in rows]
    widths = [max(len(k), *(len(c[i]) for c in cells)) for i, k in enumerate(keys)]
    lines = [
        "| " + " | ".join(k.ljust(w) for k, w in zip(keys, widths, strict=True)) + " |",
        "|" + "|".join("-" * (w + 2) for w in widths) + "|",
    ]
    for c in cells:
        lines.append("| " + " | ".join(v.rjust(w) for v, w in zip(c, widths, strict=True)) + " |")
    return "\n".join(lines) + "\n"


def _fmt(value, spec: str | None) -> str:
    if value is None:
        return "–"
    if spec is not None and isinstance(value, int | float):
        return format(value, spec)
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)

"""Writing the evaluation table into EVALUATION.md between markers, keeping the prose around it."""

from __future__ import annotations

from pathlib import Path

BEGIN = "<!-- motiongen eval table: begin -->"
END = "<!-- motiongen eval table: end -->"


def write_table(path: Path, table: str):
    path = Path(path)
    block = f"{BEGIN}\n{table.strip()}\n{END}"
    if path.is_file():
        text = path.read_text()
        if BEGIN in text and END in text:
            head, rest = text.split(BEGIN, 1)
            _, tail = rest.split(END, 1)
            path.write_text(head + block + tail)
            return
        path.write_text(text.rstrip() + "\n\n" + block + "\n")
        return
    path.write_text(f"# Evaluation\n\n{block}\n")

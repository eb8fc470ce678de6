"""Writing the evaluation table into EVALUATION.md between markers, keeping the prose around it."""

from __future__ import annotations

from pathlib import Path


def write_table(path: Path, table: str, marker: str = "motiongen eval table"):
    """Put ``table`` between the ``<!-- {marker}: begin/end -->`` markers of ``path`` (kept text around
    them), appended if the file has none, or as a new file."""
    path = Path(path)
    begin, end = f"<!-- {marker}: begin -->", f"<!-- {marker}: end -->"
    block = f"{begin}\n{table.strip()}\n{end}"
    if path.is_file():
        text = path.read_text()
        if begin in text and end in text:
            head, rest = text.split(begin, 1)
            _, tail = rest.split(end, 1)
            path.write_text(head + block + tail)
            return
        path.write_text(text.rstrip() + "\n\n" + block + "\n")
        return
    path.write_text(f"# Evaluation\n\n{block}\n")

"""The documentation as the tests read it: the README front page and the pages of the site in docs/."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOCS = ROOT / "docs"


def pages() -> list[Path]:
    """The README and every Markdown page of the documentation, in a fixed order."""
    return [README] + sorted(p for p in DOCS.rglob("*.md") if "_build" not in p.parts and "generated" not in p.parts)


def page(name: str) -> str:
    """The text of one documentation page, e.g. ``page("guide/damping.md")``."""
    return (DOCS / name).read_text()

"""The generated README as one self-contained HTML page: its tables, its verdicts, its plots inlined as base64 PNGs.

Converts the markdown that `sections` writes (headings, paragraphs, `- ` lists,
tables, images on a line of their own; inline code, bold, links and `<sub>`),
not markdown in general. The page needs no network: no script, no font, no
stylesheet from elsewhere; an image it cannot find is named in its place.
"""

from __future__ import annotations

import base64
import html
import re
from collections.abc import Sequence
from pathlib import Path

_IMAGE = re.compile(r"^!\[(?P<alt>[^\]]*)\]\((?P<src>[^)]+)\)$")
_INLINE = ((re.compile(r"`([^`]+)`"), r"<code>\1</code>"), (re.compile(r"\*\*([^*]+)\*\*"), r"<strong>\1</strong>"),
           (re.compile(r"\[([^\]]+)\]\(([^)]+)\)"), r'<a href="\2">\1</a>'))
STYLE = """body { font-family: sans-serif; margin: 2em; max-width: 110em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: left; }
th { background: #eee; }
img { max-width: 100%; }
code { background: #f4f4f4; }"""


def inline(text: str) -> str:
    """One line's text as HTML: escaped, then code spans, bold and links; `<sub>` kept."""
    out = html.escape(text, quote=False).replace("&lt;sub&gt;", "<sub>").replace("&lt;/sub&gt;", "</sub>")
    for pattern, replacement in _INLINE:
        out = pattern.sub(replacement, out)
    return out


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split(" | ")]


def _table(lines: Sequence[str]) -> list[str]:
    """A markdown table (header, rule, rows) as an HTML table."""
    head = "".join(f"<th>{inline(c)}</th>" for c in _cells(lines[0]))
    rows = ["<tr>" + "".join(f"<td>{inline(c)}</td>" for c in _cells(line)) + "</tr>" for line in lines[2:]]
    return ["<table>", f"<thead><tr>{head}</tr></thead>", "<tbody>", *rows, "</tbody>", "</table>"]


def _image(alt: str, src: str, folder: Path) -> str:
    path = folder / src
    if not path.is_file():
        return f"<p>(missing image: {html.escape(src)})</p>"
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return f'<figure><img alt="{html.escape(alt)}" src="data:image/png;base64,{data}"><figcaption>{inline(alt)}</figcaption></figure>'


def _kind(line: str) -> str | None:
    """A line's kind: None (blank), `own` (a heading or an image: a block alone), `table` or `text`."""
    if not line.strip():
        return None
    if line.startswith("#") or _IMAGE.match(line):
        return "own"
    return "table" if line.startswith("|") else "text"


def _blocks(lines: Sequence[str]) -> list[list[str]]:
    """The lines cut into blocks: at blank lines, around each heading and image, where a table starts or ends."""
    blocks: list[list[str]] = []
    previous = None
    for line in lines:
        kind = _kind(line)
        if kind is not None and kind == previous and kind != "own":
            blocks[-1].append(line)
        elif kind is not None:
            blocks.append([line])
        previous = kind
    return blocks


def _block(block: Sequence[str], folder: Path) -> list[str]:
    first = block[0]
    if first.startswith("#"):
        level = len(first) - len(first.lstrip("#"))
        return [f"<h{level}>{inline(first[level:].strip())}</h{level}>"]
    if (image := _IMAGE.match(first)) is not None:
        return [_image(image["alt"], image["src"], folder)]
    if first.startswith("|"):
        return _table(block)
    if first.startswith("- "):
        return ["<ul>", *[f"<li>{inline(line[2:])}</li>" for line in block], "</ul>"]
    return ["<p>" + " ".join(inline(line) for line in block) + "</p>"]


def page(lines: Sequence[str], folder: Path, title: str) -> str:
    """The whole HTML page of the README `lines`, images read from `folder`."""
    body = [html_line for block in _blocks(lines) for html_line in _block(block, folder)]
    head = f'<meta charset="utf-8"><title>{html.escape(title)}</title><style>\n{STYLE}\n</style>'
    return "\n".join(["<!DOCTYPE html>", '<html lang="en">', f"<head>{head}</head>", "<body>", *body, "</body>", "</html>"]) + "\n"

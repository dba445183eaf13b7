"""What the docs' outside-package tests share: a doc's code block, and a package laid out as pip leaves one."""

import re
import tomllib
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1] / "docs"


def code_block(doc: str, language: str, containing: str) -> str:
    """The one ```language block of docs/`doc` that contains `containing`."""
    blocks = re.findall(rf"```{language}\n(.*?)```", (DOCS / doc).read_text(), flags=re.S)
    [block] = [b for b in blocks if containing in b]
    return block


def write_package(site: Path, doc: str, module: str, containing: str, group: str) -> None:
    """docs/`doc`'s `module`.py (its block holding `containing`) in `site`, with a .dist-info giving the doc's entry point of `group`."""
    site.mkdir(parents=True, exist_ok=True)
    (site / f"{module}.py").write_text(code_block(doc, "python", containing))
    [(name, target)] = tomllib.loads(code_block(doc, "toml", group))["project"]["entry-points"][group].items()
    dist = site / f"{module}-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {module.replace('_', '-')}\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text(f"[{group}]\n{name} = {target}\n")

"""The docs cite only what a clone of the repository holds."""

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PAGES = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_a_page_cites_no_notes_outside_the_repository(page):
    """The reference notes live in ../shared, beside the repository, not in it: a reader of a clone has none of them."""
    assert not re.findall(r"\S*reference/[\w-]+\.md", page.read_text()), page


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_relative_link_of_a_page_is_a_file_of_the_repository(page):
    targets = re.findall(r"\]\(([^)#:\s]+)(?:#[^)]*)?\)", page.read_text())
    missing = [t for t in targets if not (page.parent / t).exists()]
    assert not missing, f"{page.name} links to {missing}"


def test_the_base_install_has_pandas_which_every_page_reads_results_with():
    """docs/concepts.md and docs/viewer.md read results and recordings with pandas: it is no extra's alone."""
    import tomllib

    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    assert any(re.match(r"pandas\b", dependency) for dependency in project["dependencies"])
    assert "pandas" in (REPO / "docs" / "concepts.md").read_text() and "import pandas" in (REPO / "docs" / "viewer.md").read_text()

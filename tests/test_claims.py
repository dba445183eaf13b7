"""The docs say only what the paired tables say: every claim links the row it rests on, and its word is that row's verdict.

The pages of results (`PAGES`) are read whole; on every page (`LINKING`) each claim link must name its row.

The convention (docs/results.md's opening): a claim links its row of a paired table as
`[<difference>, <verdict>](<board>#<pilot>/<condition>/<baseline>/<metric>)`, `<board>` a `*-paired*.csv` of
`leaderboards/` (relative to the page), each part as the CSV spells it with its spaces written `+`; the difference is
optional and, where given, is the row's at the precision shown.

A claim is a use of one of `CLAIMS`' words (case-insensitive, whole words). Each must be followed, before the next claim
word or the end of its sentence, by at least one such link, and every link there must satisfy the word: its verdict for
the verdict words, the sign of its difference and a verdict other than "no difference" for the comparatives (more
often, fewer ...). Sentences end at `.` (not `et al.`), `;`, `?` or `!` before a space, and at a list item; a table cell of a
hand-written page is a sentence too (the generated README's tables are the CSVs' rows themselves and are not read).
Not claims: a word in double quotes or backticks (mentioned, not used), and a sentence that opens by naming a
publication (`PUBLICATIONS`: it reports that paper's own finding).
"""

from __future__ import annotations

import csv
import re
from functools import cache
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
GENERATED = REPO / "leaderboards" / "README.md"
PAGES = [REPO / "docs" / "results.md", REPO / "docs" / "reddy.md", GENERATED]  # the pages of results
LINKING = sorted((REPO / "docs").glob("*.md")) + [REPO / "README.md", GENERATED]  # every page whose claim links are checked

LINK = re.compile(r"\[([^\]]*)\]\(([^)#\s]*[\w-]*paired[\w-]*\.csv)#([^)\s]+)\)")
VERDICTS = ("better", "worse", "no difference")
# a claim word's pattern -> what each row it rests on must say: a verdict, "not better", or the difference's sign ("+", "-")
CLAIMS = {
    r"does not beat|do not beat|not better|does not help|do not help": "not better",
    r"no difference|not distinguishable|indistinguishable|not significant|ties?": "no difference",
    r"better|beats?|beating|helps?|helped|improves?|outperforms?": "better",
    r"worse|hurts?": "worse",
    r"more often|crash(?:es)? more": "+",
    r"less often|crash(?:es)? less|fewer": "-",
}
CLAIM = re.compile("|".join(rf"\b(?:{p})\b" for p in CLAIMS), re.IGNORECASE)
MENTIONED = re.compile(r'"[^"]*"|`[^`]*`')
PUBLICATIONS = re.compile(r"^[\s*(]*(the paper|reddy|yoneda|their|theirs|mcmahan|singh)\b", re.IGNORECASE)
SENTENCE_END = re.compile(r"(?<=[.;?!])(?<! al\.)\s+|\n(?=\s*- )")


@cache
def rows_of(board: Path) -> dict[tuple[str, ...], dict]:
    """A paired CSV's rows by (pilot, condition, baseline, metric)."""
    return {(r["pilot"], r["condition"], r["baseline"], r["metric"]): r for r in csv.DictReader(board.open())}


def row_of(page: Path, path: str, fragment: str) -> dict:
    board = (page.parent / path).resolve()
    key = tuple(part.replace("+", " ") for part in fragment.split("/"))
    assert board.is_file(), f"{page.name}: {path} is not a file"
    assert len(key) == 4 and key in rows_of(board), f"{page.name}: no row {fragment} in {board.name}"
    return rows_of(board)[key]


def prose(page: Path) -> str:
    """The page's text to read: no code blocks, the generated README without its tables."""
    kept, code = [], False
    for line in page.read_text().splitlines():
        code ^= line.startswith("```")
        if code or line.startswith("```"):
            continue
        if line.startswith("|"):
            line = "" if page == GENERATED else "\n".join(cell for cell in line.split("|") if cell.strip()) + "\n"
        kept.append(line)
    return "\n".join(kept)


def sentences(page: Path) -> list[str]:
    return [s for paragraph in re.split(r"\n\s*\n", prose(page)) for s in SENTENCE_END.split(paragraph) if s.strip()]


def claims(sentence: str) -> list[tuple[str, list[re.Match]]]:
    """(claim word, the links that follow it before the next claim word) for each claim word the sentence uses."""
    if PUBLICATIONS.match(sentence):
        return []
    links = list(LINK.finditer(sentence))
    blank = LINK.sub(lambda m: " " * len(m.group(0)), sentence)
    blank = MENTIONED.sub(lambda m: " " * len(m.group(0)), blank)
    words = list(CLAIM.finditer(blank))
    ends = [w.start() for w in words[1:]] + [len(sentence)]
    return [(w.group(0), [l for l in links if w.end() <= l.start() < end]) for w, end in zip(words, ends)]


def meaning(word: str) -> str:
    return next(want for pattern, want in CLAIMS.items() if re.fullmatch(pattern, word, re.IGNORECASE))


def holds(want: str, row: dict) -> bool:
    """Whether a row supports a claim word's meaning."""
    if want in VERDICTS:
        return row["verdict"] == want
    if want == "not better":
        return row["verdict"] != "better"
    return row["verdict"] != "no difference" and (float(row["difference"]) > 0) == (want == "+")


@pytest.mark.parametrize("page", LINKING, ids=lambda p: str(p.relative_to(REPO)))
def test_every_claim_link_names_a_row_and_says_its_verdict_and_difference(page):
    links = LINK.findall(page.read_text())
    assert page.name != "results.md" or links, f"{page.name} links no row"
    for text, path, fragment in links:
        row = row_of(page, path, fragment)
        number, _, verdict = text.rpartition(", ") if ", " in text else ("", "", text)
        assert verdict == row["verdict"], f"{page.name}: [{text}] links {fragment}, whose verdict is {row['verdict']}"
        if number:
            shown = len(number.partition(".")[2])
            assert float(number.replace("−", "-")) == pytest.approx(float(row["difference"]), abs=0.51 * 10 ** -shown), (
                f"{page.name}: [{text}] links {fragment}, whose difference is {row['difference']}")


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(REPO)))
def test_every_claim_word_is_followed_by_the_rows_it_rests_on(page):
    wrong = []
    for sentence in sentences(page):
        for word, links in claims(sentence):
            want = meaning(word)
            rows = [row_of(page, l.group(2), l.group(3)) for l in links]
            if not rows or not all(holds(want, row) for row in rows):
                shown = ", ".join(f"{l.group(3)}: {r['verdict']} {float(r['difference']):+.2f}" for l, r in zip(links, rows))
                wrong.append(f"'{word}' ({want}) in: {' '.join(sentence.split())[:300]} -> [{shown or 'no link'}]")
    assert not wrong, f"{page.name}: {len(wrong)} claims without the rows that say so:\n" + "\n".join(wrong)


def test_the_convention_is_written_in_the_opening_of_docs_results():
    opening = (REPO / "docs" / "results.md").read_text().split("\n## ")[0]
    assert "tests/test_claims.py" in opening and "#<pilot>/<condition>/<baseline>/<metric>" in opening


@pytest.mark.parametrize(("sentence", "fails"), [
    ("A0.5 beats AI.", True),
    ("A0.5 beats AI ([+0.15, better](../leaderboards/lunarlander-paired.csv#noisy/abeta+beta=0.5/ai/on_pad)).", False),
    ("A0.5 beats AI ([+0.06, no difference](../leaderboards/lunarlander-paired.csv#laggy/abeta+beta=0.5/bl/on_pad)).", True),
    ("It lands on the pad less often ([−0.11, worse](../leaderboards/lunarlander-paired.csv#laggy/abeta+beta=0.7/bl/on_pad)).", False),
    ("It lands on the pad more often ([−0.11, worse](../leaderboards/lunarlander-paired.csv#laggy/abeta+beta=0.7/bl/on_pad)).", True),
    ('A verdict is "better" or "worse" at 0.05.', False),
    ("The paper found A0.5 better than AI.", False),
])
def test_a_claim_fails_without_the_row_that_says_so(sentence, fails):
    page = REPO / "docs" / "results.md"
    found = [(w, [row_of(page, l.group(2), l.group(3)) for l in links]) for w, links in claims(sentence)]
    failed = any(not rows or not all(holds(meaning(w), r) for r in rows) for w, rows in found)
    assert failed == fails


def test_the_reports_link_a_row_in_the_form_this_test_reads():
    """`markdown.claim_link`, which the README's generated claims use, writes what `LINK` and `row_of` read back."""
    from blendbench.reports.markdown import claim_link

    page = REPO / "docs" / "results.md"
    row = next(iter(rows_of((REPO / "leaderboards" / "lunarlander-paired.csv").resolve()).values()))
    text, path, fragment = LINK.fullmatch(claim_link("../leaderboards/lunarlander-paired.csv", row | {"difference": float(row["difference"])})).groups()
    assert row_of(page, path, fragment) is row and text.endswith(row["verdict"])

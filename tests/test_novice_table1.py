"""The README's novice section: the paper's directions against blendbench's paired verdicts."""

from blendbench.reports.novice_table1 import PAPER, labels, ordering_points


def row(condition, baseline, metric, verdict):
    return {"condition": condition, "baseline": baseline, "metric": metric, "verdict": verdict}


def test_each_pair_is_called_matching_opposite_or_not_confirmed():
    rows = [row("abeta beta=0.5", "bl", "reward", "better"), row("abeta beta=0.3", "ai", "reward", "better"),
            row("hoai", "bl", "crash", "no difference")]
    points = {(c, b, m): v for c, b, m, _, v, _ in ordering_points(rows)}
    assert points[("A0.5", "BL", "reward")] == "better: matches"  # the paper: -25.6 against -183.7
    assert points[("A0.3", "AI", "reward")] == "better: opposite"  # the paper: -105.3 against -60.1
    assert points[("HoAI", "BL", "crash")] == "no difference: not confirmed (n.s.)"
    assert set(PAPER) <= set(labels()) and labels()[-2:] == ["ida", "adaptive"]


def test_the_papers_central_claim_comes_first_each_point_with_its_row():
    rows = [row(c, b, m, "better") for m in ("reward", "on_pad", "crash") for c in ("abeta beta=0.3", "abeta beta=0.5") for b in ("bl", "ai")]
    points = ordering_points(rows)
    assert [(c, b, m) for c, b, m, *_ in points[:3]] == [("A0.5", "AI", "reward"), ("A0.5", "AI", "on_pad"), ("A0.5", "AI", "crash")]
    assert all(p[5]["condition"] == {"A0.3": "abeta beta=0.3", "A0.5": "abeta beta=0.5"}[p[0]] for p in points)

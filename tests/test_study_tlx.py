"""NASA-TLX: raw and weighted scores, the 15 pairwise comparisons, answers through an injected `ask`."""

import pytest

from blendbench.errors import BlendbenchError
from blendbench.study.tlx import PAIRS, SUBSCALES, TLX, ask_tlx

RATINGS = {"mental": 70, "physical": 10, "temporal": 55, "performance": 40, "effort": 65, "frustration": 30}


def test_raw_tlx_is_the_mean_of_the_six_ratings():
    assert TLX(RATINGS).raw == pytest.approx(270 / 6)
    assert TLX(RATINGS).weighted is None


def test_weighted_tlx_counts_the_pairwise_winners():
    # mental wins all 5 of its pairs, effort 4, temporal 3, performance 2, frustration 1, physical 0
    rank = {"mental": 5, "effort": 4, "temporal": 3, "performance": 2, "frustration": 1, "physical": 0}
    choices = [max(pair, key=rank.get) for pair in PAIRS]
    tlx = TLX(RATINGS, tuple(choices))
    assert tlx.weights == rank and sum(tlx.weights.values()) == 15
    assert tlx.weighted == pytest.approx((5 * 70 + 4 * 65 + 3 * 55 + 2 * 40 + 1 * 30 + 0 * 10) / 15)


def scripted(answers):
    """An `ask` that returns `answers` in turn and keeps the prompts."""
    prompts, replies = [], iter(answers)

    def ask(prompt):
        prompts.append(prompt)
        return next(replies)

    return ask, prompts


def test_asking_rates_six_subscales_and_asks_again_after_a_bad_answer(capsys):
    ask, prompts = scripted(["70", "ten", "10", "55", "140", "40", "65", "30"])
    tlx = ask_tlx(ask, pairwise=False)
    assert tlx.ratings == {k: float(v) for k, v in RATINGS.items()}
    assert len(prompts) == 8 and prompts[1] == prompts[2]
    assert "a rating is a number from 0 to 100" in capsys.readouterr().out


def test_pairwise_questions_cover_all_15_pairs_in_a_seeded_random_order():
    def run(seed):
        ask, prompts = scripted(["50"] * 6 + ["1"] * 15)
        return ask_tlx(ask, pairwise=True, seed=seed), prompts[6:]

    (tlx, prompts), (again, same) = run(3), run(3)
    assert prompts == same and run(4)[1] != prompts
    assert tlx.choices == again.choices and sum(tlx.weights.values()) == 15
    assert len(prompts) == 15 and all("1) " in p and "2) " in p for p in prompts)
    shown = [frozenset(t for t in SUBSCALES if t.capitalize() in p or t.title() in p) for p in prompts]
    assert len(set(shown)) == 15


def test_a_saved_tlx_reads_back_and_bad_files_are_refused():
    tlx = TLX(RATINGS, tuple(pair[0] for pair in PAIRS))
    assert TLX.from_dict(tlx.to_dict()) == tlx
    with pytest.raises(BlendbenchError, match="0 to 100"):
        TLX.from_dict({"ratings": {**RATINGS, "effort": 101}})
    with pytest.raises(BlendbenchError, match="15 winners"):
        TLX.from_dict({"ratings": RATINGS, "choices": ["effort"] * 15})

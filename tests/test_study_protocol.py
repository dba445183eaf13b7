"""The protocol: the balanced Latin square, the participant's plan, the checks on the config."""

import itertools

import pytest
from omegaconf import OmegaConf

from blendbench.errors import BlendbenchError
from blendbench.study.latin_square import balanced_latin_square, order_for
from blendbench.study.protocol import participant_index, plan_trials
from test_study_support import paper_config

PAPER_ORDER = ["training", "BL1", "HoAI", "A0.3", "A0.5", "A0.7", "BL2", "AI"]


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6])
def test_latin_square_is_balanced(n):
    rows = balanced_latin_square(n)
    assert len(rows) == (n if n % 2 == 0 else 2 * n)
    for row in rows:
        assert sorted(row) == list(range(n))
    for position in range(n):  # every condition equally often in every position
        counts = [sum(row[position] == c for row in rows) for c in range(n)]
        assert len(set(counts)) == 1
    follows = [(a, b) for row in rows for a, b in zip(row, row[1:])]  # every ordered pair adjacent equally often
    assert len({follows.count(pair) for pair in itertools.permutations(range(n), 2)}) == 1


def test_three_conditions_give_all_six_orders_to_six_participants():
    orders = {tuple(order_for(i, ["A0.3", "A0.5", "A0.7"])) for i in range(6)}
    assert orders == set(itertools.permutations(["A0.3", "A0.5", "A0.7"]))
    assert order_for(6, "abc") == order_for(0, "abc")


def paper_plan(participant, **overrides):
    cfg = paper_config(*(f"{k}={v}" for k, v in overrides.items()))
    return plan_trials(OmegaConf.to_container(cfg.trials, resolve=True), participant, cfg.seed, cfg.episodes)


def test_plan_follows_the_paper_and_counterbalances_only_the_blending_trials():
    plans = {p: paper_plan(p) for p in ["P01", "P02", "P03", "P04", "P05", "P06"]}
    for trials in plans.values():
        names = [t.name for t in trials]
        assert names[:3] == ["training", "BL1", "HoAI"] and names[6:] == ["BL2", "AI"]
        assert sorted(names[3:6]) == ["A0.3", "A0.5", "A0.7"]
    assert len({tuple(t.name for t in trials) for trials in plans.values()}) == 6
    p01 = {t.name: t for t in plans["P01"]}
    assert p01["training"].practice and not p01["training"].tlx
    assert not p01["AI"].human and not p01["AI"].tlx and p01["BL1"].tlx
    assert p01["A0.5"].arbitrator == {"name": "abeta", "beta": 0.5} and p01["A0.5"].episodes == 100


def test_a_condition_has_the_same_seed_for_every_participant_and_its_own_across_conditions():
    seeds = {p: {t.name: t.seed for t in paper_plan(p)} for p in ["P01", "P02"]}
    assert seeds["P01"] == seeds["P02"]
    assert len(set(seeds["P01"].values())) == len(PAPER_ORDER)
    assert {t.name: t.seed for t in paper_plan("P01", seed=1)} != seeds["P01"]


@pytest.mark.parametrize("participant, index", [("P01", 0), ("P12", 11), ("subject-3", 2), ("S2x07", 6)])
def test_the_participants_number_is_their_index(participant, index):
    assert participant_index(participant) == index


@pytest.mark.parametrize("participant", ["alice", "P00", "01", "P01/../x", ""])
def test_a_participant_id_without_a_number_is_refused(participant):
    with pytest.raises(BlendbenchError, match="is not allowed"):
        participant_index(participant)


@pytest.mark.parametrize(
    "trials, match",
    [
        ([{"name": "X", "arbitrator": {"name": "bl"}, "colour": 1}], "is not allowed"),
        ([{"name": "X"}], "is not allowed"),
        ([{"name": "X", "arbitrator": {"name": "abeta", "beta": 2}}], "beta"),
        ([{"name": "X", "arbitrator": {"name": "bl"}, "episodes": 0}], "episodes"),
        ([{"name": "A.1", "arbitrator": {"name": "bl"}}, {"name": "A_1", "arbitrator": {"name": "bl"}}], "its own name"),
    ],
)
def test_bad_trials_are_refused_before_anyone_flies(trials, match):
    with pytest.raises(BlendbenchError, match=match):
        plan_trials(trials, "P01", 0, 2)

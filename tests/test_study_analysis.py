"""The analysis: Tables I-III and the statistics, on generated study data with planted effects, and on a real mini study."""

import csv

import minari
import numpy as np
import pandas as pd
import pytest
from scipy import stats

from blendbench.errors import BlendbenchError
from blendbench.study.analysis import analyze_study, kruskal_tests, per_participant, spearman_tests, table1, table2, table3
from blendbench.study.physio import read_csv
from blendbench.study.report import markdown_report
from blendbench.study.session import run_session
from blendbench.study.study_data import StudyData
from blendbench.study.tlx import SUBSCALES
from test_study_support import REAL_TIME, LinearCopilot, answers, simulator, study_config

CONDITIONS = ["BL1", "HoAI", "A0.3", "A0.5", "A0.7", "BL2", "AI"]
PARTICIPANTS = [f"P0{i}" for i in range(1, 7)]
REWARD_EFFECT = {"BL1": -150, "HoAI": -100, "A0.3": -90, "A0.5": 0, "A0.7": 10, "BL2": -120, "AI": -60}
MENTAL_EFFECT = {"BL1": 0, "HoAI": 30, "A0.3": -20, "A0.5": -15, "A0.7": -15, "BL2": 0}


def generated_study(episodes=40, seed=0) -> StudyData:
    """Six participants, the paper's seven conditions, and known structure:

    - reward = REWARD_EFFECT[condition] + noise (sd 20), and -1000 in the first 10 episodes (outside the last 30);
    - time per episode: the same distribution in every condition (no effect);
    - workload (raw TLX) falls as the participant's mean reward rises: exactly monotone;
    - mental demand = 50 + MENTAL_EFFECT + a participant offset (which Table II removes);
    - HR is noise, unrelated to anything.
    """
    rng = np.random.default_rng(seed)
    rows, trials = [], []
    for p, participant in enumerate(PARTICIPANTS):
        for index, condition in enumerate(CONDITIONS):
            rewards = REWARD_EFFECT[condition] + rng.normal(0, 20, episodes)
            rewards[:10] = -1000
            for episode, reward in enumerate(rewards):
                rows.append({"participant": participant, "condition": condition, "episode": episode, "source": "simulated",
                             "reward": reward, "time_per_episode_s": rng.normal(5, 1), "crash_rate": float(rng.random() < 0.5),
                             "success_rate": 0.0, "pad_rate": 0.0, "delta_actions_per_min": rng.normal(500, 50)})
            human = condition != "AI"
            ratings = {s: 40.0 for s in SUBSCALES} | {"mental": 50.0 + MENTAL_EFFECT.get(condition, 0) + 5 * p}
            trials.append({"participant": participant, "condition": condition, "index": index, "position": index,
                           "human": human, "arbitrator": "x", "source": "simulated",
                           **(ratings if human else {s: np.nan for s in SUBSCALES}),
                           "tlx_raw": np.nan, "tlx_weighted": np.nan, "HR": rng.normal(80, 8) if human else np.nan,
                           "HRV": np.nan, "RR": np.nan})
    data = StudyData(pd.DataFrame(rows), pd.DataFrame(trials))
    means = per_participant(data, 30).set_index(["participant", "condition"]).reward
    data.trials["tlx_raw"] = [100 - means[(t.participant, t.condition)] / 10 if t.human else np.nan for t in data.trials.itertuples()]
    return data


@pytest.fixture(scope="module")
def generated():
    data = generated_study()
    return data, per_participant(data, last_n=30)


def test_table1_entries_are_the_mean_and_sd_across_participants_of_the_last_30_episodes(generated):
    data, values = generated
    by_hand = [data.episodes.query("participant == @p and condition == 'A0.5' and episode >= 10").reward.mean() for p in PARTICIPANTS]
    table = table1(values, CONDITIONS)
    assert table.loc["A0.5", ("reward", "mean")] == pytest.approx(np.mean(by_hand))
    assert table.loc["A0.5", ("reward", "sd")] == pytest.approx(np.std(by_hand, ddof=1))
    assert list(table.index) == CONDITIONS
    assert np.isnan(table.loc["AI", ("workload", "mean")])  # nobody to ask
    assert table.loc["BL1", ("reward", "mean")] == pytest.approx(-150, abs=10)  # the -1000s are not in the last 30


def test_kruskal_wallis_finds_the_planted_reward_effect_and_not_a_null_one(generated):
    data, values = generated
    human = CONDITIONS[:-1]
    tests = kruskal_tests(values, ["reward", "time_per_episode_s"]).set_index("measure")
    assert tests.loc["reward", "df"] == 5 and tests.loc["reward", "n"] == 36  # the paper's H(5): AI left out
    assert tests.loc["reward", "p"] < 1e-4
    assert tests.loc["time_per_episode_s", "p"] > 0.05
    groups = [values.query("condition == @c").reward for c in human]
    assert tests.loc["reward", "H"] == pytest.approx(stats.kruskal(*groups).statistic)


def test_spearman_finds_the_planted_workload_reward_relation(generated):
    data, values = generated
    tests = spearman_tests(values).set_index("x")
    assert tests.loc["workload", "rho"] == pytest.approx(-1.0) and tests.loc["workload", "n"] == 36
    assert abs(tests.loc["HR", "rho"]) < 0.5 and tests.loc["HR", "p"] > 0.01
    assert np.isnan(tests.loc["HRV", "rho"]) and tests.loc["HRV", "n"] == 0  # not measured


def test_table2_is_relative_to_each_participants_bl1_and_table3_averages_participants(generated):
    data, values = generated
    relative = table2(values, CONDITIONS)
    assert "BL1" not in relative.index and "AI" not in relative.index
    for condition, effect in MENTAL_EFFECT.items():
        if condition != "BL1":
            assert relative.loc[condition, ("mental", "mean")] == pytest.approx(effect)
            assert relative.loc[condition, ("mental", "sd")] == pytest.approx(0.0)  # the offsets cancel
    assert relative.loc["HoAI", ("effort", "mean")] == 0.0
    physio = table3(values, CONDITIONS)
    assert list(physio.columns.get_level_values(0).unique()) == ["HR"]  # HRV and RR not measured
    hr = data.trials.query("condition == 'HoAI'").HR
    assert physio.loc["HoAI", ("HR", "mean")] == pytest.approx(hr.mean())
    assert physio.loc["HoAI", ("HR", "sd")] == pytest.approx(hr.std(ddof=1))


def report_of(data, values):
    data = StudyData(data.episodes, data.trials.assign(tlx_by="person"))  # the generated trials say nothing of who answered
    tables = {"table1": table1(values, CONDITIONS), "table2": table2(values, CONDITIONS), "table3": table3(values, CONDITIONS)}
    tests = {"kruskal": kruskal_tests(values, ["reward", "HR"]), "spearman": spearman_tests(values)}
    return markdown_report(data, values, tables, tests, [], 30, "raw")


def test_the_report_says_when_a_test_has_too_few_participants_to_mean_anything(generated):
    data, values = generated
    six = report_of(data, values)
    assert "Too few participants" not in six and "One participant" not in six  # six per condition
    one = values[values.participant == "P01"]
    tests = kruskal_tests(one, ["reward"])
    assert tests.smallest.tolist() == [1] and np.isfinite(tests.H[0])  # scipy gives an H all the same
    report = report_of(StudyData(data.episodes[data.episodes.participant == "P01"], data.trials[data.trials.participant == "P01"]), one)
    assert "> **Too few participants to test.**" in report and "the smallest condition has 1" in report
    assert "> **One participant.** These correlations are P01's conditions" in report


@pytest.fixture(scope="module")
def mini_study(tmp_path_factory):
    """Two scripted participants (real time, 2 episodes a trial) with a synthetic physiology stream, then analysed."""
    root = tmp_path_factory.mktemp("mini")
    with simulator(rate=500) as name:
        for participant, rating in [("S01", 30), ("S02", 60)]:
            cfg = study_config(f"participant={participant}", *REAL_TIME, "episodes=2", "env.max_steps=6",
                               f"physio.streams=[{{name: {name}}}]", "tlx.pairwise=true")
            run_session(cfg, root, LinearCopilot(), ask=answers(rating=rating))
    report = analyze_study(root, None, last_n=2, workload="weighted")
    return root, report


def test_a_real_study_folder_gives_the_tables_and_says_its_pilots_were_simulated(mini_study, monkeypatch):
    root, report = mini_study
    out = root / "analysis"
    assert "**Simulated data.**" in report and "S01, S02" in report
    assert "the smallest condition has 2" in report  # two participants: the tests are printed, and said to mean nothing
    for name in ["table1", "table2", "table3", "kruskal", "spearman", "per_participant"]:
        assert (out / f"{name}.csv").is_file()
    for name in ["table1", "table2", "table3", "correlations"]:
        assert (out / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "report.md").read_text() == report

    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))  # Table I by hand, through Minari's own API
    per_person = []
    for participant in ["S01", "S02"]:
        episodes = list(minari.load_dataset(f"{participant}/A0_5-v0").iterate_episodes())
        per_person.append(np.mean([ep.rewards.sum() for ep in episodes[-2:]]))
    with open(out / "table1.csv") as f:
        row = next(r for r in csv.DictReader(f) if r["condition"] == "A0.5")
    assert float(row["reward_mean"]) == pytest.approx(np.mean(per_person))
    assert float(row["reward_sd"]) == pytest.approx(np.std(per_person, ddof=1))
    assert float(row["workload_mean"]) == pytest.approx(45.0)  # weighted TLX of 30 and 60


def test_table3_is_the_mean_of_the_samples_beside_each_trials_steps(mini_study, monkeypatch):
    root, _ = mini_study
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))
    means = []
    for participant in ["S01", "S02"]:
        episodes = list(minari.load_dataset(f"{participant}/HoAI-v0").iterate_episodes())
        first, last = episodes[0].infos["lsl_time"][0], episodes[-1].infos["lsl_time"][-1]
        [stream] = (root / participant / "HoAI-v0" / "physio").glob("*.csv")
        times, channels = read_csv(stream)
        means.append(channels["HR"][(times >= first) & (times <= last)].mean())
    with open(root / "analysis" / "table3.csv") as f:
        row = next(r for r in csv.DictReader(f) if r["condition"] == "HoAI")
    assert float(row["HR_mean"]) == pytest.approx(np.mean(means))


def test_an_empty_folder_is_a_one_line_error(tmp_path):
    with pytest.raises(BlendbenchError, match="no participants in"):
        analyze_study(tmp_path, None)


def test_physio_channels_name_table_iiis_columns():
    from blendbench.study.analysis import parse_channels

    assert parse_channels("HR=HeartRate,RR=BreathingRate") == {"HR": "HeartRate", "RR": "BreathingRate"}
    with pytest.raises(BlendbenchError, match="COLUMN one of HR, HRV, RR"):
        parse_channels("EDA=GSR")


def test_calibrate_targets_a_study_folders_own_bl1(mini_study, tmp_path):
    from blendbench.cli.calibrate import calibrate

    root, _ = mini_study
    out = calibrate([f"target={root}", "grid=tiny", "episodes=4", f"out={tmp_path / 'mine.yaml'}"])
    text = out.read_text()
    assert "2 participants' BL1 trials in" in text and "name: novice" in text

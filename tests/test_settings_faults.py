"""A condition's settings: a `_target_` is checked before anything is called, every env, pilot and arbitrator
setting is typed and range-checked in one line before any work, and one condition keeps one identity.

The refusals come in the preflight (no Hydra folder, no torch), so each subprocess costs about two seconds.
"""

import pytest

from cli_helpers import run_plain
from test_cli_mistakes import assert_one_line_refusal

from blendbench.arbitrators import PILOT, Arbitrator, Decision, make_arbitrator
from blendbench.cli.preflight import preflight
from blendbench.envs.landers import checked_env
from blendbench.errors import BlendbenchError
from blendbench.evaluation.condition import Condition
from blendbench.evaluation.identity import CopilotProvenance, identify
from blendbench.pilots.factory import checked_pilot
from blendbench.cli.run_settings import check_evaluate
from blendbench.settings import number_in



def refused(tmp_path, *args):
    """The real `blendbench` on `args`, in an empty folder: what it printed, and that it left nothing anywhere."""
    cwd, state = tmp_path / "cwd", tmp_path / "state"
    cwd.mkdir(exist_ok=True)
    out = run_plain(*args, "episodes=2", cwd=cwd, state=state)
    assert not state.exists()  # refused before Hydra made a folder
    return out, sorted(p.name for p in cwd.iterdir())


TARGETS = [  # item 3: each would have written its marker file before being refused as "None is not an Arbitrator"
    (["+arbitrator._target_=numpy.save", "+arbitrator.file=marker.npy", "+arbitrator.arr=[1]"],
     "arbitrator _target_=numpy.save is not an Arbitrator: it must name a subclass of blendbench.arbitrators.Arbitrator"),
    (["+arbitrator._target_=pathlib.Path.touch", "+arbitrator.self=marker.npy"], "arbitrator _target_=pathlib.Path.touch is not an Arbitrator"),
    (["+arbitrator=abeta", "+arbitrator.beta._target_=pathlib.Path.touch", "+arbitrator.beta.self=marker.npy"],  # a nested one
     "arbitrator.beta={'_target_': 'pathlib.Path.touch', 'self': 'marker.npy'} is not allowed: beta must be a number in [0, 1]"),
    (["+arbitrator._target_=no_such_module.Rule"], "arbitrator _target_=no_such_module.Rule cannot be found"),
]


@pytest.mark.parametrize("args,message", TARGETS, ids=[a[0] if len(a) < 3 else a[1] for a, _ in TARGETS])
def test_a_target_that_is_not_an_arbitrator_class_is_refused_before_it_is_called(tmp_path, args, message):
    out, left = refused(tmp_path, *args)
    assert_one_line_refusal(out, message)
    assert left == []  # no marker.npy: nothing named was called


MISTAKES = [  # item 4 and item 10's typing parts, as the probe typed them, through the real command
    ("env.flat=maybe", "env.flat=maybe is not allowed: env.flat must be true or false"),
    ("env.flat=0", "env.flat=0 is not allowed: env.flat must be true or false"),
    ("env.max_steps=10.5", "env.max_steps=10.5 is not allowed: env.max_steps must be a whole number >= 1"),
    ("env.max_steps=inf", "env.max_steps=inf is not allowed"),
    ("env.max_steps=lots", "env.max_steps=lots is not allowed"),
    ("env.throttle=fast", "env.throttle=fast is not allowed: throttle must be a number in (0.5, 1]"),
    ("env.id=gym/Nope-v0", "env.id=gym/Nope-v0 is not allowed: env=lunarlander is blendbench/LunarLander-v0"),
    ("pilot.lag_prob=true", "pilot.lag_prob=true is not allowed: lag_prob must be a number in [0, 1]"),
    ("pilot=sensor pilot.threshold=nan", "pilot.threshold=nan is not allowed: threshold must be >= 0"),
    ("copilot.checkpoint=5", "copilot.checkpoint=5 is not allowed: checkpoint must be a text or null"),  # a traceback; in the job (torch)
]


@pytest.mark.parametrize("args,message", MISTAKES, ids=[a for a, _ in MISTAKES])
def test_a_setting_of_the_wrong_type_or_range_is_one_line_through_the_command(tmp_path, args, message):
    out, left = refused(tmp_path, *args.split(), "+arbitrator=bl")
    assert_one_line_refusal(out, message)
    assert left == []


PREFLIGHT_MISTAKES = [  # the same check, in the preflight the command runs (in this process: no subprocess each)
    ("env.throttle=0.5", "env.throttle=0.5 is not allowed: throttle must be in (0.5, 1]"),
    ("env.throttle=true", "env.throttle=true is not allowed"),
    ("env.max_steps=0", "env.max_steps=0 is not allowed"),
    ("env.max_steps=true", "env.max_steps=true is not allowed"),
    ("env.scoring=gym", "env.scoring='gym' is not allowed: allowed are blendbench, yoneda"),
    ("+env.foo=1", "env.foo is not a setting of env=lunarlander: its settings are flat, throttle, max_steps, scoring"),
    ("env=lunarlander_continuous +env.throttle=0.9", "env.throttle is not a setting of env=lunarlander_continuous"),  # it would change nothing
    ("env=lunarreacher env.id=blendbench/LunarLander-v0", "env.id=blendbench/LunarLander-v0 is not allowed"),
    ("env=lunarreacher env.pilot_settings=3", "env.pilot_settings=3 is not allowed"),
    ("pilot.lag_prob=nan", "pilot.lag_prob=nan is not allowed: lag_prob must be in [0, 1]"),
    ("pilot.lag_prob='0.5'", "pilot.lag_prob=0.5 is not allowed: lag_prob must be a number in [0, 1]"),  # a quoted text
    ("pilot=noisy pilot.noise_prob=1.5", "pilot.noise_prob=1.5 is not allowed"),
    ("pilot=noisy pilot.noise=gauss", "pilot.noise='gauss' is not allowed: allowed are reddy, uniform"),
    ("pilot=surrogate pilot.restore_prob=true", "pilot.restore_prob=true is not allowed"),
    ("pilot=surrogate pilot.corruption=1", "pilot.corruption=1 is not allowed"),
    ("pilot=novice pilot.reaction_delay=2.0", "pilot.reaction_delay=2.0 is not allowed"),
    ("pilot=novice pilot.reaction_delay=101", "pilot.reaction_delay=101 is not allowed: reaction_delay must be a whole number in 0..100"),
    ("pilot=novice pilot.main_threshold=-inf", "pilot.main_threshold=-inf is not allowed: main_threshold must be finite"),
    ("pilot=optimal pilot.steer_deadband=-1", "pilot.steer_deadband=-1.0 is not allowed"),
    ("pilot=sensor pilot.threshold=false", "pilot.threshold=false is not allowed"),
    ("pilot=trained pilot.checkpoint=7", "pilot.checkpoint=7 is not allowed: checkpoint must be a text or null"),
    ("pilot=keyboard pilot.fps=0", "pilot.fps=0.0 is not allowed: fps must be > 0"),
    ("pilot.base=3", "pilot.base=3 is not allowed: a pilot is a name or a config"),
    ("pilot.base={name:noisy,noise_prob:true,base:optimal}", "pilot.base.noise_prob=true is not allowed"),  # the pilot it corrupts, too
    ("pilot.base=laggy", "pilot 'laggy' does not take these parameters: missing a required argument: 'base'"),  # it needs a base of its own
    ("+arbitrator=hoai +arbitrator.deadband=0.5", "arbitrator.deadband=0.5 is not allowed: deadband must be in [0, 0.5)"),
    ("+arbitrator=ida arbitrator.margin=nan", "arbitrator.margin=nan is not allowed"),
    ("+arbitrator=adaptive arbitrator.rate=true", "arbitrator.rate=true is not allowed: rate must be a number >= 0"),
    ("+arbitrator=adaptive arbitrator.window=2.5", "arbitrator.window=2.5 is not allowed"),
    ("+arbitrator=adaptive arbitrator.progress_scale=0", "arbitrator.progress_scale=0.0 is not allowed: progress_scale must be > 0"),
    ("+arbitrator=adaptive arbitrator.workload_gain=inf", "arbitrator.workload_gain=inf is not allowed"),
    ("+arbitrator=adaptive arbitrator.workload_range=[1,true]", "arbitrator.workload_range=[1, True] is not allowed"),
    ("+arbitrator=adaptive arbitrator.workload=5", "arbitrator.workload=5 is not allowed"),
    ("+arbitrator=adaptive arbitrator.beta_max=true", "arbitrator.beta_max=true is not allowed"),
    ("+arbitrator=blend env=lunarlander_continuous beta=nan", "arbitrator.beta=nan is not allowed"),
    ("+arbitrator=qblend alpha=inf", "arbitrator.alpha=inf is not allowed"),
]


@pytest.mark.parametrize("args,message", PREFLIGHT_MISTAKES, ids=[a for a, _ in PREFLIGHT_MISTAKES])
def test_every_env_pilot_and_arbitrator_setting_is_typed_and_range_checked_in_the_preflight(args, message):
    with pytest.raises(BlendbenchError) as err:
        preflight("config", [*args.split(), "episodes=2"], check_evaluate)
    assert message in str(err.value) and "\n" not in str(err.value)


def test_a_valid_value_is_flown_as_the_setting_s_type():
    env = checked_env({"name": "lunarlander", "flat": False, "throttle": 1, "max_steps": 1000, "scoring": "blendbench"})
    assert type(env["throttle"]) is float and env["throttle"] == 1.0
    pilot = checked_pilot({"name": "laggy", "lag_prob": 1, "base": {"name": "noisy", "noise_prob": 0, "base": "optimal"}})
    assert pilot == {"name": "laggy", "lag_prob": 1.0, "base": {"name": "noisy", "noise_prob": 0.0, "base": "optimal"}}
    assert type(pilot["lag_prob"]) is float and type(pilot["base"]["noise_prob"]) is float


def test_a_base_pilot_given_by_name_or_as_a_config_of_its_name_is_one_condition():
    spellings = [{"name": "laggy", "base": base} for base in ("optimal", {"name": "optimal"})]
    ids = {identify(Condition({"name": "lunarlander"}, p, {"name": "bl"}), CopilotProvenance("paper", 0, "abc")).condition_id
           for p in spellings}
    assert len(ids) == 1


class Gentle(Arbitrator):
    """A third-party rule declaring its parameter's range, as docs/adding-an-arbitrator.md shows."""

    settings = {"margin": number_in(0.0)}
    built = 0

    def __init__(self, margin=1.0):
        super().__init__()
        Gentle.built += 1
        self.margin = margin

    def decide(self, pilot_action, copilot_action, q_values=None):
        return Decision(int(pilot_action), PILOT)


def test_a_third_party_arbitrator_s_declared_settings_are_checked_before_it_is_built():
    for bad, says in ((-1, "arbitrator.margin=-1.0 is not allowed: margin must be >= 0"), (True, "arbitrator.margin=true is not allowed")):
        with pytest.raises(BlendbenchError, match=says):
            make_arbitrator({"_target_": f"{__name__}.Gentle", "margin": bad})
    assert Gentle.built == 0
    assert make_arbitrator({"_target_": f"{__name__}.Gentle", "margin": 2}).margin == 2.0 and Gentle.built == 1  # given as 2: flown as 2.0

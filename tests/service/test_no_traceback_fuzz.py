"""No traceback reaches a user: Hypothesis over the CLI's options and the API's bodies.

The CLI is run in process (``service.cli.main``) on argument lists drawn from each command's
own options (argparse's table, so a new option is fuzzed without editing this file), with
values drawn from numbers (negative, zero, huge, NaN), words, and JSON objects near the
schema's (right keys with wrong values, misspelled keys, the older shapes). Every run must
end with an exit status and, when it fails, one message that names what to change: never a
traceback, never the catch-all "internal error" (which would be a bug), never a numpy repr.
Simulations are kept short (``--duration`` is drawn small and the grid options to a few
cells), and the remote commands point at a closed port.

The API's bodies are drawn the same way and posted to the three job routes (the runner is
not started, so an accepted job only queues): the answer is 202 or a documented refusal
whose message names the field.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from service.cli import build_parser, main
from service.cli.spellings import RENAMED

CLOSED_URL = "http://127.0.0.1:9"  # discard port: nothing listens
COMMANDS = ("simulate", "optimise", "submit", "recommend")
# options whose values would make a case slow, not wrong: drawn from short choices
SHORT = {
    "--duration": st.sampled_from(["0.2", "0.5", "-1", "0", "nan", "1e12", "abc"]),
    "--sample-hz": st.sampled_from(["0", "5", "-3", "1e9"]),
    "--workers": st.just("1"),
    "--plot": st.just("/nonexistent-dir/map.svg"),
    "--url": st.just(CLOSED_URL),
    "--file": st.just("/nonexistent/record.csv"),
    "--archive": st.just("/nonexistent-dir/archive"),
    "--poll": st.just("0.01"),
    "--formation": st.one_of(
        st.sampled_from(["soft", "wang2023_base", "hard", "granite", '{"name": 1}']),
        st.deferred(lambda: JSONS),
        st.deferred(lambda: JUNK_JSON),
    ),
    "--string": st.one_of(
        st.sampled_from(["wang2023", "wang2023_case_study", "nope"]),
        st.deferred(lambda: JSONS),
        st.deferred(lambda: JUNK_JSON),
    ),
    "--wob-schedule": st.one_of(
        st.sampled_from(["0:90,10:80", "5:1:2", "x", "0:1e30", "150:90"]),
        st.just('{"times_s": [0, 1], "values": [9e4, 8e4]}'),
        st.deferred(lambda: JUNK_JSON),
    ),
}
GRIDS = st.sampled_from(["9:10:1", "9", "10:9:-1", "1:2:0", "a:b:c", "3:1:1", "5,6", "-1:1:1",
                         "nan:1:1", "1e9:1e9:1"])  # fmt: skip
NUMBERS = st.one_of(
    st.sampled_from(["0", "-1", "1e30", "nan", "inf", "4.2", "93", "9400", "97347", "x"]),
    st.floats(allow_nan=False, allow_infinity=False, width=32).map(repr),
)
LUMPED = {"kind": "lumped", "drive_inertia_kg_m2": 1.0, "bit_inertia_kg_m2": 0.1,
          "stiffness_nm_per_rad": [10.0], "damping_nms_per_rad": [0.1]}  # fmt: skip
FORMATION = {"name": "fz", "mu_c": 0.5, "mu_s": 0.6}
DRIVE = {"kind": "constant_torque", "torque_nm": 5.0}
SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(-10, 10**7), st.text(max_size=8),
    st.sampled_from([-1.0, 0.0, 1e30, 0.5, 1e-100, 5e-324]),  # valid but underflowing, too
)  # fmt: skip


def near(obj: dict[str, object]) -> st.SearchStrategy[dict[str, object]]:
    """``obj`` with one key's value replaced, a key removed, or a misspelled key added."""
    keys = sorted(obj)
    return st.one_of(
        st.just(obj),
        st.tuples(st.sampled_from(keys), SCALARS).map(lambda kv: {**obj, kv[0]: kv[1]}),
        st.sampled_from(keys).map(lambda k: {x: v for x, v in obj.items() if x != k}),
        st.tuples(st.sampled_from(keys), st.text("abcdefghij_", min_size=1, max_size=6)).map(
            lambda kv: {**obj, kv[0] + kv[1]: 1}
        ),
    )


MODEL = st.fixed_dictionaries(
    {
        "string": near(LUMPED),
        "formation": near(FORMATION),
        "drive": near(DRIVE),
        "wob_n": st.sampled_from([500.0, -1.0, "500"]),
    }  # fmt: skip
)
SECTION = {"label": "dp", "length_m": 3000.0, "outer_diameter_m": 0.127,
           "inner_diameter_m": 0.1086, "n_elements": 3}  # fmt: skip
GEOMETRY = st.builds(
    lambda section: {"kind": "geometry", "drive_inertia_kg_m2": 930.0, "bit_inertia_kg_m2": 0.5,
                     "bit": {"radius_m": 0.108, "damping_nms_per_rad": 50.0},
                     "drive_damping_nms_per_rad": 425.0, "sections": [section]},
    near(SECTION),
)  # fmt: skip
JSONS = st.one_of(
    near(LUMPED), near(FORMATION), near(DRIVE), MODEL, GEOMETRY,
    st.just({"lumped": {"drive_inertia_kg_m2": 1}}), st.just([1, 2]),
    st.just({"kind": "stribeck", "gama_s_per_rad": 1.0}),
).map(json.dumps)  # fmt: skip
JUNK_JSON = st.sampled_from(["{", "null", "3", '"wang2023"', "{}"])


def options_of(command: str) -> list[argparse.Action]:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return [a for a in sub.choices[command]._actions if a.option_strings and a.dest != "help"]


def value_for(action: argparse.Action) -> st.SearchStrategy[list[str]]:
    flag = action.option_strings[0]
    if action.nargs == 0:
        return st.just([flag])
    if flag in SHORT:
        return SHORT[flag].map(lambda v: [flag, v])
    if action.choices:
        return st.sampled_from([*map(str, action.choices), "nope"]).map(lambda v: [flag, v])
    if "json" in flag or flag in ("--model", "--friction-curve"):
        return st.one_of(JSONS, JUNK_JSON).map(lambda v: [flag, v])
    return st.one_of(NUMBERS, JSONS).map(lambda v: [flag, v])


@st.composite
def command_lines(draw: st.DrawFn) -> list[str]:
    command = draw(st.sampled_from(COMMANDS))
    actions = options_of(command)
    chosen = draw(st.lists(st.sampled_from(actions), max_size=4, unique_by=lambda a: a.dest))
    argv = [command]
    if command == "submit":
        argv.append(draw(st.sampled_from(["simulate", "optimise", "calibrate"])))
    old = {new: o for o, new in RENAMED.get(command, {}).items()}
    for action in chosen:
        grid = command == "optimise" and action.dest in ("torque", "torque_nm", "speed",
                                                           "speed_rpm", "wob", "wob_n")  # fmt: skip
        words = [action.option_strings[0], draw(GRIDS)] if grid else draw(value_for(action))
        if words[0] in old and draw(st.booleans()):  # the old spelling, still accepted
            words = [old[words[0]], *words[1:]]
        argv += words
    defaults = {"simulate": ["--duration", "0.3"], "optimise": ["--duration", "0.3",
                "--workers", "1", "--formation", "soft", "--torque-knm", "9:10:1", "--wob-kn", "93"],
                "submit": ["--url", CLOSED_URL], "recommend": ["--url", CLOSED_URL,
                "--formation", "soft"]}  # fmt: skip
    given_flags = {RENAMED.get(command, {}).get(a, a) for a in argv if a.startswith("--")}
    extra = defaults[command]
    for i in range(0, len(extra), 2):
        if extra[i] not in given_flags and not (
            extra[i] == "--formation" and "--model" in given_flags
        ):
            argv += extra[i : i + 2]
    return argv


def run(argv: list[str]) -> tuple[int, str, str]:
    """``stickslip ARGV`` in process: exit status, stdout, stderr."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse's own refusal: a usage line and one error line
            code = exc.code if isinstance(exc.code, int) else 2
    return code, out.getvalue(), err.getvalue()


@pytest.mark.slow
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(argv=command_lines())
def test_every_command_line_ends_in_a_status_and_a_message_not_a_traceback(argv) -> None:
    code, out, err = run(argv)
    text = out + err
    assert "Traceback" not in text, argv
    assert "internal error" not in err, (argv, err)
    assert "np.float64" not in text, (argv, text)
    if code != 0:
        assert err.strip(), argv
        last = err.strip().splitlines()[-1]
        assert ": " in last, (argv, last)  # "stickslip X: error: field: what is wrong"


def test_the_issue_crashes_are_one_line_messages() -> None:
    cases = [
        ["simulate", "--duration", "0.3", "--string",
         json.dumps({**LUMPED, "grade": "S135"})],
        ["submit", "simulate", "--url", CLOSED_URL],
        ["recommend", "--formation", "soft", "--url", CLOSED_URL],
    ]  # fmt: skip
    expect = ["string.lumped.grade: unknown field", f"cannot reach the service at {CLOSED_URL}",
              f"cannot reach the service at {CLOSED_URL}"]  # fmt: skip
    for argv, needle in zip(cases, expect, strict=True):
        code, _, err = run(argv)
        assert code != 0 and needle in err and len(err.strip().splitlines()) == 1, err


ROUTES = {
    "/v1/simulations": st.fixed_dictionaries(
        {},
        optional={
            "string": st.one_of(near(LUMPED), st.just("wang2023")),
            "formation": near(FORMATION),
            "drive": near(DRIVE),
            "model": MODEL,
            "duration_s": SCALARS,
            "torque_nm": SCALARS,
            "wob_n": SCALARS,
            "windw": SCALARS,
        },  # fmt: skip
    ),
    "/v1/optimisations": st.fixed_dictionaries(
        {},
        optional={
            "model": MODEL,
            "formation": near(FORMATION),
            "torque_nm": st.just([1e3]),
            "wob_n": st.one_of(st.just([1e4]), SCALARS),
            "safety_margin": SCALARS,
            "duration_s": SCALARS,
        },  # fmt: skip
    ),
    "/v1/calibrations": st.fixed_dictionaries(
        {
            "name": st.just("fz"),
            "model": MODEL,
            "fit": st.just(["mu_s"]),
            "measurement": st.just({"format": "csv", "data_base64": "dD0x", "map": []}),
        },
        optional={"window": SCALARS, "popsize": SCALARS},
    ),  # fmt: skip
}
REFUSALS = {400, 413, 415, 422}


@pytest.mark.slow
@settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(data=st.data())
def test_every_body_is_accepted_or_refused_naming_the_field(service, data) -> None:
    route = data.draw(st.sampled_from(sorted(ROUTES)))
    body = data.draw(ROUTES[route])
    r = service.client.post(route, json=body)
    assert r.status_code == 202 or r.status_code in REFUSALS, (route, body, r.text)
    if r.status_code == 422:
        message = r.json()["message"]
        assert ": " in message and "np.float64" not in message, message


# A section's bounds each hold, yet pi (D^4 - d^4) / 32 of a hair-thin tube underflows to 0:
# the string's element had no stiffness and its construction divided by zero (the
# ZeroDivisionError a negative-mode schemathesis run once drew, reproduced here by hand).
THIN = {"kind": "geometry", "drive_inertia_kg_m2": 930.0, "bit_inertia_kg_m2": 0.5,
        "bit": {"radius_m": 0.108, "damping_nms_per_rad": 50.0}, "drive_damping_nms_per_rad": 425.0,
        "sections": [{"label": "dp", "length_m": 3000.0, "outer_diameter_m": 1e-100,
                      "inner_diameter_m": 0.0, "n_elements": 3}]}  # fmt: skip


def test_a_section_too_thin_to_have_a_stiffness_is_refused_by_name(service) -> None:
    code, _, err = run(["simulate", "--duration", "0.3", "--string", json.dumps(THIN)])
    assert code == 2 and "dp.outer_diameter_m = 1e-100 is invalid" in err, err
    r = service.client.post("/v1/simulations", json={"string": THIN, "duration_s": 1})
    assert r.status_code == 422, r.text
    assert "outer_diameter_m" in r.text and "torsional stiffness" in r.text

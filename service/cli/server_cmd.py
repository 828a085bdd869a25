"""Service commands: ``serve``, ``migrate``, ``submit``, ``recommend``."""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path
from typing import Any

import duckdb

from simcore.studies.selection import STRATEGIES
from simcore.units import kn_to_n, knm_to_nm, rpm_to_rad_s

from .spellings import UNITS_HELP


def _settings(args: argparse.Namespace, **extra: Any) -> Any:
    from ..config import Settings

    overrides = {k: v for k, v in extra.items() if v is not None}
    if getattr(args, "data_dir", None) is not None:
        overrides["data_dir"] = Path(args.data_dir)
    return Settings(**overrides)


def open_failure(exc: BaseException) -> str:
    """Why the database could not be opened, in one line."""
    from ..storage_health import storage_cause

    text = str(exc)
    cause = storage_cause(exc)
    if cause is not None:
        return f"{cause}; the data folder must be writable"
    if "conflicting lock" in text.lower():
        holder = re.search(r"PID (\d+)", text)
        who = f" (PID {holder.group(1)})" if holder else ""
        return f"another process{who} has it open; stop it or use another --data-dir"
    return text.splitlines()[0] if text else type(exc).__name__


def cmd_migrate(args: argparse.Namespace) -> int:
    from ..db import Database
    from ..db.migrate import current_version, migrate

    settings = _settings(args)
    try:
        settings.data_dir.mkdir(parents=True, exist_ok=True)
        db = Database(settings.db_path)
    except (OSError, duckdb.Error) as exc:
        print(f"stickslip migrate: cannot open {settings.db_path}: {open_failure(exc)}",
              file=sys.stderr)  # fmt: skip
        return 1
    try:
        applied = migrate(db, settings.migrations_dir)
        version = current_version(db)
    finally:
        db.close()
    for m in applied:
        print(f"applied {m.version:04d}_{m.name}")
    print(f"{settings.db_path}: schema version {version}")
    return 0


def cmd_serve(args: argparse.Namespace) -> int:
    import uvicorn

    from ..api.app import SchemaOutOfDate, create_app

    settings = _settings(args, host=args.host, port=args.port)
    try:
        app = create_app(settings)
    except SchemaOutOfDate as exc:
        print(f"stickslip serve: {exc}", file=sys.stderr)
        return 1
    except (OSError, duckdb.Error) as exc:  # one line, not a traceback: what and why
        print(f"stickslip serve: cannot open {settings.db_path}: {open_failure(exc)}",
              file=sys.stderr)  # fmt: skip
        return 1
    uvicorn.run(app, host=settings.host, port=settings.port, log_level=args.log_level)
    return 0


class Unreachable(Exception):
    """The service did not answer: the one line says where it was looked for and why."""


class Remote:
    """An HTTP client of the service whose transport errors are one line naming the URL."""

    def __init__(self, args: argparse.Namespace) -> None:
        import httpx

        headers = {"Authorization": f"Bearer {args.token}"} if args.token else {}
        self.url = args.url
        self._httpx = httpx
        self._client = httpx.Client(base_url=args.url, headers=headers, timeout=30.0)

    def __enter__(self) -> Remote:
        return self

    def __exit__(self, *exc: object) -> None:
        self._client.close()

    def request(self, method: str, path: str, **kwargs: Any) -> Any:
        try:
            return self._client.request(method, path, **kwargs)
        except self._httpx.ConnectError as exc:
            reason = str(exc).split("] ")[-1] or "connection refused"
            raise Unreachable(
                f"cannot reach the service at {self.url} ({reason}); start it with "
                "`stickslip serve` or give its address with --url"
            ) from None
        except self._httpx.TimeoutException:
            raise Unreachable(f"the service at {self.url} did not answer in 30 s") from None
        except (self._httpx.HTTPError, ValueError) as exc:  # a malformed --url among them
            raise Unreachable(f"cannot talk to {self.url}: {exc}; check --url") from None

    def post(self, path: str, **kwargs: Any) -> Any:
        return self.request("POST", path, **kwargs)

    def get(self, path: str, **kwargs: Any) -> Any:
        return self.request("GET", path, **kwargs)


def _client(args: argparse.Namespace) -> Remote:
    return Remote(args)


def remote_command(run: Any) -> Any:
    """``run`` with an unreachable service said in one line (exit 1), not a traceback."""

    def wrapped(args: argparse.Namespace) -> int:
        try:
            return int(run(args))
        except Unreachable as exc:
            print(f"stickslip {args.command}: {exc}", file=sys.stderr)
            return 1

    return wrapped


def _print(data: Any) -> None:
    print(json.dumps(data, indent=2))


def _number(text: Any, grid: bool) -> Any:
    if grid and ":" in str(text):  # START:STOP:STEP, as `stickslip optimise` takes a grid
        from .optimise_cmd import parse_range

        return list(parse_range("grid", str(text), float, "the option's unit"))
    try:
        values = [float(x) for x in str(text).split(",")]
    except ValueError:
        from . import CliError

        raise CliError(f"not a number or comma-separated numbers: {text!r}") from None
    return values if grid else values[0]


def _simulation_body(args: argparse.Namespace, grid: bool = False) -> dict[str, Any]:
    body: dict[str, Any] = {}
    for key in ("torque_nm", "speed_rad_s", "wob_n"):
        if getattr(args, key) is not None:
            body[key] = _number(getattr(args, key), grid)
    # drillers' units, converted here through simcore.units: the API is SI
    for option, key, to_si in (
        ("torque_knm", "torque_nm", knm_to_nm),
        ("wob_kn", "wob_n", kn_to_n),
    ):
        if getattr(args, option) is not None:
            if key in body:
                from . import CliError

                raise CliError(f"--{option.replace('_', '-')}: give the {key} once")
            v = _number(getattr(args, option), grid)
            body[key] = [to_si(x) for x in v] if grid else to_si(v)
    if args.speed_rpm is not None:
        body["speed_rpm"] = _number(args.speed_rpm, grid)
    for key in ("duration_s", "sample_hz"):
        if getattr(args, key) is not None:
            body[key] = getattr(args, key)
    if args.string:
        body["string"] = _object_or_name("--string", args.string)
    if args.formation:
        body["formation"] = _object_or_name("--formation", args.formation)
    if grid:
        for option in ("drive_json", "wob_schedule"):
            if getattr(args, option, None) is not None:
                from . import CliError

                raise CliError(f"--{option.replace('_', '-')}: simulate only")
        return body
    if args.drive_json is not None:  # the drive object of POST /v1/simulations, as it is
        body["drive"] = _object_or_name("--drive-json", args.drive_json)
    if args.wob_schedule is not None:  # read as `simulate` reads it, sent in SI
        from .drive_args import wob_schedule_of

        sch = wob_schedule_of(args.wob_schedule, args.wob_unit, args.wob_kn)
        body["wob_schedule"] = {"times_s": list(sch.times_s), "values": list(sch.values)}
    elif args.wob_unit is not None:
        from simcore.errors import ParameterError

        raise ParameterError("wob_unit", args.wob_unit, "given with --wob-schedule")
    return body


def _object_or_name(option: str, text: str) -> Any:
    """A ``NAME|JSON`` option: the API's object when it is one, else the name."""
    if not text.lstrip().startswith("{"):
        return text
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        from . import CliError

        raise CliError(f"{option}: not valid JSON ({exc.msg} at character {exc.pos})") from None


def _optimisation_body(args: argparse.Namespace) -> dict[str, Any]:
    body = _simulation_body(args, grid=True)
    rpm = body.pop("speed_rpm", None)
    if rpm is not None:  # the optimisation API takes rad/s only
        body["speed_rad_s"] = [rpm_to_rad_s(x) for x in rpm]
    if args.strategy:
        body["strategy"] = args.strategy
    if args.target_rop is not None:
        body["target_rop_m_per_h"] = args.target_rop
    if args.model:  # a calibrated model: its stored name, or the model object itself
        body["model"] = _object_or_name("--model", args.model)
    return body


def _calibration_body(args: argparse.Namespace) -> dict[str, Any]:
    """``submit calibrate``: the measurement's bytes and map, the template model, the fit."""
    import base64

    from . import CliError

    missing = [o for o in ("name", "file", "fit", "model") if not getattr(args, o)]
    if missing:
        raise CliError(f"submit calibrate needs --{missing[0]}")
    path = Path(args.file)
    suffix = path.suffix.lower().lstrip(".")
    if suffix not in ("csv", "parquet", "mat", "mcap"):
        raise CliError(f"--file {args.file}: a .csv, .parquet, .mat or .mcap file")
    model = _object_or_name("--model", args.model)
    body: dict[str, Any] = {
        "name": args.name,
        "measurement": {
            "format": suffix,
            "data_base64": base64.b64encode(path.read_bytes()).decode(),
            "map": list(args.map),
        },  # fmt: skip
        "model": model,
        "fit": [n.strip() for n in args.fit.split(",") if n.strip()],
    }
    if args.window:
        body["window"] = args.window
    if args.sample_hz is not None:
        body["measurement"]["sample_hz"] = args.sample_hz
    return body


# the request body of each kind ``submit`` sends, by the kind's verb; its path is the
# table of kinds' (service.jobs.coordinate.kinds)
SUBMIT_BODIES = {"simulate": _simulation_body, "optimise": _optimisation_body,
                 "calibrate": _calibration_body}  # fmt: skip


def submit_path(verb: str) -> str:
    """The API collection a kind is submitted to, from the table of kinds (imported here,
    not at the CLI's start: it brings every job's task body with it)."""
    from ..jobs.coordinate.kinds import KINDS

    return next(k.path for k in KINDS.values() if k.verb == verb)


def _body(args: argparse.Namespace) -> dict[str, Any]:
    return SUBMIT_BODIES[args.kind](args)


def error_text(r: Any) -> str:
    """The service's refusal in one line: a 422's message (field: what is wrong), else its
    detail, else the status."""
    try:
        data = r.json()
    except ValueError:
        return f"{r.status_code} {r.text[:200]}"
    if isinstance(data, dict):
        if isinstance(data.get("message"), str):
            return str(data["message"])
        if isinstance(data.get("detail"), str):
            return str(data["detail"])
    return f"{r.status_code} {json.dumps(data)[:200]}"


def cmd_submit(args: argparse.Namespace) -> int:
    body = _body(args)
    headers = {"Idempotency-Key": args.idempotency_key} if args.idempotency_key else {}
    with _client(args) as client:
        r = client.post(submit_path(args.kind), json=body, headers=headers)
        if r.status_code != 202:
            print(f"stickslip submit: {r.status_code}: {error_text(r)}", file=sys.stderr)
            return 2 if r.status_code in (400, 413, 415, 422) else 1
        job = r.json()
        if args.wait:
            while job["status"] not in ("succeeded", "failed", "cancelled"):
                time.sleep(args.poll)
                r = client.get(f"/v1/jobs/{job['id']}")
                if r.status_code != 200:
                    print(f"stickslip submit: {r.status_code}: {error_text(r)}", file=sys.stderr)
                    return 1
                job = r.json()
    if args.json:
        _print(job)
    else:
        from .remote_text import job_text

        print(job_text(job, args.url))
    return 0 if job["status"] in ("succeeded", "queued", "running") else 1


def cmd_recommend(args: argparse.Namespace) -> int:
    with _client(args) as client:
        r = client.get(
            f"/v1/formations/{args.formation}/recommendation", params={"strategy": args.strategy}
        )
    if r.status_code != 200:
        print(f"stickslip recommend: {error_text(r)}", file=sys.stderr)
        return 1
    if args.json:
        _print(r.json())
    else:
        from .remote_text import recommendation_text

        print(recommendation_text(r.json()))
    return 0


def _remote(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--url", default="http://127.0.0.1:8000", help="the service (default %(default)s)"
    )
    p.add_argument("--token", default=None, help="bearer token (STICKSLIP_API_TOKEN of the server)")


def register(subparsers: Any) -> None:
    p = subparsers.add_parser("serve", help="run the HTTP service")
    p.add_argument("--host", default=None, help="bind address (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=None, help="port (default 8000)")
    p.add_argument("--data-dir", default=None, help="DuckDB file and archives (default ./data)")
    p.add_argument(
        "--log-level", default="info", choices=("critical", "error", "warning", "info", "debug")
    )
    p.set_defaults(func=cmd_serve)

    p = subparsers.add_parser("migrate", help="apply the database migrations")
    p.add_argument("--data-dir", default=None, help="DuckDB file and archives (default ./data)")
    p.set_defaults(func=cmd_migrate)

    p = subparsers.add_parser(
        "submit",
        help="submit a simulation, optimisation or calibration to a running service",
        epilog=UNITS_HELP,
    )
    p.add_argument("kind", choices=tuple(SUBMIT_BODIES))
    p.add_argument("--string", metavar="NAME|JSON", help="the string: a preset or the API's object")
    p.add_argument(
        "--formation", metavar="NAME|JSON", help="the formation: a preset or the API's object"
    )
    p.add_argument(
        "--torque-nm",
        dest="torque_nm",
        help="torque [N m] (optimise: a grid, A,B,C or START:STOP:STEP)",
    )
    p.add_argument(
        "--torque-knm", help="torque [kN m] (optimise: a grid, A,B,C or START:STOP:STEP)"
    )
    p.add_argument(
        "--speed-rad-s",
        dest="speed_rad_s",
        help="set speed [rad/s] (optimise: a grid, A,B,C or START:STOP:STEP)",
    )
    p.add_argument(
        "--speed-rpm",
        dest="speed_rpm",
        help="set speed [r/min] (optimise: a grid, A,B,C or START:STOP:STEP)",
    )
    p.add_argument(
        "--wob-n",
        dest="wob_n",
        help="weight on bit [N] (optimise: a grid, A,B,C or START:STOP:STEP)",
    )
    p.add_argument(
        "--wob-kn", help="weight on bit [kN] (optimise: a grid, A,B,C or START:STOP:STEP)"
    )
    p.add_argument("--duration", dest="duration_s", type=float, help="simulated time [s]")
    p.add_argument("--sample-hz", dest="sample_hz", type=float, help="archive sample rate [Hz]")
    p.add_argument("--drive-json", help='simulate: the drive, {"kind": "motor_line", ...} (SI)')
    p.add_argument(
        "--wob-schedule",
        metavar="T:V,...|JSON",
        help="simulate: steps and ramps of the WOB, points time[s]:value in --wob-unit, or the"
        ' API\'s {"times_s": [...], "values": [N]}',
    )
    p.add_argument(
        "--wob-unit",
        metavar="UNIT",
        help="unit of the WOB schedule's points (default kN after --wob-kn, else N)",
    )
    p.add_argument("--strategy", choices=sorted(STRATEGIES), help="optimise: selection rule")
    p.add_argument("--target-rop", type=float, help="optimise: ROP target [m/h]")
    p.add_argument(
        "--model",
        help="optimise: a calibrated model's name (a calibration job's name) or its JSON;"
        " calibrate: the template model's JSON {string, formation, drive, wob_n}",
    )
    p.add_argument("--name", help="calibrate: the calibrated model's name")
    p.add_argument("--file", help="calibrate: the measurement (.csv, .parquet, .mat, .mcap)")
    p.add_argument("--map", action="append", default=[], metavar="SIGNAL=COLUMN:UNIT",
                   help="calibrate: the measurement's column map, as `stickslip measure`")  # fmt: skip
    p.add_argument("--window", metavar="A:B", help="calibrate: fit on A <= t <= B [s]")
    p.add_argument("--fit", metavar="NAMES", help="calibrate: comma-separated parameters to fit")
    p.add_argument("--json", action="store_true", help="print the job as JSON (SI)")
    p.add_argument("--idempotency-key", help="resubmitting with the same key returns the first job")
    p.add_argument("--wait", action="store_true", help="poll until the job finishes; print it")
    p.add_argument("--poll", type=float, default=0.5, help="poll interval [s]")
    _remote(p)
    p.set_defaults(func=remote_command(cmd_submit))

    p = subparsers.add_parser(
        "recommend", help="ask a running service for a formation's best parameters"
    )
    p.add_argument("--formation", required=True)
    p.add_argument("--strategy", choices=sorted(STRATEGIES), default="min_change")
    p.add_argument("--json", action="store_true", help="print the recommendation as JSON (SI)")
    _remote(p)
    p.set_defaults(func=remote_command(cmd_recommend))

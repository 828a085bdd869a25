"""Live streams: /v1/streams (open, samples, events by SSE or WebSocket, close).

A stream is held by this API process (service/streams): its routes are ``async`` and run in
the event loop, one batch at a time, so a stream's samples and events keep their order.
"""

from __future__ import annotations

import asyncio
import json
import time
from collections.abc import AsyncIterator
from typing import Any

import anyio
from fastapi import APIRouter, HTTPException, Request, WebSocket, WebSocketDisconnect, status
from fastapi.responses import StreamingResponse

from simcore import ParameterError
from simcore.estimate import EstimateOptions
from simcore.estimate.online import check_streamable
from simcore.results.measured import MAP_SIGNALS
from simcore.spec.model_plain import model_from_dict
from simcore.units import RAD_S_PER_RPM, unit_named

from ...db.models import stored_model
from ...recommend import AmbiguousString, NoneQualifies, recommend
from ...schemas.errors import MUTATING, NOT_FOUND
from ...streams.body import BatchTooLarge, parse_batch
from ...streams.registry import StreamRegistry, TooManyStreams
from ...streams.schema import StreamOpen
from ...streams.stream import Stream
from ..deps import Authorized, StateDep, token_ok

router = APIRouter(prefix="/v1/streams", tags=["streams"])
# a comment line this often keeps proxies from closing a quiet SSE connection
KEEPALIVE_S = 15.0


def registry(request: Request | WebSocket) -> StreamRegistry:
    reg: StreamRegistry = request.app.state.streams
    return reg


def _stream(request: Request | WebSocket, stream_id: str) -> Stream:
    found = registry(request).get(stream_id)
    if found is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no open stream {stream_id!r}")
    return found


@router.post("", status_code=status.HTTP_201_CREATED, responses=MUTATING,
             dependencies=[Authorized])  # fmt: skip
async def open_stream(state: StateDep, request: Request, body: StreamOpen) -> dict[str, Any]:
    """Open a stream for a model (an object or a calibrated model's name). With a
    ``formation``, the stored stick-slip map's recommendation for it (and ``string``) is the
    advice the events carry. 503 past the open-streams limit, 413 past the sample rate's."""
    settings = state.settings
    if body.sample_hz > settings.max_stream_sample_hz:
        raise HTTPException(
            status.HTTP_413_CONTENT_TOO_LARGE,
            f"sample_hz {body.sample_hz:g} Hz is more than the limit of "
            f"{settings.max_stream_sample_hz:g} Hz (STICKSLIP_MAX_STREAM_SAMPLE_HZ)",
        )
    reg = registry(request)
    if len(reg.streams) >= reg.limit:
        raise HTTPException(status.HTTP_503_SERVICE_UNAVAILABLE, str(TooManyStreams(reg.limit)),
                            {"Retry-After": "5"})  # fmt: skip
    model, name = body.model, None
    if isinstance(model, str):
        name = model
        found = await anyio.to_thread.run_sync(stored_model, state.db, model)
        if found is None:
            raise ParameterError(
                "model", name, "a model object or the name of a succeeded calibration"
            )
        model = found["model"]
    string, _, _, wob_n = model_from_dict(model)
    declared = body.units.model_dump()
    units = {k: unit_named(declared[k], "time" if k == "time" else MAP_SIGNALS[k][1],
                           f"units.{k}") for k in declared}  # fmt: skip
    options = EstimateOptions(
        method="kalman",
        sensor_time_constant_s=body.sensor_time_constant_s,
        speed_noise_rad_s=None
        if body.speed_noise_rpm is None
        else body.speed_noise_rpm * RAD_S_PER_RPM,
        torque_noise_nm=body.torque_noise_nm,
        bit_torque_time_s=body.bit_torque_time_s,
        band_sigma=body.band_sigma,
        stick_threshold_rad_s=body.stick_threshold_rpm * RAD_S_PER_RPM,
    )
    stream = Stream(
        model_name=name, string=string, sample_hz=body.sample_hz, units=units, options=options,
        window_s=body.severity_window_s, formation=body.formation,
        string_for_advice=body.string,
        wob_n=body.wob_kn * 1e3 if body.wob_kn is not None else float(wob_n),
    )  # fmt: skip
    check_streamable(string)  # before the first batch: a distributed string is refused here
    advice_note = None
    formation = body.formation
    if formation is not None:
        try:
            advice = await anyio.to_thread.run_sync(
                lambda: recommend(state.db, formation, strategy=body.strategy, string=body.string)
            )
        except AmbiguousString as exc:
            raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from None
        # stored cells that none qualify say why (NoneQualifies); no stored result says nothing
        stream.recommendation = advice if isinstance(advice, dict) else None
        if isinstance(advice, NoneQualifies):
            advice_note = (
                f"no stored cell of formation {body.formation!r} qualifies: {advice.reason}"
            )
        elif advice is None:
            advice_note = (f"no stored result in formation {body.formation!r} qualifies: run an"
                           " optimisation of it to get advice")  # fmt: skip
        stream.advise()
    try:
        reg.add(stream)
    except TooManyStreams as exc:
        raise HTTPException(status.HTTP_503_SERVICE_UNAVAILABLE, str(exc),
                            {"Retry-After": "5"}) from None  # fmt: skip
    if body.archive:
        reg.start_archive(stream, body.model_dump(), model)
    base = f"/v1/streams/{stream.id}"
    return {**stream.view(), "advice_note": advice_note, "samples_url": f"{base}/samples",
            "events_url": f"{base}/events", "ws_url": f"{base}/ws"}  # fmt: skip


@router.get("", responses=NOT_FOUND)
async def list_streams(request: Request) -> list[dict[str, Any]]:
    """The streams open in this process."""
    return [s.view() for s in registry(request).streams.values()]


@router.get("/{stream_id}", responses=NOT_FOUND)
async def get_stream(stream_id: str, request: Request) -> dict[str, Any]:
    """A stream's counts (every sample accounted for), severity now and advice."""
    return _stream(request, stream_id).view()


def _take(request: Request | WebSocket, stream: Stream, text: str, content_type: str,
          arrived: float) -> dict[str, Any]:  # fmt: skip
    limit = request.app.state.stickslip.settings.max_stream_batch_samples
    try:
        batch = parse_batch(text, content_type, stream.units, limit)
    except BatchTooLarge as exc:
        raise HTTPException(status.HTTP_413_CONTENT_TOO_LARGE, str(exc)) from None
    return stream.accept(batch, arrived)


@router.post("/{stream_id}/samples", responses={**MUTATING, **NOT_FOUND},
             dependencies=[Authorized])  # fmt: skip
async def post_samples(stream_id: str, request: Request) -> dict[str, Any]:
    """A batch of samples: NDJSON (``application/x-ndjson``, one ``{"t", "top_speed",
    "surface_torque"}`` per line) or CSV (``text/csv``, that header), in the stream's units.
    Answers what became of each sample (used, repeated, late, incomplete, waiting)."""
    arrived = time.time()
    stream = _stream(request, stream_id)
    text = (await request.body()).decode("utf-8", errors="replace")
    return _take(request, stream, text, request.headers.get("content-type", ""), arrived)


def _sse(event: dict[str, Any]) -> str:
    return f"event: {event['event']}\ndata: {json.dumps(event['data'])}\n\n"


async def _events(stream: Stream) -> AsyncIterator[str]:
    q = stream.subscribe()
    try:
        yield _sse({"event": "stream", "data": stream.view()})
        while True:
            try:
                event = await asyncio.wait_for(q.get(), KEEPALIVE_S)
            except TimeoutError:
                if stream.closed:
                    return
                yield ": keep-alive\n\n"
                continue
            # what queued meanwhile goes in the same write: one send per event was the
            # loop's cost when 50 streams' estimates came together
            events = [event]
            while events[-1]["event"] != "closed" and not q.empty():
                events.append(q.get_nowait())
            yield "".join(_sse(e) for e in events)
            if events[-1]["event"] == "closed":
                return
    finally:
        stream.unsubscribe(q)


@router.get(
    "/{stream_id}/events",
    responses={
        200: {
            "content": {"text/event-stream": {}},
            "description": "stream, started (the provisional filter), design (the full"
            " design, from_s), estimate, stick_onset, stick_end, severity, advice, error,"
            " closed",
        },  # fmt: skip
        **NOT_FOUND,
    },
    response_class=StreamingResponse,
)
async def stream_events(stream_id: str, request: Request) -> StreamingResponse:
    """Server-Sent Events: ``started`` at the first batch (the provisional filter) and
    ``design`` when the full design takes over (``from_s``: its first sample), the estimate
    of each batch (bit speed with its std, torque on bit, the surface signals), stick-slip ``stick_onset``/``stick_end``, ``severity`` over the
    trailing window, the ``advice`` (at the start and at each onset), ``closed``."""
    stream = _stream(request, stream_id)
    return StreamingResponse(_events(stream), media_type="text/event-stream",
                             headers={"Cache-Control": "no-cache"})  # fmt: skip


@router.delete("/{stream_id}", responses={**MUTATING, **NOT_FOUND}, dependencies=[Authorized])
async def close_stream(stream_id: str, request: Request) -> dict[str, Any]:
    """Close a stream: its archive is finished and recorded as a run (kind ``stream``, in
    /v1/runs, its id ``run_id``); its counts returned."""
    _stream(request, stream_id)
    stream = await registry(request).aclose(stream_id)
    if stream is None:  # closed meanwhile by another request
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no open stream {stream_id!r}")
    return stream.view()


@router.websocket("/{stream_id}/ws")
async def stream_socket(websocket: WebSocket, stream_id: str) -> None:
    """One connection both ways: each text message is a batch (NDJSON lines, or CSV with its
    header when it starts with ``t,``); the events come back as JSON ``{"event", "data"}``,
    and each batch's counts as ``{"event": "accepted", "data": ...}``. With a token set it
    is the ``token`` query parameter or the Authorization header."""
    settings = websocket.app.state.stickslip.settings
    header = websocket.headers.get("authorization")
    query = websocket.query_params.get("token")
    if not token_ok(settings.api_token, header or (f"Bearer {query}" if query else None)):
        await websocket.close(code=1008, reason="missing or wrong bearer token")
        return
    stream = registry(websocket).get(stream_id)
    if stream is None:
        await websocket.close(code=1008, reason=f"no open stream {stream_id!r}")
        return
    await websocket.accept()
    q = stream.subscribe()

    async def send_events() -> None:
        while True:
            event = await q.get()
            await websocket.send_json(event)
            if event["event"] == "closed":
                return

    sender = asyncio.create_task(send_events())
    try:
        while not sender.done():
            text = await websocket.receive_text()
            arrived = time.time()
            kind = "text/csv" if text.lstrip().startswith("t,") else "application/x-ndjson"
            try:
                counts = _take(websocket, stream, text, kind, arrived)
            except (HTTPException, ParameterError) as exc:
                msg = exc.detail if isinstance(exc, HTTPException) else str(exc)
                q.put_nowait({"event": "error", "data": {"detail": msg}})
                continue
            q.put_nowait({"event": "accepted", "data": counts})  # one sender: in order
    except WebSocketDisconnect:
        pass
    finally:
        sender.cancel()
        stream.unsubscribe(q)

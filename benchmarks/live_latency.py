"""What a student sees: from a pointer (or key) event to the frame that shows the new path.

In headless Debian Chromium (Playwright with ``executable_path``; no GPU here: the scene is a 2D canvas,
rasterised by Skia on the CPU), two ways:

* **voila**: the live explorer served by Voilà (the README's explorer install, ``.[lab,fast]``): during
  a drag the browser plans each move with ``planner.mjs``; on release the kernel (numba) plans the scene
  and its frame replaces the browser's;
* **static**: the page :func:`scara_course.views.live.write_static_page` writes, opened from
  ``file://``: ``planner.mjs`` plans in the page, always.

For each, the mouse grabs b2 in the scene and drags it in ``--moves`` small steps, one every
``--interval`` ms (16: a mouse sends 60-125 moves a second), whether or not the browser has handled the
last one, as a hand does (CDP ``Input.dispatchMouseEvent`` sent without waiting for its reply; with
``--driver awaited`` each move waits for it, as Playwright's ``mouse.move`` does, so that a busy page
gets fewer moves); then the same number of arrow-key presses, each after the browser took the last.
The explorer's front end logs each input event (its ``timeStamp``; for a pointer move that the browser
delivered with others, each one's: every move delivered is an input, whose answer is the picture of the
event it came with or a later one) with the request it made,
and each picture with the request it shows and who planned it. The browser plans a move as soon as it
arrives (``pointerrawupdate``, a key press) and draws its picture at once, between two frames; the next
frame takes that picture to the compositor. An input's latency is the time from its event to
the first picture showing its request or a later one, three ways:

* **render** ("drawn"): when the scene's picture was drawn on its canvas (the path is on the canvas: drawn
  between frames, or in a frame's animation callback);
* **committed**: the start of the first animation frame after the one that took the picture to the
  compositor (the frame after next when it was drawn between frames, the next one when it was drawn in a
  frame): by then that frame has been committed.
  A proxy: Chromium presents that frame later still (below); for a canvas that sends its own frames,
  only the page's frames (the status line, the curve).
* **presented**, Chromium's own: the benchmark records a trace (CDP ``Tracing``) and takes the
  presentation time of the frame that carried the picture (the first committed main frame that ended
  after the picture was drawn; its ``PipelineReporter`` slice ends when the frame was presented). This is
  the figure a student sees. Beside it, Chromium's ``EventLatency`` of each input event, matched to the
  page's inputs by the event's creation time (the page's ``event.timeStamp``): its TotalLatency ends at
  the presentation of the frame that the event's own handling asked for. A drag's moves get none:
  Chromium's slice of a move ends with its main-thread dispatch ("RendererMainFinishedToTermination",
  a fraction of a millisecond of processing), which asked for no frame: the move's plan and picture come
  outside it (the page plans from the ``pointerrawupdate``, or after the frame carrying the last picture).
  A key press's does, and it checks the frame matching: it equals "presented" within a fraction of a
  millisecond, except where the key's frame carried an earlier press's answer (the explorer plans only the
  newest scene after a frame), which Chromium counts and "presented" does not (``event_latency_early``;
  ``event_latency_late`` counts the few that Chromium puts in a later frame than the one with the answer).
  A scene whose canvas sends its pictures to viz itself (a ``desynchronized`` WebGL context, or an
  OffscreenCanvas; the page says so in ``__scara.ownSink``) is not in the page's frames: its picture is
  presented by the display's swap (viz's ``Graphics.Pipeline`` steps) after the first aggregation that
  follows viz's receipt of the canvas's next frame (the swap's end is the time ``PipelineReporter`` gives
  a main frame, to the microsecond); the status line and the curve still come with the page's frame,
  whose presentation is printed beside it.

``--only floor`` measures, the same way, a page that answers each move or key press with one pixel of a
canvas of the scene's size (``--floor-canvas``: a WebGL one, a 2D one, or a whole scene-like 2D picture
each move; ``--attrs`` the context's attributes, e.g. ``'{"desynchronized": true}'``): what remains of the
latency when planning and drawing cost nothing. (On this machine WebGL is SwiftShader, which draws each
picture in software and has the page's thread read it back: its one pixel is presented later than a
whole 2D picture, the reason the explorer draws on a 2D canvas.)

It also prints where the page planned (``__scara.planner``, "worker" or "main thread", where the front end
says: the worker front end tried in commit ``cab83d2``, kept in the history, not in the tree), where an update's
milliseconds went (planning, clearance, the curve's numbers, the scene, the status line, the curve's
drawing, the scene's drawing, and what of it ran inside a frame), and for voila the time from the release to
the kernel's frame and from the last key press to it (keys rest 300 ms before the kernel plans). Updates per
second are the pictures drawn during the drag over its duration, beside the moves the driver delivered per
second (a picture answers every move it can), and an update's cycle: from the start of its work (its plan)
to its "committed" frame, during which the page planned and drew it or waited for the screen; 1000 / cycle
updates a second is what the page can draw at least (the next plan starts as soon as the frame carrying a
picture has ended). The machine's load (``os.getloadavg``) is printed before and after each run: the machine
is shared, so read the figures with it.

    python benchmarks/live_latency.py [--moves 40] [--interval 16] [--driver paced|awaited]
        [--only voila|static|floor] [--attrs JSON] [--bundle FILE] [--json] [--no-trace]
        [--save-trace FOLDER] [--categories CATEGORY ...]

(``--bundle``: the static page with another front end, e.g. ``main``'s, for a before/after pair;
``--save-trace``: each run's Chromium trace, for ui.perfetto.dev.)
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import shutil
import statistics
import sys
import tempfile
import urllib.parse
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))

from browsing import CHROMIUM, CHROMIUM_ARGS, Server, jupyter_env, venv_tool  # noqa: E402

from scara_course.views import voila_config  # noqa: E402
from scara_course.views._front_end import BUNDLE  # noqa: E402
from scara_course.views.live import write_static_page  # noqa: E402

APP = """from scara_course.views.live import live_explorer

explorer = live_explorer()
explorer"""

LATENCY_JS = """(since) => { const a = document.querySelector('.scara-live').__scara;
  const inputs = a.inputs.filter(i => i.request > since), frames = a.frames.filter(f => f.request > since);
  const answer = (inp, source) => frames.find(f => f.request >= inp.request && (!source || f.source === source));
  const out = [];
  for (const inp of inputs) {
    const f = answer(inp), k = answer(inp, 'kernel');
    // one row per move the browser delivered (an event's coalesced moves each have their time stamp)
    for (const t of inp.times || [inp.t]) {
      out.push({request: inp.request, kind: inp.kind, t, latency: f ? f.t - t : null,
                committed: f && f.next ? f.next - t : null,
                source: f ? f.source : null, kernel: k ? k.t - t : null});
    }
  }
  return {inputs: out, last: a.inputs.length ? a.inputs[a.inputs.length - 1].request : 0,
          frames: frames.map(f => ({request: f.request, t: f.t, start: f.start, source: f.source, plan: f.plan,
                                    render: f.render, next: f.next, inFrame: f.inFrame, timings: f.timings}))}; }"""

#: The floor: a page with the explorer's logging and a canvas of the scene's size (692 x 458 CSS pixels at
#: this viewport), whose answer to each pointer move or key press is one pixel of a new colour (WebGL: a
#: scissored clear; ``?ctx=2d``: a 2D canvas's fillRect; ``&full=1``: a whole scene-like 2D picture),
#: drawn at once as the explorer draws a plan's picture: what is left of the latency when planning and
#: drawing cost nothing. ``?attrs=`` the context's attributes as JSON.
FLOOR_PAGE = """<!doctype html><html lang="en"><head><meta charset="utf-8"><title>floor</title></head>
<body style="margin:16px"><div class="scara-live" tabindex="0" style="outline:none">
<div class="scara-live-status">one pixel a move</div>
<canvas style="display:block;width:692px;height:458px;border:1px solid #ddd;touch-action:none"></canvas></div>
<script>
const root = document.querySelector('.scara-live'), status = root.firstElementChild, canvas = root.lastElementChild;
canvas.width = 692; canvas.height = 458;
const query = new URLSearchParams(location.search);
const attrs = JSON.parse(query.get('attrs') || '{}');
const inputs = [], frames = [];
let request = 0, grabbed = false;
// the pixel, drawn by the page or (?worker=1) by a worker holding the canvas (an OffscreenCanvas)
const PIXEL = `let gl;
function pixel(id) {
  gl.enable(gl.SCISSOR_TEST);
  gl.scissor(id % 600, 200, 1, 1);
  gl.clearColor((id % 7) / 7, 0.5, 0.5, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.flush();
}`;
const worker = query.get('worker') ? new Worker(URL.createObjectURL(new Blob([PIXEL + `
onmessage = ({data}) => {
  if (data.canvas) {
    gl = data.canvas.getContext('webgl2', data.attrs);
    gl.clearColor(1, 1, 1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    return;
  }
  pixel(data.id);
  postMessage({id: data.id, at: performance.timeOrigin + performance.now()});
};`], {type: 'text/javascript'}))) : null;
const log = (id, start, t) => {
  const entry = {request: id, t, source: 'browser', start, plan: 0, render: 0, inFrame: false};
  frames.push(entry);
  requestAnimationFrame(() => requestAnimationFrame(() => { entry.next = performance.now(); }));
};
let draw, ownSink;
if (worker) {
  const offscreen = canvas.transferControlToOffscreen();
  worker.postMessage({canvas: offscreen, attrs: {antialias: false, ...attrs}}, [offscreen]);
  const started = new Map();
  worker.onmessage = ({data}) => log(data.id, started.get(data.id), data.at - performance.timeOrigin);
  draw = (id, start) => { started.set(id, start); worker.postMessage({id}); };
  ownSink = true;
} else if (query.get('ctx') === '2d') {
  const c2 = canvas.getContext('2d', attrs);
  c2.fillStyle = '#fff'; c2.fillRect(0, 0, 692, 458);
  const full = query.get('full');
  draw = (id, start) => {
    if (full) {  // a scene-like picture: cleared, a 300-point polyline, 8 translucent circles, 20 thick lines
      c2.fillStyle = '#fff'; c2.fillRect(0, 0, 692, 458);
      c2.strokeStyle = '#36c'; c2.lineWidth = 2; c2.beginPath();
      for (let i = 0; i < 300; i++) c2.lineTo(50 + i * 2, 200 + 80 * Math.sin(i / 30 + id / 10));
      c2.stroke();
      for (let k = 0; k < 8; k++) {
        c2.beginPath(); c2.arc(100 + 60 * k, 150 + (id % 20), 40, 0, 6.283);
        c2.fillStyle = 'rgba(200,60,60,0.25)'; c2.fill(); c2.stroke();
      }
      c2.lineCap = 'round'; c2.lineWidth = 10; c2.strokeStyle = '#555';
      for (let k = 0; k < 20; k++) {
        c2.beginPath(); c2.moveTo(300, 300);
        c2.lineTo(300 + 100 * Math.cos(k + id / 9), 300 + 60 * Math.sin(k)); c2.stroke();
      }
    } else {
      c2.fillStyle = `rgb(${(id % 7) * 36},128,128)`; c2.fillRect(id % 600, 200, 1, 1);
    }
    log(id, start, performance.now());
  };
  ownSink = !!(c2.getContextAttributes && c2.getContextAttributes().desynchronized);
} else {
  eval(PIXEL.replace('let gl;', ''));
  var gl = canvas.getContext('webgl2', {antialias: false, ...attrs});
  gl.clearColor(1, 1, 1, 1); gl.clear(gl.COLOR_BUFFER_BIT);
  draw = (id, start) => { pixel(id); log(id, start, performance.now()); };
  ownSink = !!gl.getContextAttributes().desynchronized;
}
function answer(t, kind, times) {
  const id = ++request;
  inputs.push(times && times.length > 1 ? {request: id, t, kind, times} : {request: id, t, kind});
  draw(id, performance.now());
}
canvas.addEventListener('pointerdown', (e) => { grabbed = true; canvas.setPointerCapture(e.pointerId); });
canvas.addEventListener('pointerrawupdate', (e) => {
  if (!grabbed) return;
  const times = e.getCoalescedEvents().map((c) => c.timeStamp);
  answer(Math.min(e.timeStamp, ...times), 'drag', times);
});
canvas.addEventListener('pointerup', (e) => {
  grabbed = false;
  inputs.push({request: ++request, t: e.timeStamp, kind: 'release'});
});
root.addEventListener('keydown', (e) => { if (e.key === 'ArrowLeft') answer(e.timeStamp, 'key'); });
root.__scara = {inputs, frames, renderer: null, ownSink,
  obstacleScreen: () => { const r = canvas.getBoundingClientRect(); return {x: r.left + 400, y: r.top + 200}; }};
status.dataset.status = 'converged';
</script></body></html>
"""

#: The scene's picture drawn 21 times, each waited for (its pixels read): the median, ms. (A front end
#: drawn by three.js, ``--bundle`` of an older one: render() and a one-pixel readPixels.)
DRAW_JS = """() => { const a = document.querySelector('.scara-live').__scara, r = a.renderer;
  let draw;
  if (a.ownSink) return null;  // the scene's canvas is a worker's
  if (a.drawScene) {
    const ctx = a.canvas.getContext('2d');
    draw = () => { a.drawScene(); ctx.getImageData(0, 0, 1, 1); };
  } else if (r && a.world) {
    const gl = r.getContext(), pixel = new Uint8Array(4);
    draw = () => { r.render(a.world, a.camera); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel); };
  } else return null;
  const times = [];
  for (let i = 0; i < 21; i++) {
    const t0 = performance.now();
    draw();
    times.push(performance.now() - t0);
  }
  return times.sort((x, y) => x - y)[10]; }"""

KERNEL_JS = """() => { const r = document.querySelector('.scara-live').__scara.last; return r && r.kernel_ms; }"""


def load():
    return "load average {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def summary(values):
    values = sorted(v for v in values if v is not None)
    if not values:
        return {"n": 0}
    return {
        "n": len(values),
        "median_ms": statistics.median(values),
        "p90_ms": values[int(0.9 * (len(values) - 1))],
        "max_ms": values[-1],
    }


def breakdown(frames, source):
    """Medians (ms) of where a frame's time went, over the frames the given planner drew."""
    drawn = [f for f in frames if f["source"] == source]
    if not drawn:
        return {}
    # from the start of an update's work (its plan, or its frame's start) to the start of the frame after the
    # one that took its picture to the compositor: the page is busy with it, or waits for the screen, so much
    # (a front end that logs no start planned in the frame it drew in: its start is the frame's)
    starts = [f["start"] if f.get("start") is not None else f["t"] - f["render"] - f["plan"] for f in drawn]
    cycles = [f["next"] - start for f, start in zip(drawn, starts, strict=True) if f.get("next") is not None]
    out = {
        "frames": len(drawn),
        # from a frame's start to the next frame's: the most updates a second this page could draw
        "cycle_ms": statistics.median(cycles) if cycles else None,
        "in_frame_planning_ms": statistics.median(f["plan"] for f in drawn),
        "render_ms": statistics.median(f["render"] for f in drawn),
    }
    timed = [f["timings"] for f in drawn if f.get("timings")]
    for key in ("plan", "clearance", "curve", "scene", "status", "curveDrawing"):
        if any(key in t for t in timed):  # (an older front end times fewer parts)
            out[key + "_ms"] = statistics.median(t[key] for t in timed if key in t)
    return out


#: the trace categories of Chromium's EventLatency (cc, input), its frames' PipelineReporter and
#: ProxyMain::BeginMainFrame (cc, benchmark) and performance.mark (blink.user_timing, to align the clocks)
TRACE_CATEGORIES = ["cc", "benchmark", "input", "latency", "blink.user_timing"]
CLOCK_MARK = "scara-latency-clock"
PRESENTED = "STATE_PRESENTED_ALL"
#: Blink's canvases that send their own frames to viz have frame sinks numbered from 2**31 (the page's
#: widget has a small one): how the trace tells their frames from the page's
CANVAS_SINK = 2**31


class Trace:
    """Chromium's own timing of the run (CDP ``Tracing``), read as Chromium's tools read it.

    * ``EventLatency`` (cc/metrics/event_latency_tracing_recorder.cc): one async slice per input event
      that reached the renderer, from the event's creation (``ts`` of its begin: the same clock as the
      page's ``event.timeStamp``) to the presentation of the frame the event's own handling asked for
      (its end, after a ``SubmitCompositorFrameToPresentationCompositorFrame`` stage), or to the end of
      its main-thread dispatch when that asked for no frame (a ``RendererMainFinishedToTermination``
      stage, no presentation);
    * ``PipelineReporter`` (cc/metrics/compositor_frame_reporter.cc): one per frame of the renderer's
      compositor, ``frame_sequence`` and ``state`` in its args, ending when the frame was presented
      (``STATE_PRESENTED_ALL``) or dropped; when the main thread is late the frame's reporter forks,
      and the part with the main frame's ``Commit`` stage is the one that shows what the page drew;
    * ``ProxyMain::BeginMainFrame``: the main thread's part of frame ``begin_frame_id``, which commits
      what the page drew before it, or in its animation callbacks.
    """

    def __init__(self, events, page_clock_ms):
        events = sorted(events, key=lambda e: e["ts"])
        mark = next(e for e in events if e["name"] == CLOCK_MARK)
        # trace ts (microseconds) = (page time + offset) * 1000
        self.offset_ms = mark["ts"] / 1000 - page_clock_ms
        self.latencies = []  # EventLatency: type, begin, end (page ms), presented
        self.main_frames = []  # committed BeginMainFrames: sequence, start, end (page ms)
        self.presented = {}  # frame sequence -> presentation (page ms)
        # viz's steps (Graphics.Pipeline): a canvas's own frames received, the display's aggregations, its swaps
        self.canvas_frames, self.aggregations, self.swaps = [], [], []
        open_ = {}
        for e in events:
            ph, name = e["ph"], e["name"]
            t = e["ts"] / 1000 - self.offset_ms
            key = (e.get("pid"), e.get("cat"), (e.get("id2") or {}).get("local", e.get("id")))
            if name == "EventLatency" and ph == "b":
                args = e["args"]["event_latency"]
                open_[key] = {"type": args["event_type"], "begin": t, "end": None, "stages": set()}
            elif name == "EventLatency" and ph == "e" and key in open_:
                entry = open_.pop(key)
                entry["end"] = t
                entry["presented"] = "SubmitCompositorFrameToPresentationCompositorFrame" in entry["stages"]
                self.latencies.append(entry)
            elif key in open_ and ph in ("b", "n"):
                open_[key]["stages"].add(name)
            elif name == "PipelineReporter" and ph == "b":
                reporter = e["args"]["frame_reporter"]
                open_[("frame", *key)] = (reporter["frame_sequence"], reporter["state"], set())
            elif name == "PipelineReporter" and ph == "e" and ("frame", *key) in open_:
                sequence, state, stages = open_.pop(("frame", *key))
                # the frame's main-thread part presented: a slow main frame forks its reporter, whose
                # compositor-only part may be presented before the main part (that has the Commit stage)
                if state == PRESENTED and "Commit" in stages:
                    self.presented[sequence] = min(t, self.presented.get(sequence, t))
            elif ("frame", *key) in open_ and ph == "b":
                open_[("frame", *key)][2].add(name)
            elif name == "ProxyMain::BeginMainFrame" and ph == "X":
                self.main_frames.append(
                    {"sequence": e["args"]["begin_frame_id"], "start": t, "end": t + e["dur"] / 1000, "commit": False}
                )
            elif name == "ProxyMain::BeginMainFrame::commit" and self.main_frames:
                self.main_frames[-1]["commit"] = True
            elif name == "Graphics.Pipeline" and ph == "X":
                step = e["args"]["chrome_graphics_pipeline"]
                sink = step.get("frame_sink_id") or {}
                if step["step"] == "STEP_RECEIVE_COMPOSITOR_FRAME" and sink.get("frame_sink_id", 0) >= CANVAS_SINK:
                    self.canvas_frames.append(t)
                elif step["step"] == "STEP_SURFACE_AGGREGATION":
                    self.aggregations.append(t)
                elif step["step"] == "STEP_SWAP_BUFFERS_ACK":
                    self.swaps.append(t + e.get("dur", 0) / 1000)
        self.main_frames = [f for f in self.main_frames if f["commit"]]
        self.sequences = sorted(self.presented)

    def presentation(self, drawn, own_sink=False):
        """When the picture drawn at ``drawn`` (page ms) was presented: the first
        committed main frame that ended after it carries it (drawn between frames: the next one; in a
        frame's animation callback: that one), presented with its frame, or the first presented after.

        ``own_sink``: the scene's canvas sends its frames to viz itself (a ``desynchronized`` canvas, or an
        OffscreenCanvas in a worker), not with the page's main frames: the picture is presented by the
        display's swap after the first aggregation that follows viz's receipt of the canvas's next frame."""
        if own_sink:
            received = next((r for r in self.canvas_frames if r >= drawn), None)
            aggregated = next((a for a in self.aggregations if received is not None and a >= received), None)
            swapped = next((w for w in self.swaps if aggregated is not None and w >= aggregated), None)
            return swapped, swapped is not None
        frame = next((f for f in self.main_frames if f["end"] >= drawn), None)
        if frame is None:
            return None, None
        sequence = next((s for s in self.sequences if s >= frame["sequence"]), None)
        if sequence is None:
            return None, None
        return self.presented[sequence], sequence == frame["sequence"]

    def event_latencies(self, kind, inputs):
        """The EventLatency slices of one event type, matched to the page's inputs by their time stamps."""
        slices = [s for s in self.latencies if s["type"] == kind]
        out = []
        for inp in inputs:
            near = min(slices, key=lambda s: abs(s["begin"] - inp["t"]), default=None)
            if near is not None and abs(near["begin"] - inp["t"]) < 0.5:  # the same event: its creation time
                out.append(near)
        return slices, out


def chromium_latency(trace, inputs, frames, kind, own_sink=False):
    """For each input: Chromium's EventLatency of its event, and the presentation of the frame that
    carried the picture answering it (the first picture showing its request or a later one).

    Chromium's TotalLatency ends at the frame the event's own handling asked for; when the page
    answered an earlier input meanwhile, that frame carries the earlier answer, not this one (the
    explorer plans only the newest scene after the frame): such an event is counted in
    ``event_latency_early`` and its "presented" is the later frame that carries its answer."""
    slices, matched = trace.event_latencies(kind, inputs)
    presented, exact, agree, early, late, rows, numbers = [], 0, [], 0, 0, [], []
    for inp in inputs:
        f = next((f for f in frames if f["request"] >= inp["request"]), None)
        when, same = trace.presentation(f["t"], own_sink) if f else (None, None)
        presented.append(None if when is None else when - inp["t"])
        if own_sink:  # the status line and the curve come with the page's frames: when they showed the numbers
            page_frame, _ = trace.presentation(f["t"]) if f else (None, None)
            numbers.append(None if page_frame is None else page_frame - inp["t"])
        exact += bool(same)
        s = next((s for s in matched if abs(s["begin"] - inp["t"]) < 0.5), None)
        total = s["end"] - s["begin"] if s is not None and s["presented"] else None
        rows.append({"request": inp["request"], "event_latency": total, "presented": presented[-1]})
        if total is not None and when is not None:
            # Chromium's own attribution against the frame of the picture that answered the input
            if s["end"] < when - 1.0:  # Chromium's frame came before the one with this input's answer
                early += 1
            elif s["end"] > when + 1.0:  # Chromium reports a later frame than the one with its answer
                late += 1
            else:
                agree.append(abs(s["end"] - when))
    return {
        "event_type": kind,
        "event_latency_slices": len(slices),
        "matched_inputs": len(matched),
        "event_latency_presented": sum(s["presented"] for s in matched),
        # Chromium's TotalLatency: creation -> presentation, for the events whose own handling asked for a frame
        "event_latency": summary(s["end"] - s["begin"] for s in matched if s["presented"]),
        # the frame carrying the answer, presented (Chromium's presentation time of that frame)
        "presented": summary(presented),
        "presented_in_its_own_frame": exact,
        # own_sink: the page's frame with the status line and the curve of that plan, presented
        "numbers_presented": summary(numbers),
        "event_latency_early": early,
        "event_latency_late": late,
        "event_latency_agree": len(agree),
        "max_disagreement_ms": max(agree) if agree else None,
        "per_input": rows,
    }


def mouse(kind, x, y, buttons, **more):
    """A CDP ``Input.dispatchMouseEvent`` of the left button (``buttons``: 1 while it is held)."""
    return {"type": kind, "x": x, "y": y, "button": "left", "buttons": buttons, **more}


async def drag(page, cdp, at, moves, interval, paced, back=False):
    """Grab the point ``at`` (client pixels) and move it by ``moves`` small steps, then let go.

    ``paced``: the moves go out every ``interval`` ms whether or not the browser has handled the previous
    ones (each CDP ``Input.dispatchMouseEvent`` is sent without waiting for its reply, which Chromium gives
    when the renderer has taken the event), as a hand's mouse sends its 60-125 events a second; otherwise
    each move waits for that reply, then ``interval`` ms (Playwright's ``mouse.move``: fewer moves a second
    than the page could answer, whenever the page is busy when a move comes). ``back``: then as many steps
    back, so that the obstacle ends where it was (a drag before the measured one)."""
    await cdp.send("Input.dispatchMouseEvent", mouse("mouseMoved", at["x"], at["y"], 0, button="none"))
    await cdp.send("Input.dispatchMouseEvent", mouse("mousePressed", at["x"], at["y"], 1, clickCount=1))
    loop = asyncio.get_running_loop()
    sent, t0 = [], loop.time()
    steps = [*range(1, moves + 1), *(range(moves - 1, -1, -1) if back else ())]
    for k, i in enumerate(steps, 1):
        x, y = at["x"] - 2.0 * i, at["y"] + 0.7 * i
        move = cdp.send("Input.dispatchMouseEvent", mouse("mouseMoved", x, y, 1))
        if paced:
            sent.append(asyncio.ensure_future(move))
            await asyncio.sleep(max(0.0, t0 + k * interval / 1000 - loop.time()))
        else:
            await move
            await asyncio.sleep(interval / 1000)
    await asyncio.gather(*sent)
    await page.wait_for_timeout(1000)  # the last answers, the mouse still down
    await cdp.send("Input.dispatchMouseEvent", mouse("mouseReleased", x, y, 0, clickCount=1))


async def measure(page, moves, interval, paced=True, trace=True, save_trace=None, categories=(), warm=0):
    cdp = await page.context.new_cdp_session(page)
    await page.wait_for_selector(".scara-live-status[data-status]", timeout=180_000)
    await page.wait_for_timeout(1500)  # the page's first plans (V8 compiles the loop while they run)
    for _ in range(warm):  # drags before the measured one (b2 there and back): not a page's first drag
        at = await page.evaluate("() => document.querySelector('.scara-live').__scara.obstacleScreen(1)")
        await drag(page, cdp, at, moves, interval, paced, back=True)
        await page.wait_for_timeout(3000)  # the kernel's plan of the release (voila)
    out = {}
    events, finished = [], []
    if trace:
        cdp.on("Tracing.dataCollected", lambda p: events.extend(p["value"]))
        cdp.on("Tracing.tracingComplete", lambda p: finished.append(True))
        await cdp.send(
            "Tracing.start",
            {"traceConfig": {"includedCategories": [*TRACE_CATEGORIES, *categories]}, "transferMode": "ReportEvents"},
        )
        await page.wait_for_timeout(200)
        clock = await page.evaluate(f"() => performance.mark('{CLOCK_MARK}').startTime")
    count = "() => document.querySelector('.scara-live').__scara.inputs.length"
    # the drag: b2 grabbed in the scene, moved a few pixels at a time
    since = await page.evaluate(count)
    at = await page.evaluate("() => document.querySelector('.scara-live').__scara.obstacleScreen(1)")
    renders = (
        "() => { const a = document.querySelector('.scara-live').__scara;"
        " return a.renderer ? a.renderer.info.render.frame : a.draws || 0; }"
    )
    rendered = await page.evaluate(renders)
    await drag(page, cdp, at, moves, interval, paced)
    rendered = await page.evaluate(renders) - rendered
    await page.wait_for_timeout(3000)  # the kernel's plan of the release (voila)
    dragged = await page.evaluate(LATENCY_JS, since)
    moved = [i for i in dragged["inputs"] if i["kind"] == "drag"]
    release = [i for i in dragged["inputs"] if i["kind"] == "release"]
    # the drag's span: from its first move to its last, as the page saw them (event time stamps)
    start, end = (min(i["t"] for i in moved), max(i["t"] for i in moved)) if moved else (0.0, 0.0)
    span = max(end - start, 1e-9) / 1000
    during = [f for f in dragged["frames"] if start <= f["t"] <= end]
    out["drag"] = {
        **summary(i["latency"] for i in moved),
        "inputs": len(moved),
        "events": len({i["request"] for i in moved}),  # the page's move events (the browser may merge moves)
        "committed": summary(i["committed"] for i in moved),
        "drawn_by": sorted({i["source"] for i in moved if i["source"]}),
        "paced": paced,
        "updates_per_s": len(during) / span,
        # the scene's pictures drawn from the grab to the release: those that show a plan, and those that
        # show only the obstacle moved since (drawn in a frame, before the plan of that move)
        "renders": rendered,
        "pictures_with_a_plan": len([f for f in dragged["frames"] if f["t"] >= start]),
        "inputs_per_s": (len(moved) - 1) / span,
        "breakdown": breakdown(dragged["frames"], "browser"),
        "pictures": dragged["frames"],  # each picture's timings (--json)
    }
    # the shapes in the last picture (the painter's draw list)
    out["scene"] = await page.evaluate("() => document.querySelector('.scara-live').__scara.items || null")
    # where the page planned: "worker" or "main thread" (an older front end says nothing: its thread)
    out["planner"] = await page.evaluate("() => document.querySelector('.scara-live').__scara.planner || null")
    # what the scene's picture costs: drawScene() and a one-pixel getImageData, which waits for its pixels
    out["draw_ms"] = await page.evaluate(DRAW_JS)
    if release and release[-1]["kernel"] is not None:
        out["release_to_kernel_frame_ms"] = release[-1]["kernel"]
        out["kernel_update_ms"] = await page.evaluate(KERNEL_JS)
    # keys: b2 selected (by the drag), arrow presses, each after the browser took the last
    since = await page.evaluate(count)
    await page.locator(".scara-live").focus()
    for _ in range(moves):
        await page.keyboard.press("ArrowLeft")
        await asyncio.sleep(interval / 1000)
    await page.wait_for_timeout(3000)
    keys = await page.evaluate(LATENCY_JS, since)
    pressed = [i for i in keys["inputs"] if i["kind"] == "key"]
    out["keys"] = {
        **summary(i["latency"] for i in pressed),
        "inputs": len(pressed),
        "committed": summary(i["committed"] for i in pressed),
        "drawn_by": sorted({i["source"] for i in pressed if i["source"]}),
        "pictures": keys["frames"],  # each picture's timings (--json)
        "latencies": [i["latency"] for i in pressed],
    }
    if pressed and pressed[-1]["kernel"] is not None:
        out["last_key_to_kernel_frame_ms"] = pressed[-1]["kernel"]
    if trace:
        await cdp.send("Tracing.end")
        for _ in range(600):
            if finished:
                break
            await page.wait_for_timeout(100)
        if save_trace is not None:  # for chrome://tracing or ui.perfetto.dev
            save_trace.write_text(json.dumps({"traceEvents": events}))
        chromium = Trace(events, clock)
        own = out["own_sink"] = await page.evaluate("() => !!document.querySelector('.scara-live').__scara.ownSink")
        out["drag"]["chromium"] = chromium_latency(chromium, moved, dragged["frames"], "MOUSE_DRAGGED", own)
        out["keys"]["chromium"] = chromium_latency(chromium, pressed, keys["frames"], "KEY_PRESSED", own)
    await cdp.detach()
    return out


async def run(args):
    from playwright.async_api import async_playwright

    results = {"chromium_args": CHROMIUM_ARGS, "moves": args.moves, "interval_ms": args.interval}
    paced = args.driver == "paced"

    def tracing(name):  # where to save the trace, and its further categories
        folder = args.save_trace
        return (folder / f"{name}.json" if folder else None), args.categories, args.warm

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        async with async_playwright() as pw:
            browser = await pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
            if args.only in (None, "static"):
                page = await browser.new_page(viewport={"width": 1280, "height": 1100})
                await page.route(
                    "**/*",
                    lambda route: route.continue_() if route.request.url.startswith("file://") else route.abort(),
                )
                folder = tmp / "static"
                index = write_static_page(folder)
                if args.bundle:  # another front end (e.g. main's) on the same page
                    shutil.copyfile(args.bundle, folder / BUNDLE)
                results["static"] = {"load_before": load()}
                await page.goto(index.as_uri())
                measured = await measure(page, args.moves, args.interval, paced, not args.no_trace, *tracing("static"))
                results["static"].update(measured, load_after=load())
                await page.close()
            if args.only == "floor":
                page = await browser.new_page(viewport={"width": 1280, "height": 1100})
                (tmp / "floor.html").write_text(FLOOR_PAGE, encoding="utf-8")
                results["floor"] = {
                    "load_before": load(),
                    "attrs": args.attrs,
                    "worker": args.worker,
                    "canvas": args.floor_canvas,
                }
                query = "?attrs=" + urllib.parse.quote(args.attrs) + ("&worker=1" if args.worker else "")
                query += {"webgl": "", "2d": "&ctx=2d", "2d-scene": "&ctx=2d&full=1"}[args.floor_canvas]
                await page.goto((tmp / "floor.html").as_uri() + query)
                measured = await measure(page, args.moves, args.interval, paced, not args.no_trace, *tracing("floor"))
                results["floor"].update(measured, load_after=load())
                await page.close()
            if args.only in (None, "voila"):
                import nbformat

                app = tmp / "explorer.ipynb"
                notebook = nbformat.v4.new_notebook()
                notebook.cells = [nbformat.v4.new_code_cell(APP)]
                notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
                nbformat.write(notebook, app)
                server = Server(
                    [
                        venv_tool("voila"),
                        f"--Voila.config_file_paths={voila_config.DATA_DIR}",  # as the README's command
                        str(app),
                        "--no-browser",
                        "--port={port}",
                        "--Voila.ip=127.0.0.1",
                        "--Voila.port_retries=0",
                    ],
                    cwd=tmp,
                    env=jupyter_env(tmp / "home"),
                    log_path=tmp / "voila.log",
                )
                server.start()
                try:
                    page = await browser.new_page(viewport={"width": 1280, "height": 1100})
                    results["voila"] = {"load_before": load()}
                    await page.goto(server.url + "/", wait_until="domcontentloaded", timeout=180_000)
                    measured = await measure(
                        page, args.moves, args.interval, paced, not args.no_trace, *tracing("voila")
                    )
                    results["voila"].update(measured, load_after=load())
                    await page.close()
                finally:
                    server.stop()
            await browser.close()
    return results


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--moves", type=int, default=40, help="pointer moves (and key presses) per run, >= 30")
    parser.add_argument("--interval", type=int, default=16, help="ms between two moves")
    parser.add_argument(
        "--driver",
        choices=("paced", "awaited"),
        default="paced",
        help="paced: a move every --interval ms, as a mouse sends them; awaited: each move waits for the browser",
    )
    parser.add_argument(
        "--only",
        choices=("voila", "static", "floor"),
        help="one of the two runs; floor: a page that answers each input with one pixel of a canvas",
    )
    parser.add_argument("--attrs", default="{}", help="floor: the canvas context's attributes, as JSON")
    parser.add_argument(
        "--floor-canvas",
        choices=("webgl", "2d", "2d-scene"),
        default="webgl",
        help="floor: one WebGL pixel a move, one 2D-canvas pixel, or a whole scene-like 2D picture",
    )
    parser.add_argument(
        "--worker", action="store_true", help="floor: the pixel drawn by a worker (an OffscreenCanvas, blob URL)"
    )
    parser.add_argument("--bundle", type=Path, help="the static page with this bundle instead (e.g. main's)")
    parser.add_argument(
        "--warm", type=int, default=0, help="drags before the measured one (there and back): a page's later drags"
    )
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--save-trace", type=Path, help="a folder: Chromium's trace of each run saved there")
    parser.add_argument(
        "--categories", nargs="*", default=(), help="further trace categories (e.g. toplevel disabled-by-default-gpu)"
    )
    parser.add_argument(
        "--no-trace", action="store_true", help="without Chromium's trace (EventLatency, frames' presentation)"
    )
    args = parser.parse_args(argv)
    if CHROMIUM is None:
        sys.exit("Chromium is not installed (Debian: apt-get install chromium)")
    results = asyncio.run(run(args))
    if args.json:
        print(json.dumps(results, indent=1))
        return
    print(
        f"{args.moves} moves ({'one every' if args.driver == 'paced' else 'each awaited, then'} {args.interval} ms"
        f"{f', after {args.warm} drags there and back' if args.warm else ''})"
        f" and {args.moves} key presses; Chromium headless, no GPU; input event -> the picture showing its"
        " path (drawn on its canvas)"
    )
    for name in ("voila", "static", "floor"):
        if name not in results:
            continue
        r = results[name]
        d, k, b = r["drag"], r["keys"], r["drag"]["breakdown"]
        print(
            f"{name:>7}: drag median {d['median_ms']:.0f} ms (p90 {d['p90_ms']:.0f}, max {d['max_ms']:.0f},"
            f" n {d['n']}), {d['updates_per_s']:.1f} updates/s (of {d['inputs_per_s']:.1f} moves/s delivered,"
            f" {d['events']} move events),"
            f" drawn by {'+'.join(d['drawn_by'])};"
            f" keys median {k['median_ms']:.0f} ms (p90 {k['p90_ms']:.0f}, max {k['max_ms']:.0f}, n {k['n']})"
            f" | {r['load_before']} -> {r['load_after']}"
        )
        dc, kc = d["committed"], k["committed"]
        print(
            f"{'':>9}to the frame after the one carrying it (committed): drag median {dc['median_ms']:.0f} ms"
            f" (p90 {dc['p90_ms']:.0f}, max {dc['max_ms']:.0f}); keys median {kc['median_ms']:.0f} ms"
            f" (p90 {kc['p90_ms']:.0f}, max {kc['max_ms']:.0f})"
        )
        print(
            f"{'':>9}per browser update (medians): plan {b.get('plan_ms', float('nan')):.1f} ms, clearance"
            f" {b.get('clearance_ms', float('nan')):.1f}, curve {b.get('curve_ms', float('nan')):.1f}, scene"
            f" {b.get('scene_ms', float('nan')):.1f}, status {b.get('status_ms', float('nan')):.1f}, curve drawing"
            f" {b.get('curveDrawing_ms', float('nan')):.1f}, of it in a frame"
            f" {b.get('in_frame_planning_ms', float('nan')):.1f}, render {b.get('render_ms', float('nan')):.1f};"
            f" an update's cycle {b.get('cycle_ms') or float('nan'):.0f} ms (the page draws at least"
            f" {1000 / (b.get('cycle_ms') or float('nan')):.0f} updates/s)"
        )
        for what in ("drag", "keys"):
            c = r[what].get("chromium")
            if not c:
                continue
            el, pr = c["event_latency"], c["presented"]
            if c["numbers_presented"]["n"]:
                nu = c["numbers_presented"]
                print(
                    f"{'':>9}{what}: the scene's canvas sends its own frames; the page's frame with the status line"
                    f" and curve of that plan presented: median {nu['median_ms']:.0f} ms (p90 {nu['p90_ms']:.0f})"
                )
            total = (
                f"TotalLatency median {el['median_ms']:.0f} ms (p90 {el['p90_ms']:.0f})"
                if el["n"]
                else "no TotalLatency: the event's own dispatch asked for no frame"
            )
            print(
                f"{'':>9}Chromium, {what}: {c['event_latency_slices']} EventLatency {c['event_type']} events,"
                f" {c['matched_inputs']} of them the page's inputs (same creation time), {c['event_latency_presented']}"
                f" presented: {total}; the frame carrying the answer presented: median {pr['median_ms']:.0f} ms"
                f" (p90 {pr['p90_ms']:.0f}, max {pr['max_ms']:.0f}, n {pr['n']}; {c['presented_in_its_own_frame']} in"
                f" the main frame that committed it)"
                + (
                    f"; Chromium's own frame: the same for {c['event_latency_agree']} (at most"
                    f" {c['max_disagreement_ms']:.2f} ms apart), earlier for {c['event_latency_early']} (it carried"
                    f" an older answer), later for {c['event_latency_late']}"
                    if c["max_disagreement_ms"] is not None
                    else ""
                )
            )
        print(
            f"{'':>9}scene pictures drawn during the drag: {d['renders']}, {d['pictures_with_a_plan']} of them"
            " showing a new plan"
        )
        if r.get("draw_ms") is not None:
            print(
                f"{'':>9}the scene's picture drawn (drawScene() + a one-pixel getImageData): median"
                f" {r['draw_ms']:.1f} ms"
            )
        if r.get("scene"):
            print(f"{'':>9}the scene: {r['scene']} shapes")
        if name != "floor":
            print(f"{'':>9}planned on: {r.get('planner') or 'the page thread (a front end that does not say)'}")
        if "release_to_kernel_frame_ms" in r:
            print(
                f"{'':>9}kernel confirms: release -> kernel's frame {r['release_to_kernel_frame_ms']:.0f} ms (kernel's"
                f" update {r['kernel_update_ms']:.0f} ms); last key -> kernel's frame"
                f" {r.get('last_key_to_kernel_frame_ms', float('nan')):.0f} ms (after the 300 ms rest)"
            )


if __name__ == "__main__":
    main()

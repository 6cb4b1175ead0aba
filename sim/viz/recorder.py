"""The recorder: a run to Rerun 0.41, streamed live while simulating or a finished run at once.

:class:`RerunRecorder` buffers samples (:meth:`~RerunRecorder.append`, a few microseconds)
and sends them as columns (:meth:`~RerunRecorder.flush`, one ``send_columns`` per entity
for the whole buffer): per-step ``rr.log`` calls manage about 500 steps/s for a robot this
size, columns are 20-300 times faster. :func:`record_run` writes a finished run from its
arrays through the same code (one flush of every sample), so a streamed recording and a
recorded result hold the same data.

Entity layout (see ``docs/recording.md``; lengths in the 3D scene are metres, plots use
mm and degrees):

=========================================  =============================================
``/<robot>/**``                            the links, from the URDF loader (static), then solid and in
                                           ``RobotDrawing.link_colours``
``/tf_static``                             the URDF's fixed joints (static, URDF loader)
``/transforms/body``                       body pose: frame ``tf#/`` (world) -> ``body``
``/transforms/joints/<joint>``             one Transform3D per leg joint (parent->child link)
``/world/feet/actual``, ``.../desired``    feet, Points3D, one per leg
``/world/feet/trace/actual``, ``desired``  foot traces, LineStrips3D of the last ``trace_window`` s
``/world/contact_forces``                  ground-on-foot forces, Arrows3D at the feet
``/world/support_polygon``                 convex hull of the grounded feet, closed strip
``/world/com_projection``                  centre of mass projected on the ground
``/world/feet/sliding``                    sliding feet, Points3D (none: an empty row)
``/world/feet/slip_velocity``              sliding feet's velocity, Arrows3D at the feet
``/world/push``                            push on the body, Arrows3D at the body origin
``/world/ground``                          the terrain, Mesh3D (static; with ``terrain=``)
``/plots/body/height``                     body height, actual and desired (mm)
``/plots/body/euler``                      yaw, pitch, roll (deg), Figs 4.18-4.20
``/plots/feet/forward/<leg>``              forward foot position rel. attachment (mm), 4.8-4.10
``/plots/joints/<leg>``                    the leg's three joint angles (deg), Legs panel
``/plots/gait/<leg>``                      in contact, in stance (0/1)
``/plots/cpg/phase``                       the six period-2 CPG phases
``/plots/signals/<name>``                  the gait generator's signals (``signals=``), one per leg
``/gait/<leg>``                            gait diagram lane: StateChange at each change of
                                           stance / swing / held / reaching (:mod:`~.gait_diagram`)
``/gait/block``                            gait diagram lane of the block: ``<leg> held`` / ``free``
``/plots/slipping_feet``                   number of sliding feet
``/plots/push_force``                      push magnitude (mN)
``/phase_planes/<kind>/<A>_<B>/trace``     LineStrips2D (actual, desired), Figs 4.12-4.17
                                           (pairs of :mod:`stickinsect.sim.viz.pairs`, both sides)
``/phase_planes/<kind>/<A>_<B>/now``       Points2D (actual, desired)
``/phase_planes/<kind>/<A>_<B>/axes``      LineStrips2D: the axes and ticks (static); ``.../labels``
                                           Points2D: their titles, tick values, colours' key
``/config``                                the run configuration, TextDocument (static)
``/events/block``                          the block (``block_leg``): TextLog at its start and end
``/events/<signal>``                       TextLog at each sample where an :data:`EVENT_SIGNALS`
                                           signal of a leg goes up (e.g. ``stumbles R1``)
=========================================  =============================================
"""

from __future__ import annotations

import json
import os
import queue
import threading
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError
from stickinsect.sim.viz.blueprint import default_blueprint
from stickinsect.sim.viz.columns import component_columns, line_strips, time_column
from stickinsect.sim.viz.gait_diagram import changes, gait_states, rises
from stickinsect.sim.viz.geometry import RobotDrawing, ground_mesh
from stickinsect.sim.viz.pairs import PHASE_PLANE_PAIRS, pair_indices
from stickinsect.sim.viz.samples import Sample, complete, make_sample, result_arrays, stack_samples
from stickinsect.sim.viz.style import (
    ACTUAL_COLOUR,
    ARROW_LENGTH_PER_BODY_WEIGHT,
    AXIS_COLOUR,
    BLOCK_COLOUR,
    DESIRED_COLOUR,
    GAIT_STATES,
    GROUND_RESOLUTION,
    GROUND_X_RANGE,
    GROUND_Y_RANGE,
    PHASE_PLANE_EXTENT,
    PHASE_PLANE_TICK,
    PUSH_ARROW_LENGTH_PER_NEWTON,
    PUSH_COLOUR,
    SLIP_ARROW_SECONDS,
    SLIP_COLOUR,
    gait_state_colours,
    leg_colour,
    lighter,
)
from stickinsect.sim.viz.trails import TrailState, trail_rows
from stickinsect.sim.viz.viewer import (
    CONNECT_TIMEOUT,
    check_viewer_reachable,
    finished_within,
    spawn_viewer,
    viewer_address,
)

if TYPE_CHECKING:  # annotations only
    from stickinsect.insect.robot import LeggedRobot
    from stickinsect.sim.physics.ground import Terrain
    from stickinsect.sim.results import SimulationResult

#: Application id of every recording.
APPLICATION_ID = "stickinsect"
_ROOT_FRAME = "tf#/"  # the implicit frame of entity "/", the 3D view's origin
#: Seconds :meth:`RerunRecorder.close` waits for its outputs (see ``close_timeout``).
CLOSE_TIMEOUT = 5.0
#: Signals (per leg: a 0/1 flag, or a count of events) whose going up is an event in
#: ``/events/<name>``. A flag set for one step only is seen when a sample falls on that step.
EVENT_SIGNALS = ("stumbles",)
#: Samples a recorder with only a file output gathers before sending them (see
#: :meth:`RerunRecorder.flush`): 5 s at the run loop's 200 samples/s. Live outputs get every flush.
FILE_CHUNK_SAMPLES = 1000


def partial_recording_path(path: Path) -> Path:
    """Where a recording to ``path`` is written until it is closed: beside it (the rename is
    atomic), named for this process (``walk.partial-1234.rrd``), still an ``.rrd``. A process
    killed before closing leaves its recording there, ``path`` as it was."""
    return path.with_name(f"{path.stem}.partial-{os.getpid()}{path.suffix or '.rrd'}")


class RerunRecorder:
    """Streams a run to Rerun: buffered samples sent as columns.

    Parameters
    ----------
    robot : LeggedRobot
        The robot (``insect.load()``); its URDF is drawn and its joints animated.
    config : mapping, optional
        The run configuration (JSON-serialisable, or an object with ``to_dict()``); stored
        as the static TextDocument ``/config`` and the recording property ``run_config``.
    save_path : str or Path, optional
        Write an ``.rrd`` file: to :func:`partial_recording_path` beside it while recording,
        renamed over ``save_path`` by :meth:`close`, so a recorder refused at set-up (a
        viewer that takes no data) leaves a file already there as it was.
    spawn : bool
        Start a local viewer (:func:`~stickinsect.sim.viz.viewer.spawn_viewer`, its gRPC
        server on loopback) and stream to it; :class:`InvalidInputError` if it does not listen within
        ``connect_timeout`` (e.g. no display).
    connect_url : str, optional
        Stream to a running viewer or server over gRPC, e.g.
        ``"rerun+http://127.0.0.1:9876/proxy"``; :class:`InvalidInputError` if the URL
        is malformed or nothing answers there within ``connect_timeout``.
    serve_web : bool
        Host a gRPC server (port ``grpc_port``) and a web viewer (port ``web_port``)
        connected to it; the URL is in :attr:`web_url`. They live as long as the process.
    recording_name : str, optional
        Name shown in the viewer.
    trace_window : float
        Length (s) of the foot traces in the 3D view; ``math.inf`` for the whole run.
    phase_plane_window : float
        Length (s) of the phase-plane trails.
    trace_rate, trace_update_rate : float
        Vertices per second along a trace, and trace rows per second.
    force_scale : float, optional
        Arrow length per newton (m/N); default: 10 mm per body weight.
    push_scale : float
        Push arrow length per newton (m/N); default 1 m/N: 10 mm per 10 mN.
    slip_scale : float
        Slip arrow length per foot speed (s): the arrow is the distance the foot would
        slide in this time; default 20 ms (10 mm at 0.5 m/s).
    send_blueprint : bool
        Send the default layout (:func:`default_blueprint`).
    signals : callable, optional
        The gait generator's :meth:`~stickinsect.control.gait.interface.GaitGenerator.signals` (e.g.
        ``simulation.controller.gait_generator.signals``): called at each :meth:`append`, so
        its values are the sample's; each is plotted as ``/plots/signals/<name>`` and the
        :data:`EVENT_SIGNALS` flags also mark events. None or no signals: none are recorded.
    terrain : stickinsect.sim.physics.ground.Terrain, optional
        The ground (e.g. ``Simulation.ground``): drawn once, statically, as the mesh
        ``/world/ground`` over ``ground_x_range`` x ``ground_y_range`` (m) with grid lines at
        most ``ground_resolution`` (m) apart (:meth:`stickinsect.sim.physics.ground.Terrain.mesh`). None: no
        ground mesh (the 3D view's line grid at z = 0 only).
    connect_timeout : float
        Seconds a viewer (``spawn``, ``connect_url``) has to accept a connection.
    close_timeout : float
        Seconds :meth:`close` waits for the outputs to take the last data; a sink that
        does not (a viewer gone mid-run) is named in :attr:`close_error`.

    At least one output must be chosen, else :class:`InvalidInputError`.
    """

    def __init__(
        self,
        robot: LeggedRobot,
        config: Mapping[str, Any] | Any | None = None,
        *,
        save_path: str | Path | None = None,
        spawn: bool = False,
        connect_url: str | None = None,
        serve_web: bool = False,
        grpc_port: int = 9876,
        web_port: int = 9090,
        recording_name: str | None = None,
        recording_id: str | None = None,
        trace_window: float = 2.0,
        phase_plane_window: float = 4.0,
        trace_rate: float = 50.0,
        trace_update_rate: float = 25.0,
        force_scale: float | None = None,
        push_scale: float = PUSH_ARROW_LENGTH_PER_NEWTON,
        slip_scale: float = SLIP_ARROW_SECONDS,
        send_blueprint: bool = True,
        signals: Callable[[], Mapping[str, Any]] | None = None,
        terrain: Terrain | None = None,
        ground_x_range: tuple[float, float] = GROUND_X_RANGE,
        ground_y_range: tuple[float, float] = GROUND_Y_RANGE,
        ground_resolution: float = GROUND_RESOLUTION,
        connect_timeout: float = CONNECT_TIMEOUT,
        close_timeout: float = CLOSE_TIMEOUT,
    ) -> None:
        import rerun as rr

        if not (save_path or spawn or connect_url or serve_web):
            raise InvalidInputError(
                "RerunRecorder needs an output: save_path, spawn=True, connect_url or serve_web=True"
            )
        for name, value in (
            ("trace_window", trace_window),
            ("phase_plane_window", phase_plane_window),
            ("trace_rate", trace_rate),
            ("trace_update_rate", trace_update_rate),
            ("push_scale", push_scale),
            ("slip_scale", slip_scale),
            ("connect_timeout", connect_timeout),
            ("close_timeout", close_timeout),
        ):
            if not value > 0.0:
                raise InvalidInputError(f"{name} must be positive, got {value!r}")
        self._rr = rr
        self.robot = robot
        self.config = _config_dict(config)
        self.trace_window = float(trace_window)
        self.phase_plane_window = float(phase_plane_window)
        self.trace_rate = float(trace_rate)
        self.trace_update_rate = float(trace_update_rate)
        weight = robot.total_mass * robot.gravity_magnitude
        self.force_scale = float(force_scale) if force_scale is not None else ARROW_LENGTH_PER_BODY_WEIGHT / weight
        self.push_scale = float(push_scale)
        self.slip_scale = float(slip_scale)
        self.terrain = terrain
        # The ground mesh is computed before any output is opened: a bad range fails here.
        self.ground_mesh = (
            ground_mesh(terrain, ground_x_range, ground_y_range, ground_resolution) if terrain is not None else None
        )
        self.save_path = Path(save_path) if save_path is not None else None
        if connect_url:
            viewer_address(connect_url)  # a malformed URL fails before anything is opened
        self.close_timeout = float(close_timeout)
        #: Which output did not take everything by :meth:`close` (None: all did).
        self.close_error: str | None = None
        #: The browser viewer's URL with ``serve_web`` (None without it).
        self.web_url: str | None = None
        #: What ``serve_web`` listens on (None without it).
        self.web_binds: str | None = None
        self.drawing = RobotDrawing(robot)
        self.leg_names = self.drawing.leg_names
        self.n_feet = robot.n_feet
        self._signals = signals
        #: The names of the gait generator's signals recorded (its signals() at the start).
        self.signal_names: tuple[str, ...] = tuple(signals()) if signals is not None else ()
        if not self.signal_names:
            self._signals = None

        self.rec = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id)
        blueprint = (
            default_blueprint(
                robot.leg_names,
                self.drawing.robot_name,
                self.drawing.body_entity,
                self.signal_names,
                events=self.config.get("block_leg") is not None or bool(set(EVENT_SIGNALS) & set(self.signal_names)),
            )
            if send_blueprint
            else None
        )
        sinks: list[Any] = []  # rerun's FileSink, GrpcSink, GrpcServerSink
        self._partial_path = None if self.save_path is None else partial_recording_path(self.save_path)
        if self._partial_path is not None:
            self._partial_path.parent.mkdir(parents=True, exist_ok=True)
            sinks.append(rr.FileSink(str(self._partial_path)))  # the file is opened by set_sinks
        if spawn:
            spawned_url = f"rerun+http://127.0.0.1:{grpc_port}/proxy"
            spawn_viewer(grpc_port)  # on loopback: rr.spawn's viewer listens on 0.0.0.0
            check_viewer_reachable(
                spawned_url,
                connect_timeout,
                what="spawned Rerun viewer",
                hint="it needs a display; use --save and replay the file elsewhere",
            )
            sinks.append(rr.GrpcSink(spawned_url))
        if connect_url:
            check_viewer_reachable(connect_url, connect_timeout)
            sinks.append(rr.GrpcSink(connect_url))
        #: The gRPC viewers streamed to (for :attr:`close_error`).
        self._viewer_urls = [url for url in (spawned_url if spawn else None, connect_url) if url]
        server = None
        if serve_web:
            # Loopback only: the recording is not offered to the network (issue 16).
            server = rr.GrpcServerSink(bind_ip="127.0.0.1", port=grpc_port)
            sinks.append(server)
        # set_sinks flushes the blueprint to every sink, with no timeout of Rerun's own: a
        # viewer that greets and then reads nothing would hold it for ever.
        if not finished_within(lambda: self.rec.set_sinks(*sinks, default_blueprint=blueprint), connect_timeout):
            self._rr.unregister_shutdown()  # Rerun's exit handler would wait for that connection too
            if self._partial_path is not None:  # save_path is untouched (issue 26, D6)
                self._partial_path.unlink(missing_ok=True)
            raise InvalidInputError(
                f"{', '.join(self._viewer_urls)} accepted the connection but took no data within "
                f"{connect_timeout:g} s; check that a Rerun viewer (rerun --serve-grpc) serves there"
            )
        if server is not None:
            uri = server.uri
            rr.serve_web_viewer(web_port=web_port, open_browser=False, connect_to=uri)
            self.web_url = f"http://127.0.0.1:{web_port}/?url={uri}"
            # Rerun's page server has no bind address: it listens on every interface, but it
            # serves only the viewer's static files; the data stays on the loopback gRPC port.
            self.web_binds = f"recording 127.0.0.1:{grpc_port} (loopback only), viewer page 0.0.0.0:{web_port}"
        if recording_name:
            self.rec.send_recording_name(recording_name)
        self._log_static()

        self._buffer: list[Sample] = []
        # Completed flushes waiting to be sent together (see flush), and their samples.
        self._gathered: list[tuple[dict[str, Any], dict[str, np.ndarray]]] = []
        self._gathered_samples = 0
        self._chunk_samples = 1 if (spawn or connect_url or serve_web) else FILE_CHUNK_SAMPLES
        self._signal_buffer: list[dict[str, np.ndarray]] = []
        self._last_gait: np.ndarray | None = None  # the gait diagram's last states sent, per leg
        self._last_flags: dict[str, np.ndarray] = {}  # the event flags' last values sent
        self._trace_state = TrailState()
        self._phase_state = TrailState()
        self._last_feet: tuple[float, np.ndarray] | None = None  # (time, feet) of the last sample sent
        self._closed = False
        #: Samples sent to the outputs so far (after :meth:`wait`, every flushed one).
        self.samples_sent = 0
        # Columns are built and sent on a thread of their own, in order, so that they overlap
        # the compiled core's steps (it runs with the GIL released); an error there is raised
        # by the next flush() or close().
        self._pending: queue.Queue = queue.Queue()
        self._sender = threading.Thread(target=self._send_pending, name="stickinsect-recorder", daemon=True)
        self._sender.start()
        self._sender_error: BaseException | None = None

    # ------------------------------------------------------------------ set-up
    def _log_static(self) -> None:
        rr, rec = self._rr, self.rec
        config_json = json.dumps(self.config, indent=2, sort_keys=True, default=_json_default)
        rec.send_property("run_config", rr.AnyValues(json=config_json))
        rec.log(
            "config",
            rr.TextDocument(f"# Run configuration\n\n```json\n{config_json}\n```\n", media_type="text/markdown"),
            static=True,
        )
        self._log_block()
        rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        rec.log_file_from_path(self.drawing.urdf_path, static=True)
        # The loader draws the URDF's cylinders as pale wireframes: solid and in strong colours
        # instead, so the insect stands out on the ground (these static components replace its).
        for path, colour in self.drawing.link_colours.items():
            rec.log(
                path, rr.Cylinders3D.from_fields(colors=[colour], fill_mode=rr.components.FillMode.Solid), static=True
            )

        legs = self.leg_names
        colours = [leg_colour(k) for k in range(self.n_feet)]
        # Labels drawn in the scene cover the legs: the feet's names show on hover only.
        rec.log(
            "world/feet/actual",
            rr.Points3D.from_fields(colors=colours, radii=0.0006, labels=list(legs), show_labels=False),
            static=True,
        )
        rec.log(
            "world/feet/desired",
            rr.Points3D.from_fields(colors=[lighter(c) for c in colours], radii=0.0004),
            static=True,
        )
        rec.log("world/feet/trace/actual", rr.LineStrips3D.from_fields(colors=colours, radii=0.00015), static=True)
        rec.log(
            "world/feet/trace/desired",
            rr.LineStrips3D.from_fields(colors=[lighter(c) for c in colours], radii=0.0001),
            static=True,
        )
        rec.log("world/contact_forces", rr.Arrows3D.from_fields(colors=colours, radii=0.0002), static=True)
        rec.log("world/support_polygon", rr.LineStrips3D.from_fields(colors=[(40, 180, 80)], radii=0.0002), static=True)
        rec.log("world/com_projection", rr.Points3D.from_fields(colors=[(240, 40, 40)], radii=0.0008), static=True)
        rec.log("world/feet/sliding", rr.Points3D.from_fields(colors=[SLIP_COLOUR], radii=0.0010), static=True)
        rec.log("world/feet/slip_velocity", rr.Arrows3D.from_fields(colors=[SLIP_COLOUR], radii=0.00015), static=True)
        push_label = f"push ({self.push_scale * 10.0:g} mm per 10 mN)"  # 10 mN * push_scale m/N, in mm
        rec.log(
            "world/push",
            rr.Arrows3D.from_fields(colors=[PUSH_COLOUR], radii=0.0004, labels=[push_label], show_labels=False),
            static=True,
        )
        if self.ground_mesh is not None:
            vertices, triangles, normals, vertex_colours = self.ground_mesh  # `colours` stays the legs'
            rec.log(
                "world/ground",
                rr.Mesh3D(
                    vertex_positions=vertices,
                    triangle_indices=triangles,
                    vertex_normals=normals,
                    vertex_colors=vertex_colours,
                ),
                static=True,
            )

        series = rr.SeriesLines
        rec.log(
            "plots/body/height",
            series(names=["height (mm)", "desired (mm)"], colors=[ACTUAL_COLOUR, DESIRED_COLOUR]),
            static=True,
        )
        rec.log(
            "plots/body/euler",
            series(
                names=["yaw (deg)", "pitch (deg)", "roll (deg)"], colors=[(220, 60, 60), (60, 170, 60), (60, 90, 220)]
            ),
            static=True,
        )
        for k, leg in enumerate(legs):
            colour = leg_colour(k)
            rec.log(
                f"plots/feet/forward/{leg}",
                series(
                    names=[f"{leg} actual (mm)", f"{leg} desired (mm)"],
                    colors=[colour, DESIRED_COLOUR],
                    widths=[2.0, 1.0],
                ),
                static=True,
            )
            rec.log(
                f"plots/joints/{leg}",
                series(
                    names=[f"{n} (deg)" for n in self.drawing.leg_joint_names[k]],
                    colors=[(220, 60, 60), (60, 170, 60), (60, 90, 220)],
                ),
                static=True,
            )
            rec.log(
                f"plots/gait/{leg}",
                series(names=[f"{leg} in contact", f"{leg} in stance"], colors=[colour, DESIRED_COLOUR]),
                static=True,
            )
            rec.log(
                f"gait/{leg}",
                rr.StateConfiguration(values=list(GAIT_STATES), colors=gait_state_colours(k)),
                static=True,
            )
        rec.log("plots/cpg/phase", series(names=list(legs), colors=colours), static=True)
        for name in self.signal_names:
            names = [f"{leg} {name}" for leg in legs]
            rec.log(f"plots/signals/{name}", series(names=names, colors=colours), static=True)
        rec.log("plots/slipping_feet", series(names=["sliding feet"], colors=[SLIP_COLOUR]), static=True)
        rec.log("plots/push_force", series(names=["push (mN)"], colors=[PUSH_COLOUR]), static=True)
        for path, i, j in self._phase_planes():
            rec.log(
                f"{path}/trace",
                rr.LineStrips2D.from_fields(colors=[ACTUAL_COLOUR, DESIRED_COLOUR], radii=0.05),
                static=True,
            )
            # Drawn next to each other, the two points' labels overlapped: on hover only.
            rec.log(
                f"{path}/now",
                rr.Points2D.from_fields(
                    colors=[ACTUAL_COLOUR, DESIRED_COLOUR],
                    radii=0.3,
                    labels=["actual", "desired"],
                    show_labels=False,
                ),
                static=True,
            )
            self._log_phase_plane_axes(path, legs[i], legs[j])

    def _log_phase_plane_axes(self, path: str, a: str, b: str) -> None:
        """A phase plane's axes (a Spatial2DView draws none): the two axes through 0 with
        ticks every ``PHASE_PLANE_TICK`` mm, under ``<path>/axes``, and their titles, tick
        values and the colours' key as labels under ``<path>/axes/labels``."""
        rr, extent, tick = self._rr, PHASE_PLANE_EXTENT, PHASE_PLANE_TICK
        ticks = np.arange(-extent + tick, extent, tick)
        ticks = ticks[ticks != 0.0]
        size = 0.2  # tick mark half-length (mm)
        strips = [np.array([[-extent, 0.0], [extent, 0.0]]), np.array([[0.0, -extent], [0.0, extent]])]
        strips += [np.array([[x, -size], [x, size]]) for x in ticks]
        strips += [np.array([[-size, y], [size, y]]) for y in ticks]
        self.rec.log(f"{path}/axes", rr.LineStrips2D(strips, colors=[AXIS_COLOUR], radii=0.03), static=True)
        # 2D views point y down: the y axis's value at a point is minus its view coordinate.
        # The titles sit above the x axis's right end and at the y axis's top, off the ticks;
        # the colours' key in the bottom-left corner.
        positions = [[extent - 3.8, -0.9], [0.3, -extent + 0.6], [-extent + 4.2, extent - 0.6]]
        labels = [f"{a} forward (mm)", f"{b} forward (mm)", "actual blue, desired grey"]
        positions += [[x, 0.8] for x in ticks] + [[0.3, -y] for y in ticks]
        labels += [f"{x:g}" for x in ticks] + [f"{y:g}" for y in ticks]
        self.rec.log(
            f"{path}/axes/labels",
            rr.Points2D(positions, labels=labels, colors=[AXIS_COLOUR], radii=0.0, show_labels=True),
            static=True,
        )

    def _log_block(self) -> None:
        """The block of the configuration (``block_leg``), as two TextLog entries under
        ``events/block``: at ``block_time`` and ``block_time + block_duration``."""
        leg = self.config.get("block_leg")
        if leg is None:
            return
        start = float(self.config["block_time"])
        end = start + float(self.config["block_duration"])
        held = f"{leg} held"
        self.rec.log(
            "gait/block",
            self._rr.StateConfiguration(values=[held, "free"], colors=[BLOCK_COLOUR, (0, 0, 0)], visible=[True, False]),
            static=True,
        )
        self.rec.send_columns(
            "gait/block",
            indexes=[time_column(np.array([start, end]))],
            columns=self._rr.StateChange.columns(state=[held, "free"]),
        )
        self.rec.send_columns(
            "events/block",
            indexes=[time_column(np.array([start, end]))],
            columns=self._rr.TextLog.columns(
                text=[f"block {leg}: held on the ground (from its touchdown if in the air)", f"block {leg}: let go"],
                level=["WARN", "INFO"],
            ),
        )

    def _phase_planes(self) -> list[tuple[str, int, int]]:
        """(entity path, leg index a, leg index b) of every phase-plane diagram."""
        return [
            (f"phase_planes/{kind}/{self.leg_names[i]}_{self.leg_names[j]}", i, j)
            for kind in PHASE_PLANE_PAIRS
            for i, j in pair_indices(kind, self.leg_names)
        ]

    # ------------------------------------------------------------------ streaming
    def append(self, sample: Sample | None = None, /, **values: Any) -> None:
        """Buffer one sample: a :class:`Sample`, or its fields as keyword arguments.

        Arrays are copied, so the caller may reuse its buffers. Nothing is checked or sent
        until :meth:`flush`.
        """
        if self._closed:
            raise InvalidInputError("append() on a closed RerunRecorder")
        if sample is None:
            sample = make_sample(values)
        elif values:
            raise InvalidInputError("give a Sample or keyword fields, not both")
        self._buffer.append(sample)
        if self._signals is not None:
            self._signal_buffer.append({name: np.array(value, dtype=float) for name, value in self._signals().items()})

    def flush(self) -> None:
        """Send every buffered sample, as one column per entity.

        The samples are checked and completed here (a bad sample raises now); the columns
        are built and sent on the recorder's sending thread. A recorder that only writes a
        file gathers them until :data:`FILE_CHUNK_SAMPLES` are waiting (:meth:`close` sends the
        rest): a chunk per entity per flush gave a 10 s walk 1,684 chunks, their schemas
        2.6 MiB of its 19.3 MiB.
        Raises what the sending thread met in an earlier flush.
        """
        self._flush(final=False)

    def _flush(self, final: bool) -> None:
        """:meth:`flush`; ``final``: send what is gathered whatever its size (:meth:`close`)."""
        self._raise_sender_error()
        if self._buffer:
            samples, self._buffer = self._buffer, []
            signals, self._signal_buffer = self._signal_buffer, []
            completed = complete(stack_samples(samples), self.robot, self.drawing.attachment_x)
            self._gathered.append((completed, self._stack_signals(signals)))
            self._gathered_samples += len(samples)
        if self._gathered and (final or self._gathered_samples >= self._chunk_samples):
            parts, self._gathered, self._gathered_samples = self._gathered, [], 0
            self._pending.put((_concatenated([part for part, _ in parts]), _concatenated([sig for _, sig in parts])))

    def _stack_signals(self, rows: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
        """The buffered signals as name -> (T, N) arrays."""
        if not rows:
            return {}
        try:
            return {
                name: np.array([row[name] for row in rows]).reshape(len(rows), self.n_feet)
                for name in self.signal_names
            }
        except (KeyError, ValueError) as error:
            raise InvalidInputError(
                f"the gait generator's signals must keep the names {self.signal_names} with one value per leg "
                f"({self.n_feet}): {error!r}"
            ) from None

    def wait(self) -> None:
        """Block until every flushed sample is sent (then :attr:`samples_sent` counts them)."""
        self._pending.join()
        self._raise_sender_error()

    def _send_pending(self) -> None:
        while True:
            completed = self._pending.get()
            try:
                if completed is None:
                    return
                if self._sender_error is None:
                    self._send_columns(*completed)
            except BaseException as error:  # every error, handed to the caller's thread
                self._sender_error = error
            finally:
                self._pending.task_done()

    def _raise_sender_error(self) -> None:
        error, self._sender_error = self._sender_error, None
        if error is not None:
            raise error

    def close(self) -> None:
        """Flush, and finish the outputs (the ``.rrd`` file is complete afterwards).

        Bounded: the outputs get ``close_timeout`` seconds to take the data (then Rerun's
        own few seconds to drop a gRPC connection that never came up). An output that
        failed is described in :attr:`close_error` (None when all took everything); close
        never raises for it, so it is safe in a ``finally``.
        """
        if self._closed:
            return
        self._closed = True
        try:
            self._flush(final=True)
            self.wait()
            self.rec.flush(timeout_sec=self.close_timeout)
        except RuntimeError as error:  # Rerun's error for a timeout or a sink that failed
            self.close_error = str(error)
        finally:
            self._pending.put(None)  # the sending thread ends
            self._disconnect()
            self._publish_recording()

    def _publish_recording(self) -> None:
        """Rename the recording written beside ``save_path`` over it (atomic: same folder)."""
        if self._partial_path is None or self.save_path is None:
            return
        try:
            os.replace(self._partial_path, self.save_path)
        except OSError as error:
            problem = f"{self.save_path} could not be written ({error.strerror}); the recording is {self._partial_path}"
            self.close_error = f"{self.close_error}; {problem}" if self.close_error else problem

    def _disconnect(self) -> None:
        """Close the sinks, waiting at most ``close_timeout`` seconds.

        A viewer that went silent mid-run (it still holds the connection but reads
        nothing) makes Rerun's ``disconnect`` wait for ever, and the ``.rrd`` file may then
        lack its footer (``stickinsect replay`` repairs it); the recorder says so in
        :attr:`close_error` and leaves that call behind. Rerun's exit handler would wait
        for the same connection, so it is unregistered: the process can still end.
        """
        if finished_within(self.rec.disconnect, self.close_timeout):
            return
        problems = [
            f"{', '.join(self._viewer_urls)} did not take the end of the recording within "
            f"{self.close_timeout:g} s (a viewer that stopped reading); its connection was left behind"
        ]
        if self.save_path is not None:
            problems.append(f"{self.save_path} may lack its footer (stickinsect replay repairs it)")
        if self.close_error:
            problems.append(f"before that: {self.close_error}")
        self.close_error = "; ".join(problems)
        self._rr.unregister_shutdown()

    def __enter__(self) -> RerunRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ arrays -> columns
    def _send(self, arrays: dict[str, Any]) -> None:
        """Send arrays of consecutive samples as columns, now, on the caller's thread."""
        self._send_columns(complete(arrays, self.robot, self.drawing.attachment_x))

    def _send_columns(self, d: dict[str, Any], signals: Mapping[str, np.ndarray] | None = None) -> None:
        """Send completed arrays of consecutive samples as columns (the one sending path);
        ``signals``: the gait generator's, name -> (T, N)."""
        rr, rec = self._rr, self.rec
        t, q, n = d["time"], d["q"], self.n_feet
        T = len(t)
        times = [time_column(t)]

        def send(path: str, columns: Any, index: Any = times) -> None:  # index: rerun time columns
            rec.send_columns(path, indexes=index, columns=columns)

        def scalars(path: str, values: npt.ArrayLike) -> None:
            values = np.asarray(values, dtype=float).reshape(T, -1)
            send(path, component_columns(rr.Scalars, np.full(T, values.shape[1]), scalars=values.ravel()))

        # The insect: body pose and joint transforms.
        send(
            "transforms/body",
            component_columns(
                rr.Transform3D,
                np.ones(T, int),
                translation=q[:, :3],
                quaternion=q[:, 3:7],
                parent_frame=[_ROOT_FRAME] * T,
                child_frame=[self.drawing.root_link] * T,
            ),
        )
        for name, qi in zip(self.drawing.joint_names, self.drawing.joint_q_indices, strict=True):
            send(f"transforms/joints/{name}", self.drawing.joint_columns(name, q[:, qi]))

        per_foot = np.full(T, n)
        send(
            "world/feet/actual", component_columns(rr.Points3D, per_foot, positions=d["foot_positions"].reshape(-1, 3))
        )
        send(
            "world/feet/desired",
            component_columns(rr.Points3D, per_foot, positions=d["desired_foot_positions"].reshape(-1, 3)),
        )
        send(
            "world/contact_forces",
            component_columns(
                rr.Arrows3D,
                per_foot,
                origins=d["foot_positions"].reshape(-1, 3),
                vectors=(d["contact_forces"] * self.force_scale).reshape(-1, 3),
            ),
        )
        polygons = d["support_polygon"]
        closed = [np.vstack([poly, poly[:1]]) for poly in polygons if len(poly)]
        send(
            "world/support_polygon",
            component_columns(
                rr.LineStrips3D,
                [1 if len(poly) else 0 for poly in polygons],
                strips=line_strips(closed, 3, rr.components.LineStrip3DBatch),
            ),
        )
        send("world/com_projection", component_columns(rr.Points3D, np.ones(T, int), positions=d["com_projection"]))

        # Slip markers: the sliding feet (an empty row when none slides), with their
        # velocity by backward differences (zero at a run's first sample).
        sliding, feet = d["sliding"], d["foot_positions"]
        previous_time, previous_feet = self._last_feet if self._last_feet is not None else (t[0], feet[0])
        steps = np.diff(t, prepend=previous_time)
        moved = feet - np.concatenate([previous_feet[None], feet[:-1]])
        velocity = np.divide(moved, steps[:, None, None], out=np.zeros_like(moved), where=steps[:, None, None] > 0.0)
        self._last_feet = (t[-1], feet[-1].copy())
        per_row = sliding.sum(axis=1)
        send("world/feet/sliding", component_columns(rr.Points3D, per_row, positions=feet[sliding]))
        send(
            "world/feet/slip_velocity",
            component_columns(rr.Arrows3D, per_row, origins=feet[sliding], vectors=velocity[sliding] * self.slip_scale),
        )
        # The push: an arrow from the body origin while it acts.
        push = d["push_force"]
        pushing = np.any(push != 0.0, axis=1)
        send(
            "world/push",
            component_columns(
                rr.Arrows3D, pushing.astype(int), origins=q[pushing, :3], vectors=push[pushing] * self.push_scale
            ),
        )

        # Foot traces (3D) and phase-plane trails (2D): rows at trace_update_rate.
        both = np.concatenate([d["foot_positions"], d["desired_foot_positions"]], axis=1)  # (T, 2n, 3)
        rows, trails = trail_rows(
            t, both, self._trace_state, self.trace_rate, self.trace_update_rate, self.trace_window
        )
        if len(rows):
            row_times: list[Any] | None = [time_column(t[rows])]
            for label, legs in (("actual", range(n)), ("desired", range(n, 2 * n))):
                strips = [trail[:, k] for trail in trails for k in legs]
                send(
                    f"world/feet/trace/{label}",
                    component_columns(
                        rr.LineStrips3D,
                        np.full(len(rows), n),
                        strips=line_strips(strips, 3, rr.components.LineStrip3DBatch),
                    ),
                    row_times,
                )
        plane = (
            np.concatenate([d["horizontal_foot_positions_body"], d["desired_horizontal_foot_positions_body"]], axis=1)
            * 1e3
        )  # (T, 2n) mm
        rows, trails = trail_rows(
            t, plane, self._phase_state, self.trace_rate, self.trace_update_rate, self.phase_plane_window
        )
        row_times = [time_column(t[rows])] if len(rows) else None
        for path, i, j in self._phase_planes():
            # 2D views point y down: plot -x_b so the neighbour's forward position points up.
            now = np.stack([plane[:, [i, j]], plane[:, [n + i, n + j]]], axis=1) * [1.0, -1.0]
            send(f"{path}/now", component_columns(rr.Points2D, np.full(T, 2), positions=now.reshape(-1, 2)))
            if row_times is not None:
                strips = []
                for trail in trails:
                    strips.append(trail[:, [i, j]] * [1.0, -1.0])
                    strips.append(trail[:, [n + i, n + j]] * [1.0, -1.0])
                send(
                    f"{path}/trace",
                    component_columns(
                        rr.LineStrips2D,
                        np.full(len(rows), 2),
                        strips=line_strips(strips, 2, rr.components.LineStrip2DBatch),
                    ),
                    row_times,
                )

        # Time series.
        scalars("plots/body/height", np.stack([d["body_height"], d["desired_body_height"]], axis=1) * 1e3)
        scalars("plots/body/euler", np.degrees(d["euler_zyx"]))
        joint_angles = np.degrees(q[:, self.drawing.joint_q_indices]).reshape(T, n, 3)
        for k, leg in enumerate(self.leg_names):
            scalars(
                f"plots/feet/forward/{leg}",
                np.stack(
                    [d["horizontal_foot_positions_body"][:, k], d["desired_horizontal_foot_positions_body"][:, k]],
                    axis=1,
                )
                * 1e3,
            )
            scalars(f"plots/joints/{leg}", joint_angles[:, k])
            scalars(f"plots/gait/{leg}", np.stack([d["in_contact"][:, k], d["in_stance"][:, k]], axis=1).astype(float))
        scalars("plots/cpg/phase", d["phases"])
        self._send_gait(t, d["in_contact"], d["in_stance"], signals or {})
        scalars("plots/slipping_feet", per_row)
        scalars("plots/push_force", np.linalg.norm(push, axis=1) * 1e3)
        self.samples_sent += T

    def _send_gait(
        self, t: np.ndarray, in_contact: np.ndarray, in_stance: np.ndarray, signals: Mapping[str, np.ndarray]
    ) -> None:
        """The gait diagram's state changes, the signals and their events, of samples at ``t``."""
        rr, rec = self._rr, self.rec
        states = gait_states(in_contact, in_stance)
        changed = changes(states, self._last_gait)
        self._last_gait = states[-1].copy()
        for k, leg in enumerate(self.leg_names):
            rows = np.flatnonzero(changed[:, k])
            if len(rows):
                rec.send_columns(
                    f"gait/{leg}",
                    indexes=[time_column(t[rows])],
                    columns=component_columns(
                        rr.StateChange, np.ones(len(rows), int), state=[GAIT_STATES[c] for c in states[rows, k]]
                    ),
                )
        for name, values in signals.items():
            rec.send_columns(
                f"plots/signals/{name}",
                indexes=[time_column(t)],
                columns=component_columns(rr.Scalars, np.full(len(t), self.n_feet), scalars=values.ravel()),
            )
            if name not in EVENT_SIGNALS:
                continue
            on = rises(values, self._last_flags.get(name))
            self._last_flags[name] = values[-1].copy()
            rows, legs = np.nonzero(on)
            if len(rows):
                rec.send_columns(
                    f"events/{name}",
                    indexes=[time_column(t[rows])],
                    columns=component_columns(
                        rr.TextLog,
                        np.ones(len(rows), int),
                        text=[f"{name} {self.leg_names[k]}" for k in legs],
                        level=["WARN"] * len(rows),
                    ),
                )


def _concatenated(parts: list[dict[str, Any]]) -> dict[str, Any]:
    """Arrays of consecutive samples, flush by flush, as one (lists, e.g. support polygons, joined)."""
    if not parts:
        return {}
    return {
        key: sum((part[key] for part in parts), [])
        if isinstance(first, list)
        else np.concatenate([p[key] for p in parts])
        for key, first in parts[0].items()
    }


def _config_dict(config: Any) -> dict[str, Any]:
    if config is None:
        return {}
    if hasattr(config, "to_dict"):
        config = config.to_dict()
    try:
        return json.loads(json.dumps(dict(config), default=_json_default))
    except (TypeError, ValueError) as error:
        raise InvalidInputError(f"the run configuration must be JSON-serialisable: {error}") from None


def _json_default(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return value.item()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"{type(value).__name__} is not JSON-serialisable")


def record_run(
    result: SimulationResult | Mapping[str, Any],
    robot: LeggedRobot,
    config: Any = None,
    *,
    terrain: Terrain | None = None,
    **recorder_options: Any,
) -> RerunRecorder:
    """Write a finished run (arrays with a leading time axis) to Rerun in one go.

    ``result`` has the :class:`Sample` fields as attributes or keys (``time``, ``q``,
    ``foot_positions``, ..., ``sliding``, ``push_force``; a ``SimulationResult`` works;
    fields it lacks take their defaults). ``config`` defaults to the result's ``config``.
    ``terrain`` (e.g. ``Simulation.ground``) is drawn as ``/world/ground``. The other
    options are those of :class:`RerunRecorder` (e.g. ``save_path=``). Returns the closed
    recorder.
    """
    if config is None:
        config = getattr(result, "config", None) if not isinstance(result, Mapping) else result.get("config")
    arrays = result_arrays(result)
    recorder = RerunRecorder(robot, config, terrain=terrain, **recorder_options)
    try:
        recorder._send(arrays)
    finally:
        recorder.close()
    return recorder


__all__ = [
    "APPLICATION_ID",
    "EVENT_SIGNALS",
    "FILE_CHUNK_SAMPLES",
    "RerunRecorder",
    "partial_recording_path",
    "record_run",
]

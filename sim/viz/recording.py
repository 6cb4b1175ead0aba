"""Recording runs to Rerun 0.41: a live stream while simulating, or a finished run at once.

:class:`RerunRecorder` buffers samples (:meth:`~RerunRecorder.append`, a few microseconds)
and sends them as columns (:meth:`~RerunRecorder.flush`, one ``send_columns`` per entity
for the whole buffer): per-step ``rr.log`` calls manage about 500 steps/s for a robot this
size, columns are 20-300 times faster. :func:`record_run` writes a finished run from its
arrays through the same code (one flush of every sample), so a streamed recording and a
recorded result hold the same data.

Entity layout (see ``docs/recording.md``; lengths in the 3D scene are metres, plots use
mm and degrees):

=========================================  =============================================
``/<robot>/**``                            the links, from the URDF loader (static)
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
``/plots/slipping_feet``                   number of sliding feet
``/plots/push_force``                      push magnitude (mN)
``/phase_planes/<kind>/<A>_<B>/trace``     LineStrips2D (actual, desired), Figs 4.12-4.17
``/phase_planes/<kind>/<A>_<B>/now``       Points2D (actual, desired)
``/config``                                the run configuration, TextDocument (static)
=========================================  =============================================
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time as _time
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from stickinsect.insect.errors import InvalidInputError

#: Name of the timeline every temporal entity is indexed by (a duration, seconds).
TIMELINE = "sim_time"
#: Application id of every recording.
APPLICATION_ID = "stickinsect"
#: Ipsilateral and contralateral leg pairs of the phase-plane diagrams (Figs 4.12-4.17).
IPSILATERAL_PAIRS: tuple[tuple[str, str], ...] = (("L1", "L2"), ("L2", "L3"))
CONTRALATERAL_PAIRS: tuple[tuple[str, str], ...] = (("L1", "R1"), ("L2", "R2"), ("L3", "R3"))
#: Arrow length (m) of a force of one body weight, by default: 10 mm.
ARROW_LENGTH_PER_BODY_WEIGHT = 0.010
#: Push arrow length per newton (m/N), by default: 10 mm per 10 mN.
PUSH_ARROW_LENGTH_PER_NEWTON = 1.0
#: Slip arrow length per foot speed (m per m/s = s), by default: the distance slid in 20 ms
#: (10 mm at 0.5 m/s).
SLIP_ARROW_SECONDS = 0.02
#: Default rectangle (m) and grid spacing (m) of the ground mesh: a 10 s walk at r = 1
#: covers about 0.25 m forward from x = 0.
GROUND_X_RANGE = (-0.05, 0.40)
GROUND_Y_RANGE = (-0.06, 0.06)
GROUND_RESOLUTION = 0.002
#: Leg colours (RGB), in leg order L1, L2, L3, R1, R2, R3; more legs cycle.
LEG_COLOURS = (
    (230, 80, 60),
    (240, 170, 40),
    (200, 200, 60),
    (60, 130, 230),
    (60, 200, 200),
    (150, 90, 220),
)
ACTUAL_COLOUR = (30, 120, 220)
DESIRED_COLOUR = (150, 150, 150)
SLIP_COLOUR = (255, 0, 200)
PUSH_COLOUR = (255, 120, 0)
#: Ground mesh colours at its lowest and highest vertex (linear in between).
GROUND_LOW_COLOUR = (120, 140, 110)
GROUND_HIGH_COLOUR = (210, 185, 140)

_ROOT_FRAME = "tf#/"  # the implicit frame of entity "/", the 3D view's origin


def _leg_colour(k: int) -> tuple[int, int, int]:
    return LEG_COLOURS[k % len(LEG_COLOURS)]


def _lighter(colour, amount: float = 0.55) -> tuple[int, int, int]:
    return tuple(int(c + (255 - c) * amount) for c in colour)


# --------------------------------------------------------------------------- samples
@dataclass
class Sample:
    """One recorded instant of a run. SI units, inertial frame unless named ``_body``.

    Only ``time`` and ``q`` are required. Fields left ``None`` are derived from the others
    where they can be (marked *derived*), else recorded as NaN / False.

    Attributes
    ----------
    time : float
        Simulated time (s).
    q : ndarray (nq,)
        Configuration: body position, quaternion (x, y, z, w), the leg joint angles.
    foot_positions : ndarray (N, 3)
        Feet in the world (*derived* from ``q`` by forward kinematics).
    desired_foot_positions : ndarray (N, 3)
        Desired feet in the world (*derived* from ``desired_foot_positions_body``).
    desired_foot_positions_body : ndarray (N, 3)
        Desired feet in body coordinates, relative to the body frame's origin (the
        convention of ``ModelTerms.foot_positions_body``); used when the world ones are
        not given.
    contact_forces : ndarray (N, 3)
        Ground's force on each foot (N).
    in_contact, in_stance : ndarray (N,) of bool
        Foot on the ground; CPG says stance.
    phases : ndarray (N,)
        Period-2 CPG phases in [0, 2).
    body_height : float
        Body height (m) (*derived*: ``q[2]``).
    euler_zyx : ndarray (3,)
        Yaw, pitch, roll (rad) of (A.1) (*derived* from the quaternion).
    desired_body_height : float
        H_B (m).
    horizontal_foot_positions_body : ndarray (N,)
        Forward foot position relative to its attachment point, body axes (m)
        (*derived* from the feet and ``q``).
    desired_horizontal_foot_positions_body : ndarray (N,)
        The desired ones (*derived* from the desired feet).
    support_polygon : ndarray (k, 3)
        Convex hull of the grounded feet, k = 0..N vertices in order (*derived* from the
        feet and ``in_contact``).
    com_projection : ndarray (3,)
        Centre of mass on the ground, z = 0 (*derived* from ``q``).
    sliding : ndarray (N,) of bool
        Foot sliding on the ground (finite friction); default: none.
    push_force : ndarray (3,)
        External push on the body (N), inertial frame, acting at the body frame's
        origin; default: zero (no push).
    """

    time: float
    q: np.ndarray
    foot_positions: np.ndarray | None = None
    desired_foot_positions: np.ndarray | None = None
    desired_foot_positions_body: np.ndarray | None = None
    contact_forces: np.ndarray | None = None
    in_contact: np.ndarray | None = None
    in_stance: np.ndarray | None = None
    phases: np.ndarray | None = None
    body_height: float | None = None
    euler_zyx: np.ndarray | None = None
    desired_body_height: float | None = None
    horizontal_foot_positions_body: np.ndarray | None = None
    desired_horizontal_foot_positions_body: np.ndarray | None = None
    support_polygon: np.ndarray | None = None
    com_projection: np.ndarray | None = None
    sliding: np.ndarray | None = None
    push_force: np.ndarray | None = None


SAMPLE_FIELDS: tuple[str, ...] = tuple(f.name for f in fields(Sample))
_BOOL_FIELDS = ("in_contact", "in_stance", "sliding")
_ALIASES = {"times": "time", "t": "time"}


# --------------------------------------------------------------------------- geometry helpers
def quaternion_matrices(quaternions_xyzw: np.ndarray) -> np.ndarray:
    """Rotation matrices (T, 3, 3) of unit quaternions (T, 4) in (x, y, z, w) order."""
    x, y, z, w = np.moveaxis(np.asarray(quaternions_xyzw, dtype=float), -1, 0)
    R = np.empty(x.shape + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - z * w)
    R[..., 0, 2] = 2 * (x * z + y * w)
    R[..., 1, 0] = 2 * (x * y + z * w)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - x * w)
    R[..., 2, 0] = 2 * (x * z - y * w)
    R[..., 2, 1] = 2 * (y * z + x * w)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def _euler_zyx(R: np.ndarray) -> np.ndarray:
    yaw = np.arctan2(R[:, 1, 0], R[:, 0, 0])
    pitch = -np.arcsin(np.clip(R[:, 2, 0], -1.0, 1.0))
    roll = np.arctan2(R[:, 2, 1], R[:, 2, 2])
    return np.stack([yaw, pitch, roll], axis=1)


def support_polygon(foot_positions: np.ndarray, in_contact: np.ndarray) -> np.ndarray:
    """Convex hull (counter-clockwise, in the x-y plane) of the grounded feet, (k, 3).

    Collinear and repeated points are dropped; one or two grounded feet give a point or a
    segment, none an empty (0, 3) array.
    """
    points = np.asarray(foot_positions, dtype=float)[np.asarray(in_contact, dtype=bool)]
    if len(points) < 3:
        return points.copy()
    order = np.lexsort((points[:, 1], points[:, 0]))
    pts = points[order]

    def cross(o, a, b) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[np.ndarray] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0.0:
            lower.pop()
        lower.append(p)
    upper: list[np.ndarray] = []
    for p in pts[::-1]:
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0.0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def _strips(strips: Sequence[np.ndarray], dim: int, batch_type):
    """Line strips as one Arrow list array (much faster than rerun's per-strip conversion)."""
    import pyarrow as pa

    lengths = np.fromiter((len(s) for s in strips), dtype=np.int32, count=len(strips))
    offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int32)
    flat = np.concatenate([np.asarray(s, dtype=np.float32).reshape(-1) for s in strips]) if strips else np.empty(0, np.float32)
    datatype = batch_type._ARROW_DATATYPE
    inner = pa.FixedSizeListArray.from_arrays(pa.array(flat, type=pa.float32()), type=datatype.value_type)
    return pa.ListArray.from_arrays(pa.array(offsets, type=pa.int32()), inner, type=datatype)


class _Column:
    """A ready Arrow column for ``send_columns`` (duck-types ``rr.ComponentColumn``)."""

    __slots__ = ("descriptor", "array")

    def __init__(self, descriptor, array) -> None:
        self.descriptor, self.array = descriptor, array

    def component_descriptor(self):
        return self.descriptor

    def as_arrow_array(self):
        return self.array


_DESCRIPTORS: dict[tuple[str, str], tuple[Any, Any]] = {}


def _to_arrow(value, datatype):
    import pyarrow as pa

    if isinstance(value, pa.Array):
        return value
    if pa.types.is_string(datatype):
        return pa.array(list(value), type=datatype)
    if pa.types.is_fixed_size_list(datatype):
        flat = np.ascontiguousarray(value, dtype=np.float32).reshape(-1)
        return pa.FixedSizeListArray.from_arrays(pa.array(flat, type=pa.float32()), type=datatype)
    if pa.types.is_floating(datatype):
        return pa.array(np.ascontiguousarray(value, dtype=np.float64 if datatype == pa.float64() else np.float32).reshape(-1), type=datatype)
    raise TypeError(f"no fast conversion to {datatype}")


def _columns(archetype, lengths, **values) -> list:
    """``archetype.columns(**values).partition(lengths)``, 5-10 times faster.

    Rerun's converters cost ~0.1-0.2 ms a call in Python; here the Arrow arrays are built
    straight from numpy. The descriptors and Arrow types come from one call of the
    archetype's own ``columns()`` (cached), so the data are exactly what it would send.
    """
    import pyarrow as pa

    lengths = np.asarray(lengths, dtype=np.int32)
    offsets = pa.array(np.concatenate([[0], np.cumsum(lengths, dtype=np.int32)]).astype(np.int32), type=pa.int32())
    name = archetype.__name__
    missing = [key for key in values if (name, key) not in _DESCRIPTORS]
    if missing:
        for column in archetype.columns(**{key: values[key] for key in missing}):
            key = column.descriptor.component.split(":")[-1]
            _DESCRIPTORS[(name, key)] = (column.descriptor, column.component_batch.as_arrow_array().type)
    columns = []
    for key, value in values.items():
        descriptor, datatype = _DESCRIPTORS[(name, key)]
        columns.append(_Column(descriptor, pa.ListArray.from_arrays(offsets, _to_arrow(value, datatype))))
    return columns


def _seconds_to_timedelta(times: np.ndarray) -> np.ndarray:
    return np.round(np.asarray(times, dtype=float) * 1e9).astype(np.int64).astype("timedelta64[ns]")


# --------------------------------------------------------------------------- trails
class _TrailState:
    """What a trail needs from earlier flushes: its last vertices and bins."""

    def __init__(self) -> None:
        self.vertex_times = np.empty(0)
        self.vertex_values: np.ndarray | None = None
        self.last_vertex_bin = -(2**62)
        self.last_row_bin = -(2**62)


def _trail(times, values, state: _TrailState, vertex_rate: float, row_rate: float, window: float):
    """Rows of a trail: (row sample indices, list of (n_i, ...) vertex arrays).

    A sample is a trail vertex when it is the first in its ``1/vertex_rate`` bin of time,
    and starts a row when it is the first in its ``1/row_rate`` bin. A row's trail holds
    the vertices in ``(t - window, t]`` and ends at the row's own sample. ``state`` carries
    the vertices over to the next call, so a run sent in chunks gives the same rows as the
    whole run sent at once.
    """
    vertex_bins = np.floor(times * vertex_rate + 1e-9).astype(np.int64)
    row_bins = np.floor(times * row_rate + 1e-9).astype(np.int64)
    is_vertex = np.diff(vertex_bins, prepend=state.last_vertex_bin) != 0
    is_row = np.diff(row_bins, prepend=state.last_row_bin) != 0
    if state.vertex_values is None:
        state.vertex_values = np.empty((0,) + values.shape[1:])
    all_times = np.concatenate([state.vertex_times, times[is_vertex]])
    all_values = np.concatenate([state.vertex_values, values[is_vertex]])
    n_history = len(state.vertex_times)
    vertex_count = n_history + np.cumsum(is_vertex)
    rows = np.flatnonzero(is_row)
    trails = []
    for i in rows:
        hi = vertex_count[i]
        lo = np.searchsorted(all_times[:hi], times[i] - window, side="right") if math.isfinite(window) else 0
        trail = all_values[lo:hi]
        if not is_vertex[i]:
            trail = np.concatenate([trail, values[i : i + 1]])
        trails.append(trail)
    keep = all_times > times[-1] - window if math.isfinite(window) else slice(None)
    state.vertex_times = all_times[keep]
    state.vertex_values = all_values[keep]
    state.last_vertex_bin = int(vertex_bins[-1])
    state.last_row_bin = int(row_bins[-1])
    return rows, trails


# --------------------------------------------------------------------------- the recorder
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
        Write an ``.rrd`` file.
    spawn : bool
        Start a local viewer (``rerun`` binary) and stream to it.
    connect_url : str, optional
        Stream to a running viewer or server over gRPC, e.g.
        ``"rerun+http://127.0.0.1:9876/proxy"``.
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
    terrain : sim.ground.Terrain, optional
        The ground (e.g. ``Simulation.ground``): drawn once, statically, as the mesh
        ``/world/ground`` over ``ground_x_range`` x ``ground_y_range`` (m) with grid lines at
        most ``ground_resolution`` (m) apart (:meth:`sim.ground.Terrain.mesh`). None: no
        ground mesh (the 3D view's line grid at z = 0 only).

    At least one output must be chosen, else :class:`InvalidInputError`.
    """

    def __init__(
        self,
        robot,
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
        terrain=None,
        ground_x_range: tuple[float, float] = GROUND_X_RANGE,
        ground_y_range: tuple[float, float] = GROUND_Y_RANGE,
        ground_resolution: float = GROUND_RESOLUTION,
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
            _ground_mesh(terrain, ground_x_range, ground_y_range, ground_resolution) if terrain is not None else None
        )
        self.save_path = Path(save_path) if save_path is not None else None
        self.web_url: str | None = None
        self._model_setup()

        self.rec = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id)
        blueprint = default_blueprint(robot.leg_names, _urdf_robot_name(robot.urdf_path)) if send_blueprint else None
        sinks = []
        if self.save_path is not None:
            self.save_path.parent.mkdir(parents=True, exist_ok=True)
            sinks.append(rr.FileSink(str(self.save_path)))
        if spawn:
            rr.spawn(port=grpc_port, connect=False)
            sinks.append(rr.GrpcSink(f"rerun+http://127.0.0.1:{grpc_port}/proxy"))
        if connect_url:
            sinks.append(rr.GrpcSink(connect_url))
        server = None
        if serve_web:
            server = rr.GrpcServerSink(port=grpc_port)
            sinks.append(server)
        self.rec.set_sinks(*sinks, default_blueprint=blueprint)
        if server is not None:
            uri = server.uri.replace("0.0.0.0", "127.0.0.1")  # the sink binds all interfaces
            rr.serve_web_viewer(web_port=web_port, open_browser=False, connect_to=uri)
            self.web_url = f"http://127.0.0.1:{web_port}/?url={uri}"
        if recording_name:
            self.rec.send_recording_name(recording_name)
        self._log_static()

        self._buffer: list[Sample] = []
        self._trace_state = _TrailState()
        self._phase_state = _TrailState()
        self._last_feet: tuple[float, np.ndarray] | None = None  # (time, feet) of the last sample sent
        self._closed = False
        self.samples_sent = 0

    # ------------------------------------------------------------------ set-up
    def _model_setup(self) -> None:
        robot = self.robot
        model = robot.model
        self.leg_names = tuple(robot.leg_names)
        self.n_feet = robot.n_feet
        self._com_data = model.createData()
        # The leg joints: names (as in the URDF) and configuration indices, in leg order.
        self.joint_names: list[str] = []
        self.joint_q_indices: list[int] = []
        self.leg_joint_names: list[list[str]] = []
        attachment_x = []
        for leg in range(self.n_feet):
            names = []
            for idx_v in robot.leg_velocity_indices[leg]:
                joint_id = next(j for j in range(1, model.njoints) if model.joints[j].idx_v == idx_v)
                names.append(model.names[joint_id])
                self.joint_names.append(model.names[joint_id])
                self.joint_q_indices.append(int(model.joints[joint_id].idx_q))
            first = next(j for j in range(1, model.njoints) if model.names[j] == names[0])
            attachment_x.append(float(model.jointPlacements[first].translation[0]))
            self.leg_joint_names.append(names)
        self.attachment_x = np.array(attachment_x)

    def _log_static(self) -> None:
        rr, rec = self._rr, self.rec
        config_json = json.dumps(self.config, indent=2, sort_keys=True, default=_json_default)
        rec.send_property("run_config", rr.AnyValues(json=config_json))
        rec.log(
            "config",
            rr.TextDocument(f"# Run configuration\n\n```json\n{config_json}\n```\n", media_type="text/markdown"),
            static=True,
        )
        rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        urdf_path = Path(self.robot.urdf_path)
        rec.log_file_from_path(urdf_path, static=True)
        self._urdf = rr.urdf.UrdfTree.from_file_path(urdf_path)
        self._urdf_joints = {}
        for name in self.joint_names:
            joint = self._urdf.get_joint_by_name(name)
            if joint is None:
                raise InvalidInputError(f"joint {name!r} of the Pinocchio model is not in {str(urdf_path)!r}")
            self._urdf_joints[name] = joint
        self.root_link = self._urdf.root_link().name

        legs = self.leg_names
        colours = [_leg_colour(k) for k in range(self.n_feet)]
        rec.log("world/feet/actual", rr.Points3D.from_fields(colors=colours, radii=0.0006, labels=list(legs)), static=True)
        rec.log("world/feet/desired", rr.Points3D.from_fields(colors=[_lighter(c) for c in colours], radii=0.0004), static=True)
        rec.log("world/feet/trace/actual", rr.LineStrips3D.from_fields(colors=colours, radii=0.00015), static=True)
        rec.log(
            "world/feet/trace/desired",
            rr.LineStrips3D.from_fields(colors=[_lighter(c) for c in colours], radii=0.0001),
            static=True,
        )
        rec.log("world/contact_forces", rr.Arrows3D.from_fields(colors=colours, radii=0.0002), static=True)
        rec.log("world/support_polygon", rr.LineStrips3D.from_fields(colors=[(40, 180, 80)], radii=0.0002), static=True)
        rec.log("world/com_projection", rr.Points3D.from_fields(colors=[(240, 40, 40)], radii=0.0008), static=True)
        rec.log("world/feet/sliding", rr.Points3D.from_fields(colors=[SLIP_COLOUR], radii=0.0010), static=True)
        rec.log("world/feet/slip_velocity", rr.Arrows3D.from_fields(colors=[SLIP_COLOUR], radii=0.00015), static=True)
        push_label = f"push ({self.push_scale * 10.0:g} mm per 10 mN)"  # 10 mN * push_scale m/N, in mm
        rec.log("world/push", rr.Arrows3D.from_fields(colors=[PUSH_COLOUR], radii=0.0004, labels=[push_label]), static=True)
        if self.ground_mesh is not None:
            vertices, triangles, normals, colours = self.ground_mesh
            rec.log(
                "world/ground",
                rr.Mesh3D(vertex_positions=vertices, triangle_indices=triangles, vertex_normals=normals, vertex_colors=colours),
                static=True,
            )

        series = rr.SeriesLines
        rec.log("plots/body/height", series(names=["height (mm)", "desired (mm)"], colors=[ACTUAL_COLOUR, DESIRED_COLOUR]), static=True)
        rec.log(
            "plots/body/euler",
            series(names=["yaw (deg)", "pitch (deg)", "roll (deg)"], colors=[(220, 60, 60), (60, 170, 60), (60, 90, 220)]),
            static=True,
        )
        for k, leg in enumerate(legs):
            colour = _leg_colour(k)
            rec.log(
                f"plots/feet/forward/{leg}",
                series(names=[f"{leg} actual (mm)", f"{leg} desired (mm)"], colors=[colour, DESIRED_COLOUR], widths=[2.0, 1.0]),
                static=True,
            )
            rec.log(
                f"plots/joints/{leg}",
                series(names=[f"{n} (deg)" for n in self.leg_joint_names[k]], colors=[(220, 60, 60), (60, 170, 60), (60, 90, 220)]),
                static=True,
            )
            rec.log(
                f"plots/gait/{leg}",
                series(names=[f"{leg} in contact", f"{leg} in stance"], colors=[colour, DESIRED_COLOUR]),
                static=True,
            )
        rec.log("plots/cpg/phase", series(names=list(legs), colors=colours), static=True)
        rec.log("plots/slipping_feet", series(names=["sliding feet"], colors=[SLIP_COLOUR]), static=True)
        rec.log("plots/push_force", series(names=["push (mN)"], colors=[PUSH_COLOUR]), static=True)
        for path, _, _ in self._phase_pairs():
            rec.log(f"{path}/trace", rr.LineStrips2D.from_fields(colors=[ACTUAL_COLOUR, DESIRED_COLOUR], radii=0.05), static=True)
            rec.log(
                f"{path}/now",
                rr.Points2D.from_fields(colors=[ACTUAL_COLOUR, DESIRED_COLOUR], radii=0.3, labels=["actual", "desired"]),
                static=True,
            )

    def _joint_columns(self, name: str, angles: np.ndarray) -> list:
        """Transform3D columns of one URDF joint at the given angles (the URDF helper's maths)."""
        joint = self._urdf_joints[name]
        inner = getattr(joint, "_inner", None)
        if inner is None or not hasattr(inner, "compute_transform_columns"):
            return joint.compute_transform_columns(angles.tolist(), clamp=False)
        result = inner.compute_transform_columns(angles.tolist(), clamp=False)
        T = len(angles)
        return _columns(
            self._rr.Transform3D, np.ones(T, int),
            translation=np.asarray(result["translations"], dtype=float),
            quaternion=np.asarray(result["quaternions_xyzw"], dtype=float),
            parent_frame=[result["parent_frame"]] * T, child_frame=[result["child_frame"]] * T,
        )

    def _phase_pairs(self):
        """(entity path, leg index a, leg index b) of every phase-plane diagram."""
        index = {name: k for k, name in enumerate(self.leg_names)}
        pairs = []
        for kind, table in (("ipsilateral", IPSILATERAL_PAIRS), ("contralateral", CONTRALATERAL_PAIRS)):
            for a, b in table:
                if a in index and b in index:
                    pairs.append((f"phase_planes/{kind}/{a}_{b}", index[a], index[b]))
        return pairs

    # ------------------------------------------------------------------ streaming
    def append(self, sample: Sample | None = None, /, **values) -> None:
        """Buffer one sample: a :class:`Sample`, or its fields as keyword arguments.

        Arrays are copied, so the caller may reuse its buffers. Nothing is checked or sent
        until :meth:`flush`.
        """
        if self._closed:
            raise InvalidInputError("append() on a closed RerunRecorder")
        if sample is None:
            try:
                sample = Sample(**{key: (np.array(value) if isinstance(value, np.ndarray) else value) for key, value in values.items()})
            except TypeError as error:
                raise InvalidInputError(f"bad sample fields {sorted(values)}: {error}; fields are {SAMPLE_FIELDS}") from None
        elif values:
            raise InvalidInputError("give a Sample or keyword fields, not both")
        self._buffer.append(sample)

    def flush(self) -> None:
        """Send every buffered sample, as one column per entity."""
        if not self._buffer:
            return
        samples, self._buffer = self._buffer, []
        self._send(_stack_samples(samples, self.n_feet))

    def close(self) -> None:
        """Flush, and finish the outputs (the ``.rrd`` file is complete afterwards)."""
        if self._closed:
            return
        self.flush()
        self.rec.flush()
        self.rec.disconnect()
        self._closed = True

    def __enter__(self) -> "RerunRecorder":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # ------------------------------------------------------------------ arrays -> columns
    def _derive(self, a: dict[str, Any]) -> dict[str, Any]:
        """Check the arrays' shapes and fill in what can be derived."""
        import pinocchio as pin

        n, robot = self.n_feet, self.robot
        t = np.asarray(a["time"], dtype=float).reshape(-1)
        T = len(t)
        if T == 0:
            raise InvalidInputError("no samples to record")
        if np.any(np.diff(t) < 0) or not np.all(np.isfinite(t)):
            raise InvalidInputError("sample times must be finite and non-decreasing")
        q = _shaped(a.get("q"), (T, robot.nq), "q")
        if q is None:
            raise InvalidInputError("samples need q")
        R = quaternion_matrices(q[:, 3:7])
        p = q[:, :3]

        feet = _shaped(a.get("foot_positions"), (T, n, 3), "foot_positions")
        if feet is None:
            feet = np.array([robot.foot_positions(qi) for qi in q])
        desired = _shaped(a.get("desired_foot_positions"), (T, n, 3), "desired_foot_positions")
        if desired is None:
            body = _shaped(a.get("desired_foot_positions_body"), (T, n, 3), "desired_foot_positions_body")
            desired = p[:, None, :] + np.einsum("tij,tkj->tki", R, body) if body is not None else np.full((T, n, 3), np.nan)
        forces = _shaped(a.get("contact_forces"), (T, n, 3), "contact_forces")
        forces = np.zeros((T, n, 3)) if forces is None else forces
        in_contact = _shaped(a.get("in_contact"), (T, n), "in_contact", bool)
        in_contact = np.zeros((T, n), bool) if in_contact is None else in_contact
        in_stance = _shaped(a.get("in_stance"), (T, n), "in_stance", bool)
        in_stance = np.zeros((T, n), bool) if in_stance is None else in_stance
        phases = _shaped(a.get("phases"), (T, n), "phases")
        phases = np.full((T, n), np.nan) if phases is None else phases
        height = _shaped(a.get("body_height"), (T,), "body_height")
        height = p[:, 2].copy() if height is None else height
        euler = _shaped(a.get("euler_zyx"), (T, 3), "euler_zyx")
        euler = _euler_zyx(R) if euler is None else euler
        desired_height = _shaped(a.get("desired_body_height"), (T,), "desired_body_height")
        desired_height = np.full(T, np.nan) if desired_height is None else desired_height

        def forward(world):
            body = np.einsum("tji,tkj->tki", R, world - p[:, None, :])
            return body[:, :, 0] - self.attachment_x

        horizontal = _shaped(a.get("horizontal_foot_positions_body"), (T, n), "horizontal_foot_positions_body")
        horizontal = forward(feet) if horizontal is None else horizontal
        desired_horizontal = _shaped(
            a.get("desired_horizontal_foot_positions_body"), (T, n), "desired_horizontal_foot_positions_body"
        )
        desired_horizontal = forward(desired) if desired_horizontal is None else desired_horizontal

        polygons = a.get("support_polygon")
        if polygons is None:
            polygons = [support_polygon(feet[i], in_contact[i]) for i in range(T)]
        else:
            if isinstance(polygons, np.ndarray) and polygons.ndim == 3:  # (T, N, 3), NaN-padded
                polygons = [poly[np.all(np.isfinite(poly), axis=1)] for poly in polygons]
            if len(polygons) != T:
                raise InvalidInputError(f"support_polygon has {len(polygons)} entries for {T} samples")
            polygons = [np.asarray(poly, dtype=float).reshape(-1, 3) for poly in polygons]
        com = _shaped(a.get("com_projection"), (T, 3), "com_projection")
        if com is None:
            com = np.array([pin.centerOfMass(robot.model, self._com_data, qi, False) for qi in q])
            com[:, 2] = 0.0
        sliding = _shaped(a.get("sliding"), (T, n), "sliding", bool)
        sliding = np.zeros((T, n), bool) if sliding is None else sliding
        push = _shaped(a.get("push_force"), (T, 3), "push_force")
        push = np.zeros((T, 3)) if push is None else push
        return {
            "time": t, "q": q, "feet": feet, "desired": desired, "forces": forces,
            "in_contact": in_contact, "in_stance": in_stance, "phases": phases, "height": height,
            "euler": euler, "desired_height": desired_height, "horizontal": horizontal,
            "desired_horizontal": desired_horizontal, "polygons": polygons, "com": com,
            "sliding": sliding, "push": push,
        }

    def _send(self, arrays: dict[str, Any]) -> None:
        """Send derived arrays of consecutive samples as columns (the one sending path)."""
        rr, rec = self._rr, self.rec
        d = self._derive(arrays)
        t, q, n = d["time"], d["q"], self.n_feet
        T = len(t)
        times = [rr.TimeColumn(TIMELINE, duration=_seconds_to_timedelta(t))]

        def send(path, columns, index=times):
            rec.send_columns(path, indexes=index, columns=columns)

        def scalars(path, values):
            values = np.asarray(values, dtype=float).reshape(T, -1)
            send(path, _columns(rr.Scalars, np.full(T, values.shape[1]), scalars=values.ravel()))

        # The insect: body pose and joint transforms.
        send(
            "transforms/body",
            _columns(
                rr.Transform3D, np.ones(T, int), translation=q[:, :3], quaternion=q[:, 3:7],
                parent_frame=[_ROOT_FRAME] * T, child_frame=[self.root_link] * T,
            ),
        )
        for name, qi in zip(self.joint_names, self.joint_q_indices):
            send(f"transforms/joints/{name}", self._joint_columns(name, q[:, qi]))

        per_foot = np.full(T, n)
        send("world/feet/actual", _columns(rr.Points3D, per_foot, positions=d["feet"].reshape(-1, 3)))
        send("world/feet/desired", _columns(rr.Points3D, per_foot, positions=d["desired"].reshape(-1, 3)))
        send(
            "world/contact_forces",
            _columns(
                rr.Arrows3D, per_foot, origins=d["feet"].reshape(-1, 3), vectors=(d["forces"] * self.force_scale).reshape(-1, 3)
            ),
        )
        polygons = d["polygons"]
        closed = [np.vstack([poly, poly[:1]]) for poly in polygons if len(poly)]
        send(
            "world/support_polygon",
            _columns(rr.LineStrips3D, [1 if len(poly) else 0 for poly in polygons], strips=_strips(closed, 3, rr.components.LineStrip3DBatch)),
        )
        send("world/com_projection", _columns(rr.Points3D, np.ones(T, int), positions=d["com"]))

        # Slip markers: the sliding feet (an empty row when none slides), with their
        # velocity by backward differences (zero at a run's first sample).
        sliding, feet = d["sliding"], d["feet"]
        previous_time, previous_feet = self._last_feet if self._last_feet is not None else (t[0], feet[0])
        steps = np.diff(t, prepend=previous_time)
        moved = feet - np.concatenate([previous_feet[None], feet[:-1]])
        velocity = np.divide(moved, steps[:, None, None], out=np.zeros_like(moved), where=steps[:, None, None] > 0.0)
        self._last_feet = (t[-1], feet[-1].copy())
        per_row = sliding.sum(axis=1)
        send("world/feet/sliding", _columns(rr.Points3D, per_row, positions=feet[sliding]))
        send(
            "world/feet/slip_velocity",
            _columns(rr.Arrows3D, per_row, origins=feet[sliding], vectors=velocity[sliding] * self.slip_scale),
        )
        # The push: an arrow from the body origin while it acts.
        push = d["push"]
        pushing = np.any(push != 0.0, axis=1)
        send(
            "world/push",
            _columns(rr.Arrows3D, pushing.astype(int), origins=q[pushing, :3], vectors=push[pushing] * self.push_scale),
        )

        # Foot traces (3D) and phase-plane trails (2D): rows at trace_update_rate.
        both = np.concatenate([d["feet"], d["desired"]], axis=1)  # (T, 2n, 3)
        rows, trails = _trail(t, both, self._trace_state, self.trace_rate, self.trace_update_rate, self.trace_window)
        if len(rows):
            row_times = [rr.TimeColumn(TIMELINE, duration=_seconds_to_timedelta(t[rows]))]
            for label, legs in (("actual", range(n)), ("desired", range(n, 2 * n))):
                strips = [trail[:, k] for trail in trails for k in legs]
                send(f"world/feet/trace/{label}", _columns(rr.LineStrips3D, np.full(len(rows), n), strips=_strips(strips, 3, rr.components.LineStrip3DBatch)), row_times)
        plane = np.concatenate([d["horizontal"], d["desired_horizontal"]], axis=1) * 1e3  # (T, 2n) mm
        rows, trails = _trail(t, plane, self._phase_state, self.trace_rate, self.trace_update_rate, self.phase_plane_window)
        row_times = [rr.TimeColumn(TIMELINE, duration=_seconds_to_timedelta(t[rows]))] if len(rows) else None
        for path, i, j in self._phase_pairs():
            # 2D views point y down: plot -x_b so the neighbour's forward position points up.
            now = np.stack([plane[:, [i, j]], plane[:, [n + i, n + j]]], axis=1) * [1.0, -1.0]
            send(f"{path}/now", _columns(rr.Points2D, np.full(T, 2), positions=now.reshape(-1, 2)))
            if row_times is not None:
                strips = []
                for trail in trails:
                    strips.append(trail[:, [i, j]] * [1.0, -1.0])
                    strips.append(trail[:, [n + i, n + j]] * [1.0, -1.0])
                send(f"{path}/trace", _columns(rr.LineStrips2D, np.full(len(rows), 2), strips=_strips(strips, 2, rr.components.LineStrip2DBatch)), row_times)

        # Time series.
        scalars("plots/body/height", np.stack([d["height"], d["desired_height"]], axis=1) * 1e3)
        scalars("plots/body/euler", np.degrees(d["euler"]))
        joint_angles = np.degrees(q[:, self.joint_q_indices]).reshape(T, n, 3)
        for k, leg in enumerate(self.leg_names):
            scalars(f"plots/feet/forward/{leg}", np.stack([d["horizontal"][:, k], d["desired_horizontal"][:, k]], axis=1) * 1e3)
            scalars(f"plots/joints/{leg}", joint_angles[:, k])
            scalars(f"plots/gait/{leg}", np.stack([d["in_contact"][:, k], d["in_stance"][:, k]], axis=1).astype(float))
        scalars("plots/cpg/phase", d["phases"])
        scalars("plots/slipping_feet", per_row)
        scalars("plots/push_force", np.linalg.norm(push, axis=1) * 1e3)
        self.samples_sent += T


def _urdf_robot_name(path) -> str:
    import rerun as rr

    return rr.urdf.UrdfTree.from_file_path(Path(path)).name


def _ground_mesh(terrain, x_range, y_range, resolution):
    """The terrain's display mesh: vertices (V, 3), triangles (T, 3), vertex normals, and
    vertex colours (V, 3) from low to high ground.

    A height field that raises outside its grid is meshed over the part of the
    rectangle it covers.
    """
    from stickinsect.sim.physics import HeightField

    if isinstance(terrain, HeightField) and terrain.outside == "raise":
        far = terrain.origin + (np.array(terrain.grid.shape[::-1]) - 1) * terrain.spacing
        x_range = (max(x_range[0], terrain.origin[0]), min(x_range[1], far[0]))
        y_range = (max(y_range[0], terrain.origin[1]), min(y_range[1], far[1]))
    vertices, triangles = terrain.mesh(x_range, y_range, resolution)
    normals = terrain.normals(vertices)
    z = vertices[:, 2]
    span = float(z.max() - z.min())
    fraction = (z - z.min()) / span if span > 0.0 else np.zeros_like(z)
    low, high = np.array(GROUND_LOW_COLOUR, float), np.array(GROUND_HIGH_COLOUR, float)
    colours = np.round(low + fraction[:, None] * (high - low)).astype(np.uint8)
    return vertices, triangles.astype(np.uint32), normals, colours


def _shaped(value, shape, name, dtype=float):
    if value is None:
        return None
    array = np.asarray(value, dtype=dtype)
    if array.size != math.prod(shape):
        raise InvalidInputError(f"{name} must have shape {shape}, got {array.shape}")
    return array.reshape(shape)


def _stack_samples(samples: Sequence[Sample], n_feet: int) -> dict[str, Any]:
    """Per-field arrays (leading time axis) of a list of samples; None where all are None."""
    arrays: dict[str, Any] = {}
    for name in SAMPLE_FIELDS:
        values = [getattr(s, name) for s in samples]
        present = [v is not None for v in values]
        if not any(present):
            continue
        if name == "support_polygon":
            if not all(present):
                raise InvalidInputError("support_polygon must be given in every sample or in none")
            arrays[name] = [np.asarray(v, dtype=float).reshape(-1, 3) for v in values]
            continue
        if not all(present):
            raise InvalidInputError(f"{name} must be given in every sample or in none")
        try:
            arrays[name] = np.array(values, dtype=bool if name in _BOOL_FIELDS else float)
        except ValueError as error:
            raise InvalidInputError(f"{name} has inconsistent shapes across samples: {error}") from None
    return arrays


def _config_dict(config) -> dict[str, Any]:
    if config is None:
        return {}
    if hasattr(config, "to_dict"):
        config = config.to_dict()
    try:
        return json.loads(json.dumps(dict(config), default=_json_default))
    except (TypeError, ValueError) as error:
        raise InvalidInputError(f"the run configuration must be JSON-serialisable: {error}") from None


def _json_default(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return value.item()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"{type(value).__name__} is not JSON-serialisable")


# --------------------------------------------------------------------------- whole runs
def result_arrays(result) -> dict[str, Any]:
    """The :class:`Sample` fields of a result (object attributes or a mapping) as arrays."""
    get = result.get if isinstance(result, Mapping) else (lambda key, default=None: getattr(result, key, default))
    arrays: dict[str, Any] = {}
    for name in SAMPLE_FIELDS:
        value = get(name, None)
        if value is not None:
            arrays[name] = value
    for alias, name in _ALIASES.items():
        if name not in arrays and get(alias, None) is not None:
            arrays[name] = get(alias)
    if "time" not in arrays or "q" not in arrays:
        raise InvalidInputError("a result needs at least the arrays time and q")
    # A quantity constant over the run (a SimulationResult's desired_body_height) holds
    # for every sample.
    samples = len(arrays["time"])
    for name, value in arrays.items():
        if np.ndim(value) == 0:
            arrays[name] = np.full(samples, value)
    return arrays


def record_run(result, robot, config=None, *, terrain=None, **recorder_options) -> RerunRecorder:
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


# --------------------------------------------------------------------------- blueprint
def default_blueprint(
    leg_names: Sequence[str] = ("L1", "L2", "L3", "R1", "R2", "R3"), robot_name: str = "stick_insect"
):
    """The default layout: 3D view and phase planes left, tabs of time series right
    (body, feet, legs, gait, slip and push, configuration)."""
    import rerun.blueprint as rrb

    legs = list(leg_names)
    view3d = rrb.Spatial3DView(
        name="Insect",
        origin="/",
        contents=["+ /world/**", "+ /transforms/**", "+ /tf_static", f"+ /{robot_name}/**"],
        line_grid=rrb.LineGrid3D(visible=True, spacing=0.01),
    )

    def plane(kind, a, b):
        return rrb.Spatial2DView(
            name=f"{a} vs {b}",
            origin=f"/phase_planes/{kind}/{a}_{b}",
            visual_bounds=rrb.VisualBounds2D(x_range=[-8.0, 8.0], y_range=[-8.0, 8.0]),
        )

    ipsi = [plane("ipsilateral", a, b) for a, b in IPSILATERAL_PAIRS if a in legs and b in legs]
    contra = [plane("contralateral", a, b) for a, b in CONTRALATERAL_PAIRS if a in legs and b in legs]
    planes = rrb.Tabs(
        rrb.Horizontal(*ipsi, name="Ipsilateral (4.12-4.14)"),
        rrb.Horizontal(*contra, name="Contralateral (4.15-4.17)"),
    )
    body = rrb.Vertical(
        rrb.TimeSeriesView(name="Body height (mm)", origin="/plots/body/height"),
        rrb.TimeSeriesView(name="Yaw, pitch, roll (deg)", origin="/plots/body/euler"),
        name="Body (4.18-4.20)",
    )
    feet = rrb.Vertical(
        *[rrb.TimeSeriesView(name=f"{leg} forward (mm)", origin=f"/plots/feet/forward/{leg}") for leg in legs],
        name="Feet (4.8-4.10)",
    )
    joints = rrb.Grid(
        *[rrb.TimeSeriesView(name=f"{leg} joints (deg)", origin=f"/plots/joints/{leg}") for leg in legs],
        grid_columns=2,
        name="Legs",
    )
    gait = rrb.Vertical(
        rrb.Grid(
            *[rrb.TimeSeriesView(name=f"{leg} contact / stance", origin=f"/plots/gait/{leg}") for leg in legs],
            grid_columns=2,
        ),
        rrb.TimeSeriesView(name="CPG phases", origin="/plots/cpg/phase"),
        name="Gait",
    )
    disturbances = rrb.Vertical(
        rrb.TimeSeriesView(name="Sliding feet", origin="/plots/slipping_feet"),
        rrb.TimeSeriesView(name="Push (mN)", origin="/plots/push_force"),
        name="Slip / push",
    )
    config = rrb.TextDocumentView(name="Configuration", origin="/config")
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(view3d, planes, row_shares=[3, 2]),
            rrb.Tabs(body, feet, joints, gait, disturbances, config),
            column_shares=[3, 2],
        ),
        collapse_panels=False,
    )


# --------------------------------------------------------------------------- replay
def _check_recording(path) -> Path:
    path = Path(path)
    if not path.is_file():
        raise InvalidInputError(f"recording {str(path)!r} does not exist")
    with open(path, "rb") as file:
        magic = file.read(4)
    if magic not in (b"RRF2", b"RRF0", b"RRF1", b"RRIO"):
        raise InvalidInputError(f"{str(path)!r} is not a Rerun recording (.rrd)")
    return path


def replay_command(path) -> list[str]:
    """The command that opens a saved recording in the viewer (after checking the file)."""
    path = _check_recording(path)
    executable = shutil.which("rerun") or str(Path(sys.executable).with_name("rerun"))
    if not os.access(executable, os.X_OK):
        return [sys.executable, "-m", "rerun", str(path)]
    return [executable, str(path)]


def replay(path, wait: bool = True) -> int | subprocess.Popen:
    """Open a saved ``.rrd`` in the Rerun viewer.

    Raises :class:`InvalidInputError` naming the path if it is missing or not a
    recording. Returns the viewer's exit code, or the process if ``wait`` is false.
    """
    command = replay_command(path)
    if not wait:
        return subprocess.Popen(command)
    return subprocess.run(command, check=False).returncode


# --------------------------------------------------------------------------- benchmark
def synthetic_run(robot, duration: float = 2.0, rate: float = 200.0, seed: int = 0) -> dict[str, Any]:
    """A fake run for tests and benchmarks: joints on sinusoids, feet by kinematics,
    forces and phases made up, grounded feet sliding in the last tenth of their stance,
    a sideways push of 10 mN over the second tenth of the run. Arrays with a leading
    time axis (Sample field names)."""
    rng = np.random.default_rng(seed)
    T = int(round(duration * rate))
    t = np.arange(T) / rate
    q0 = robot.initial_configuration()
    n = robot.n_feet
    q = np.repeat(q0[None], T, axis=0)
    joints = robot.leg_configuration_indices.ravel()
    offsets = rng.uniform(0, 2 * np.pi, size=joints.size)
    q[:, joints] += 0.1 * np.sin(2 * np.pi * 1.0 * t[:, None] + offsets)
    q[:, 0] = 0.005 * t
    q[:, 2] += 0.0005 * np.sin(2 * np.pi * 0.5 * t)
    feet = np.array([robot.foot_positions(qi) for qi in q])
    phases = np.mod(t[:, None] + np.arange(n) / n * 2.0, 2.0)
    in_stance = phases < 1.5
    in_contact = in_stance.copy()
    weight = robot.total_mass * robot.gravity_magnitude
    forces = np.zeros((T, n, 3))
    forces[:, :, 2] = np.where(in_contact, weight / np.maximum(in_contact.sum(axis=1, keepdims=True), 1), 0.0)
    R = quaternion_matrices(q[:, 3:7])
    desired_body = np.einsum("tji,tkj->tki", R, feet - q[:, None, :3]) + 0.0002
    sliding = in_contact & (phases >= 1.35)
    push = np.zeros((T, 3))
    push[(t >= 0.1 * duration) & (t < 0.2 * duration), 1] = 0.01
    return {
        "time": t,
        "q": q,
        "foot_positions": feet,
        "desired_foot_positions_body": desired_body,
        "contact_forces": forces,
        "in_contact": in_contact,
        "in_stance": in_stance,
        "phases": phases,
        "desired_body_height": np.full(T, q0[2]),
        "sliding": sliding,
        "push_force": push,
    }


def bench_recording(calls: int) -> list:
    """Microseconds of append() and flush() per sample, and of record_run for 10 s at 200 Hz."""
    import stickinsect.insect as insect
    from stickinsect.sim.bench.stages import BenchRow, time_call

    robot = insect.load()
    run = synthetic_run(robot, duration=10.0, rate=200.0)
    T = len(run["time"])
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        recorder = RerunRecorder(robot, {"bench": True}, save_path=Path(folder) / "stream.rrd")
        fields_per_sample = [
            {key: (value[i] if not np.isscalar(value) else value) for key, value in run.items()} for i in range(min(T, 100))
        ]
        counter = iter(range(10**9))

        def append_one():
            recorder.append(**fields_per_sample[next(counter) % len(fields_per_sample)])

        append_us = time_call(append_one, calls)
        recorder._buffer.clear()
        rows.append(BenchRow("recording", "append() per sample", append_us))

        # flush(): 0.5 s of samples (100 at 200 Hz) per call, as the simulation does.
        chunk = 100
        best = float("inf")
        for repeat in range(5):
            base = repeat * chunk
            for i in range(chunk):
                recorder.append(
                    **{key: (value[base + i] if not np.isscalar(value) else value) for key, value in run.items()}
                )
            start = _time.perf_counter()
            recorder.flush()
            best = min(best, _time.perf_counter() - start)
        rows.append(BenchRow("recording", f"flush() per sample ({chunk} per flush)", best / chunk * 1e6))
        recorder.close()

        start = _time.perf_counter()
        record_run(run, robot, {"bench": True}, save_path=Path(folder) / "run.rrd")
        elapsed = _time.perf_counter() - start
        rows.append(BenchRow("recording", f"record_run, 10 s at 200 Hz ({T} samples)", elapsed * 1e6, f"{elapsed * 1e6 / T:.1f} us per sample"))
    per_sample = rows[0].microseconds + rows[1].microseconds
    rows.append(
        BenchRow(
            "recording", "streaming per sample (append + flush)", per_sample,
            f"{per_sample / 50:.2f} us per 1e-4 s step at 1 sample per 50 steps",
        )
    )
    return rows

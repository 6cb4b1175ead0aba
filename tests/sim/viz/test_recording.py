"""Recordings checked structurally: ``rerun rrd verify`` and the .rrd read back chunk by chunk.

No viewer is started (headless screenshots fail on this machine's software renderer).
"""

from __future__ import annotations

import collections
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import rerun as rr  # a dependency of the package (rerun-sdk), so no importorskip

from stickinsect.errors import InvalidInputError
from stickinsect.sim import Simulation, SimulationConfig
from stickinsect.sim.bench.recording import synthetic_run
from stickinsect.sim.derived import quaternion_matrices, support_polygon
from stickinsect.sim.physics import Blocks, HeightField
from stickinsect.sim.viz import RerunRecorder, Sample, record_run, replay, replay_command
from stickinsect.sim.viz.gait_diagram import gait_states
from stickinsect.sim.viz.style import GAIT_STATES, GROUND_HIGH_COLOUR, GROUND_LOW_COLOUR

CONFIG = {"r": 0.1, "dt": 1e-4, "integrator": "exact", "legs": ["L1", "L2"], "nested": {"gain": 3.5}}
RATE = 200.0
DURATION = 2.0
SAMPLES = int(DURATION * RATE)
TRACE_ROWS = int(DURATION * 25.0)  # default trace_update_rate: 25 rows per second


def _rerun_cli() -> list[str]:
    exe = Path(sys.executable).with_name("rerun")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "rerun"]


def read_recording(path: Path) -> dict[str, dict]:
    """Entity -> {"static": {component: value}, "time": [s], component: [rows]} of the recording."""
    entities: dict[str, dict] = collections.defaultdict(lambda: {"static": {}, "time": []})
    reader = rr.chunk.RrdReader(path)
    assert len(reader.recordings()) == 1
    for chunk in reader.stream():
        batch = chunk.to_record_batch()
        entry = entities[chunk.entity_path]
        names = [n for n in batch.schema.names if n != "rerun.controls.RowId"]
        if chunk.is_static:
            for name in names:
                entry["static"][name] = batch.column(name).to_pylist()[-1]
            continue
        entry["time"].extend(td.total_seconds() for td in batch.column("sim_time").to_pylist())
        for name in names:
            if name != "sim_time":
                entry.setdefault(name, []).extend(batch.column(name).to_pylist())
    return dict(entities)


def _sorted_rows(entry: dict) -> dict:
    order = np.argsort(entry["time"], kind="stable")
    return {k: [v[i] for i in order] for k, v in entry.items() if k not in ("static",)}


@pytest.fixture(scope="module")
def run(stick_insect):
    return synthetic_run(stick_insect, duration=DURATION, rate=RATE)


@pytest.fixture(scope="module")
def files(stick_insect, run, tmp_path_factory):
    folder = tmp_path_factory.mktemp("recordings")
    batch = folder / "batch.rrd"
    stream = folder / "stream.rrd"
    record_run(run, stick_insect, CONFIG, save_path=batch)
    recorder = RerunRecorder(stick_insect, CONFIG, save_path=stream)
    # Stream in uneven chunks, half the samples as keyword fields, half as Sample objects.
    for i in range(SAMPLES):
        fields = {key: value[i] for key, value in run.items()}
        if i % 2:
            recorder.append(**fields)
        else:
            recorder.append(Sample(**fields))
        if i % 37 == 36:
            recorder.flush()
    recorder.close()
    return batch, stream


@pytest.fixture(scope="module")
def batch_data(files):
    return read_recording(files[0])


@pytest.fixture(scope="module")
def stream_data(files):
    return read_recording(files[1])


def test_files_verify(files):
    result = subprocess.run(_rerun_cli() + ["rrd", "verify", *map(str, files)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def test_expected_entities_and_row_counts(stick_insect, batch_data):
    per_sample = [
        "/transforms/body",
        "/world/feet/actual",
        "/world/feet/desired",
        "/world/contact_forces",
        "/world/support_polygon",
        "/world/com_projection",
        "/world/feet/sliding",
        "/world/feet/slip_velocity",
        "/world/push",
        "/plots/slipping_feet",
        "/plots/push_force",
        "/plots/body/height",
        "/plots/body/euler",
        "/plots/cpg/phase",
    ]
    for leg in stick_insect.leg_names:
        per_sample += [f"/plots/feet/forward/{leg}", f"/plots/joints/{leg}", f"/plots/gait/{leg}"]
    pairs = [
        "ipsilateral/L1_L2",
        "ipsilateral/L2_L3",
        "ipsilateral/R1_R2",
        "ipsilateral/R2_R3",
        "contralateral/L1_R1",
        "contralateral/L2_R2",
        "contralateral/L3_R3",
    ]
    per_sample += [f"/phase_planes/{pair}/now" for pair in pairs]
    for path in per_sample:
        assert len(batch_data[path]["time"]) == SAMPLES, path
    for path in ["/world/feet/trace/actual", "/world/feet/trace/desired"] + [f"/phase_planes/{p}/trace" for p in pairs]:
        assert len(batch_data[path]["time"]) == TRACE_ROWS, path
    # The URDF's links, drawn statically by the URDF loader.
    visuals = [p for p in batch_data if p.startswith("/stick_insect/visual_geometries/")]
    assert len(visuals) == 19  # body + 18 leg segments
    # Scalars per row: 2 for height, 3 angles, 6 phases.
    assert len(batch_data["/plots/body/height"]["Scalars:scalars"][0]) == 2
    assert len(batch_data["/plots/joints/L1"]["Scalars:scalars"][0]) == 3
    assert len(batch_data["/plots/cpg/phase"]["Scalars:scalars"][0]) == 6
    assert len(batch_data["/world/feet/actual"]["Points3D:positions"][0]) == 6
    assert "/world/ground" not in batch_data  # no terrain given: no ground mesh


def test_configuration_stored(batch_data):
    stored = batch_data["/__properties/run_config"]["static"]["json"][0]
    assert json.loads(stored) == CONFIG
    text = batch_data["/config"]["static"]["TextDocument:text"][0]
    assert '"integrator": "exact"' in text


def test_blueprint_sent(files):
    assert len(rr.chunk.RrdReader(files[0]).blueprints()) == 1


def test_joint_transforms_for_all_joints(stick_insect, run, batch_data):
    tree = rr.urdf.UrdfTree.from_file_path(stick_insect.urdf_path)
    revolute = [j for j in tree.joints() if j.joint_type == "revolute"]
    assert len(revolute) == 18
    model = stick_insect.model
    k = 123  # one sample to check values against the URDF helper
    for joint in revolute:
        entry = batch_data[f"/transforms/joints/{joint.name}"]
        assert len(entry["time"]) == SAMPLES
        assert entry["Transform3D:child_frame"][0] == [joint.child_link]
        assert entry["Transform3D:parent_frame"][0] == [joint.parent_link]
        angle = run["q"][k, model.joints[model.getJointId(joint.name)].idx_q]
        expected = joint.compute_transform(angle, clamp=False)
        np.testing.assert_allclose(
            entry["Transform3D:quaternion"][k][0], expected.quaternion.as_arrow_array().to_pylist()[0], atol=1e-6
        )
        np.testing.assert_allclose(entry["Transform3D:translation"][k][0], joint.origin_xyz, atol=1e-7)
    body = batch_data["/transforms/body"]
    assert body["Transform3D:child_frame"][0] == ["body"]
    assert body["Transform3D:parent_frame"][0] == ["tf#/"]
    np.testing.assert_allclose(np.array(body["Transform3D:translation"])[:, 0], run["q"][:, :3], atol=1e-7)
    np.testing.assert_allclose(np.array(body["Transform3D:quaternion"])[:, 0], run["q"][:, 3:7], atol=1e-7)


def test_recorded_values(stick_insect, run, batch_data):
    feet = np.array(batch_data["/world/feet/actual"]["Points3D:positions"])
    np.testing.assert_allclose(feet, run["foot_positions"], atol=1e-7)
    # Desired feet: the body-frame ones converted to the world.
    R = quaternion_matrices(run["q"][:, 3:7])
    world = run["q"][:, None, :3] + np.einsum("tij,tkj->tki", R, run["desired_foot_positions_body"])
    np.testing.assert_allclose(np.array(batch_data["/world/feet/desired"]["Points3D:positions"]), world, atol=1e-7)
    # Force arrows: 1 body weight -> 10 mm.
    vectors = np.array(batch_data["/world/contact_forces"]["Arrows3D:vectors"])
    weight = stick_insect.total_mass * stick_insect.gravity_magnitude
    np.testing.assert_allclose(vectors, run["contact_forces"] * 0.010 / weight, atol=1e-7)
    # Joint angles in degrees, in leg order.
    angles = np.array(batch_data["/plots/joints/R2"]["Scalars:scalars"])
    np.testing.assert_allclose(angles, np.degrees(run["q"][:, stick_insect.leg_configuration_indices[4]]), atol=1e-9)
    # Gait: in contact, in stance as 0/1.
    gait = np.array(batch_data["/plots/gait/L3"]["Scalars:scalars"])
    np.testing.assert_array_equal(gait[:, 0], run["in_contact"][:, 2])
    # Body height (mm) and its desired value.
    height = np.array(batch_data["/plots/body/height"]["Scalars:scalars"])
    np.testing.assert_allclose(height[:, 0], run["q"][:, 2] * 1e3)
    np.testing.assert_allclose(height[:, 1], run["desired_body_height"] * 1e3)
    # Support polygon: closed strips around the grounded feet.
    strips = batch_data["/world/support_polygon"]["LineStrips3D:strips"]
    first = np.array(strips[0][0])
    np.testing.assert_allclose(first[0], first[-1])
    hull = support_polygon(run["foot_positions"][0], run["in_contact"][0])
    np.testing.assert_allclose(first[:-1], hull, atol=1e-7)
    com = np.array(batch_data["/world/com_projection"]["Points3D:positions"])[:, 0]
    assert np.all(com[:, 2] == 0.0)
    # Slip markers at the sliding feet; the push from the body origin, 10 mm per 10 mN.
    for i in (0, 57, 123, 301):
        expected = run["foot_positions"][i][run["sliding"][i]].reshape(-1, 3)
        np.testing.assert_allclose(
            np.array(batch_data["/world/feet/sliding"]["Points3D:positions"][i]).reshape(-1, 3), expected, atol=1e-7
        )
    pushing = np.flatnonzero(run["push_force"].any(axis=1))
    push = batch_data["/world/push"]
    assert [len(v) for v in push["Arrows3D:vectors"]] == [int(i in pushing) for i in range(SAMPLES)]
    np.testing.assert_allclose(
        np.array([push["Arrows3D:vectors"][i][0] for i in pushing]), run["push_force"][pushing] * 1.0, atol=1e-9
    )
    np.testing.assert_allclose(
        np.array(batch_data["/plots/push_force"]["Scalars:scalars"])[:, 0],
        np.linalg.norm(run["push_force"], axis=1) * 1e3,
    )
    # Trails end at the current sample and span at most the window.
    trace = batch_data["/world/feet/trace/actual"]
    times = np.array(batch_data["/world/feet/actual"]["time"])
    for row_time, strips in zip(trace["time"], trace["LineStrips3D:strips"], strict=True):
        i = int(np.argmin(abs(times - row_time)))
        np.testing.assert_allclose(strips[0][-1], run["foot_positions"][i, 0], atol=1e-7)
        assert len(strips[0]) <= 2.0 * 50 + 2


def test_streaming_equals_record_run(batch_data, stream_data):
    temporal = sorted(p for p, e in batch_data.items() if e["time"])
    assert temporal == sorted(p for p, e in stream_data.items() if e["time"])
    for path in temporal:
        a, b = _sorted_rows(batch_data[path]), _sorted_rows(stream_data[path])
        assert a.keys() == b.keys(), path
        for component in a:
            assert len(a[component]) == len(b[component]), (path, component)
            first = a[component][0]
            if (
                component.endswith(("frame", "time"))
                or isinstance(first, str)
                or (
                    isinstance(first, list) and first and isinstance(first[0], str)  # e.g. StateChange:state
                )
            ):
                assert a[component] == b[component], (path, component)
                continue
            for x, y in zip(a[component], b[component], strict=True):
                if isinstance(x, list) and x and isinstance(x[0], list) and x[0] and isinstance(x[0][0], list):
                    assert [len(s) for s in x] == [len(s) for s in y], (path, component)
                    x, y = [v for s in x for v in s], [v for s in y for v in s]
                np.testing.assert_allclose(np.array(x, float), np.array(y, float), rtol=1e-6, atol=1e-9, err_msg=path)


def test_replay_missing_file(tmp_path):
    missing = tmp_path / "walk.rrd"
    with pytest.raises(InvalidInputError, match="walk.rrd"):
        replay(missing)
    not_rrd = tmp_path / "notes.rrd"
    not_rrd.write_text("hello")
    with pytest.raises(InvalidInputError, match="notes.rrd"):
        replay_command(not_rrd)


def test_replay_command(files):
    command = replay_command(files[0])
    assert command[-1] == str(files[0])


def test_bad_input(stick_insect, tmp_path):
    with pytest.raises(InvalidInputError, match="output"):
        RerunRecorder(stick_insect, {})
    with pytest.raises(InvalidInputError, match="JSON"):
        RerunRecorder(stick_insect, {"x": object()}, save_path=tmp_path / "x.rrd")
    with pytest.raises(InvalidInputError, match="push_scale"):
        RerunRecorder(stick_insect, {}, save_path=tmp_path / "x.rrd", push_scale=0.0)
    with pytest.raises(InvalidInputError, match="x_range"):
        RerunRecorder(
            stick_insect,
            {},
            save_path=tmp_path / "x.rrd",
            terrain=Blocks.staircase(1e-3, 0.02, 2, 0.0, 0.1),
            ground_x_range=(0.1, 0.0),
        )
    recorder = RerunRecorder(stick_insect, {}, save_path=tmp_path / "bad.rrd")
    recorder.append(time=0.0, q=stick_insect.initial_configuration(), foot_positions=np.zeros((5, 3)))
    with pytest.raises(InvalidInputError, match="foot_positions"):
        recorder.flush()
    recorder.append(time=0.0, q=stick_insect.initial_configuration(), sliding=np.zeros(5, bool))
    with pytest.raises(InvalidInputError, match="sliding"):
        recorder.flush()
    recorder.append(time=0.0, q=stick_insect.initial_configuration(), push_force=np.zeros(2))
    with pytest.raises(InvalidInputError, match="push_force"):
        recorder.flush()
    with pytest.raises(InvalidInputError, match="fields"):
        recorder.append(time=0.0, q=stick_insect.initial_configuration(), feet=np.zeros((6, 3)))
    recorder.close()


def test_minimal_samples_are_derived(stick_insect, tmp_path):
    """Only time and q: feet, Euler angles, horizontal positions, polygon and COM derived."""
    q = stick_insect.initial_configuration()
    path = tmp_path / "minimal.rrd"
    recorder = RerunRecorder(stick_insect, None, save_path=path, send_blueprint=False)
    for i in range(10):
        recorder.append(time=i * 0.005, q=q, in_contact=np.ones(6, bool))
    recorder.close()
    data = read_recording(path)
    np.testing.assert_allclose(
        np.array(data["/world/feet/actual"]["Points3D:positions"][0]), stick_insect.foot_positions(q), atol=1e-7
    )
    forward = np.array(data["/plots/feet/forward/L1"]["Scalars:scalars"])
    np.testing.assert_allclose(forward[:, 0], 0.0, atol=1e-6)  # initial feet level with the attachment points
    assert len(data["/world/support_polygon"]["LineStrips3D:strips"][0][0]) == 5  # four-corner hull of six feet, closed
    # No sliding or push given: empty marker and arrow rows, zero plots.
    assert data["/world/feet/sliding"]["Points3D:positions"] == [[]] * 10
    assert data["/world/push"]["Arrows3D:vectors"] == [[]] * 10
    assert data["/plots/slipping_feet"]["Scalars:scalars"] == [[0.0]] * 10
    assert data["/plots/push_force"]["Scalars:scalars"] == [[0.0]] * 10
    assert len(rr.chunk.RrdReader(path).blueprints()) == 0


def test_support_polygon_hull():
    feet = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0], [2, 2, 0]], float)
    hull = support_polygon(feet, [True, True, True, True, True, False])
    assert len(hull) == 4 and not any(np.allclose(p, [0.5, 0.5, 0]) for p in hull)
    assert support_polygon(feet, [True, False, False, False, False, False]).shape == (1, 3)
    assert support_polygon(feet, [False] * 6).shape == (0, 3)


# --------------------------------------------------------------------------- a real run
# Slippery ground (feet slide), a push, and a staircase ahead (the ground mesh).
WALK = SimulationConfig().replace(
    duration=0.3,
    friction=0.05,
    start_pose="gait",
    push_force=0.01,
    push_time=0.1,
    push_duration=0.05,
    terrain="steps:height=0.001,depth=0.02,n=3,start=0.025",
)


@pytest.fixture(scope="module")
def walk(tmp_path_factory):
    """(result, terrain, streamed data, record_run data, streamed path) of a real run."""
    folder = tmp_path_factory.mktemp("walk")
    simulation = Simulation(WALK)
    stream = folder / "stream.rrd"
    recorder = RerunRecorder(simulation.robot, simulation.config, save_path=stream, terrain=simulation.ground)
    simulation.recorder = recorder
    result = simulation.run()
    recorder.close()
    assert not result.fell
    replayed = folder / "replay.rrd"
    record_run(result, simulation.robot, save_path=replayed, terrain=simulation.ground)
    return result, simulation.ground, read_recording(stream), read_recording(replayed), stream


def test_walk_slides_and_is_pushed(walk):
    """The run exercises what is checked: some samples with sliding feet, some without."""
    result, terrain = walk[0], walk[1]
    assert isinstance(terrain, Blocks)
    slipping = result.sliding.any(axis=1)
    assert 0 < slipping.sum() < len(slipping)
    assert 0 < result.push_force.any(axis=1).sum() < len(result.time)


def test_walk_file_verifies(walk):
    result = subprocess.run(_rerun_cli() + ["rrd", "verify", str(walk[4])], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def test_push_arrow_exactly_in_push_window(walk):
    result, data = walk[0], walk[2]
    push = _sorted_rows(data["/world/push"])
    assert len(push["time"]) == len(result.time)
    np.testing.assert_allclose(push["time"], result.time, atol=1e-9)
    in_window = (result.time >= WALK.push_time - 1e-9) & (result.time < WALK.push_time + WALK.push_duration - 1e-9)
    assert in_window.sum() == 10  # 50 ms at one sample per 5 ms
    assert [len(v) for v in push["Arrows3D:vectors"]] == in_window.astype(int).tolist()
    assert [len(v) for v in push["Arrows3D:origins"]] == in_window.astype(int).tolist()
    vectors = np.array([v[0] for v, on in zip(push["Arrows3D:vectors"], in_window, strict=True) if on])
    origins = np.array([v[0] for v, on in zip(push["Arrows3D:origins"], in_window, strict=True) if on])
    np.testing.assert_allclose(vectors, np.tile(WALK.push_vector * 1.0, (10, 1)), atol=1e-9)  # 1 m/N: 10 mm per 10 mN
    np.testing.assert_allclose(vectors, result.push_force[in_window], atol=1e-9)
    np.testing.assert_allclose(origins, result.q[in_window, :3], atol=1e-7)  # the body origin
    assert data["/world/push"]["static"]["Arrows3D:labels"] == ["push (10 mm per 10 mN)"]
    magnitude = np.array(_sorted_rows(data["/plots/push_force"])["Scalars:scalars"])[:, 0]
    np.testing.assert_allclose(magnitude, np.where(in_window, 10.0, 0.0), atol=1e-9)  # mN


def test_slip_markers_at_sliding_feet(walk):
    result, data = walk[0], walk[2]
    markers = _sorted_rows(data["/world/feet/sliding"])["Points3D:positions"]
    arrows = _sorted_rows(data["/world/feet/slip_velocity"])
    assert len(markers) == len(result.time)
    for i, row in enumerate(markers):
        expected = result.foot_positions[i][result.sliding[i]]
        assert len(row) == result.sliding[i].sum()  # empty when none slides
        np.testing.assert_allclose(np.array(row).reshape(-1, 3), expected, atol=1e-7)
        np.testing.assert_allclose(np.array(arrows["Arrows3D:origins"][i]).reshape(-1, 3), expected, atol=1e-7)
    # Slip arrows: the foot's velocity by backward differences, times 20 ms.
    velocity = np.zeros_like(result.foot_positions)
    velocity[1:] = np.diff(result.foot_positions, axis=0) / np.diff(result.time)[:, None, None]
    for i, row in enumerate(arrows["Arrows3D:vectors"]):
        np.testing.assert_allclose(np.array(row).reshape(-1, 3), velocity[i][result.sliding[i]] * 0.02, atol=1e-6)
    count = np.array(_sorted_rows(data["/plots/slipping_feet"])["Scalars:scalars"])[:, 0]
    np.testing.assert_array_equal(count, result.sliding.sum(axis=1))
    assert data["/world/feet/sliding"]["static"]["Points3D:colors"]  # a colour of its own


def test_ground_mesh_static_once_on_the_terrain(walk):
    terrain, stream = walk[1], walk[4]
    chunks = [chunk for chunk in rr.chunk.RrdReader(stream).stream() if chunk.entity_path == "/world/ground"]
    assert len(chunks) == 1 and chunks[0].is_static and chunks[0].num_rows == 1
    ground = walk[2]["/world/ground"]
    assert ground["time"] == []
    mesh = ground["static"]
    vertices = np.array(mesh["Mesh3D:vertex_positions"])
    triangles = np.array(mesh["Mesh3D:triangle_indices"])
    # The default rectangle x in [-50, 400] mm, |y| <= 60 mm, lines at most 2 mm apart.
    np.testing.assert_allclose(vertices[:, :2].min(axis=0), [-0.05, -0.06], atol=1e-7)
    np.testing.assert_allclose(vertices[:, :2].max(axis=0), [0.40, 0.06], atol=1e-7)
    expected_vertices, expected_triangles = terrain.mesh((-0.05, 0.40), (-0.06, 0.06), 0.002)
    np.testing.assert_allclose(vertices, expected_vertices, atol=1e-7)
    np.testing.assert_array_equal(triangles, expected_triangles)
    # On the terrain (float32 coordinates: the bevels' slope of 5 turns 3e-8 m into 1.5e-7 m).
    np.testing.assert_allclose(vertices[:, 2], terrain.heights(vertices.astype(float)), atol=1e-6)
    np.testing.assert_allclose(np.unique(np.round(vertices[:, 2], 6)), [0.0, 0.001, 0.002, 0.003], atol=1e-9)
    normals = np.array(mesh["Mesh3D:vertex_normals"])
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-6)
    assert normals[:, 2].min() > 0.0
    # Coloured by height: base and top step at the two ends of the scale.
    colours = np.array(mesh["Mesh3D:vertex_colors"], dtype=np.uint32)

    def rgba(c: tuple[int, ...]) -> int:
        return (c[0] << 24) | (c[1] << 16) | (c[2] << 8) | 255

    assert colours[np.argmin(vertices[:, 2])] == rgba(GROUND_LOW_COLOUR)
    assert colours[np.argmax(vertices[:, 2])] == rgba(GROUND_HIGH_COLOUR)


def test_record_run_of_a_result_has_the_same_entities(walk):
    """A finished SimulationResult replayed through record_run: the same entities, the
    same slip markers, push arrows and ground as the live stream."""
    streamed, replayed = walk[2], walk[3]
    assert sorted(streamed) == sorted(replayed)
    for path in (
        "/world/feet/sliding",
        "/world/feet/slip_velocity",
        "/world/push",
        "/plots/slipping_feet",
        "/plots/push_force",
    ):
        a, b = _sorted_rows(streamed[path]), _sorted_rows(replayed[path])
        assert a == b, path
    assert streamed["/world/ground"]["static"] == replayed["/world/ground"]["static"]


def test_record_run_of_an_older_result_without_slip_or_push(walk, stick_insect, tmp_path):
    """Result-like objects from before sliding and push_force record without them."""
    result = walk[0]
    older = {name: getattr(result, name) for name in ("time", "q", "foot_positions", "in_contact")}
    path = tmp_path / "older.rrd"
    record_run(older, stick_insect, save_path=path, send_blueprint=False)
    data = read_recording(path)
    assert all(row == [] for row in data["/world/feet/sliding"]["Points3D:positions"])
    assert all(row == [] for row in data["/world/push"]["Arrows3D:vectors"])
    assert "/world/ground" not in data


def test_ground_mesh_of_a_bounded_height_field(stick_insect, tmp_path):
    """A height field that raises outside its grid is drawn over the part it covers."""
    field = HeightField(np.array([[0.0, 1e-3], [2e-3, 0.0]]), spacing=0.1, origin=(0.0, -0.05), outside="raise")
    path = tmp_path / "field.rrd"
    RerunRecorder(stick_insect, None, save_path=path, send_blueprint=False, terrain=field).close()
    vertices = np.array(read_recording(path)["/world/ground"]["static"]["Mesh3D:vertex_positions"])
    np.testing.assert_allclose(vertices[:, :2].min(axis=0), [0.0, -0.05], atol=1e-7)
    np.testing.assert_allclose(vertices[:, :2].max(axis=0), [0.1, 0.05], atol=1e-7)
    expected, _ = field.mesh((0.0, 0.1), (-0.05, 0.05), 0.002)  # the recorder's default resolution
    np.testing.assert_allclose(vertices, expected, atol=1e-7)
    np.testing.assert_allclose(expected[:, 2], field.heights(expected), atol=1e-15)


def test_a_block_is_marked_in_the_event_log(stick_insect, tmp_path):
    """A run with a block (block_leg) has a TextLog under events/block at its start and end."""
    path = tmp_path / "block.rrd"
    config = SimulationConfig(block_leg="L2", block_time=0.5, block_duration=0.3)
    record_run(synthetic_run(stick_insect, duration=1.0), stick_insect, config, save_path=path)
    entry = _sorted_rows(read_recording(path)["/events/block"])
    assert entry["time"] == pytest.approx([0.5, 0.8])
    texts = entry["TextLog:text"]
    assert "block L2: held" in texts[0][0] and "block L2: let go" in texts[1][0]
    unblocked = tmp_path / "free.rrd"
    record_run(synthetic_run(stick_insect, duration=1.0), stick_insect, SimulationConfig(), save_path=unblocked)
    assert "/events/block" not in read_recording(unblocked)


def _lane_states(entry: dict, times) -> list[str]:
    """A gait diagram lane's state at each of ``times`` (the last StateChange at or before)."""
    rows = _sorted_rows(entry)
    change_times = np.array(rows["time"])
    states = [row[0] for row in rows["StateChange:state"]]
    return [states[i] for i in np.searchsorted(change_times, np.asarray(times) + 1e-12, side="right") - 1]


@pytest.mark.parametrize("which", ["batch", "stream"])
def test_gait_diagram_bars_are_the_runs_stance_intervals(stick_insect, run, batch_data, stream_data, which):
    """Each leg's lane changes state exactly where its contact or stance does, and reads back
    as the run's history sample by sample (stance where the foot is down in stance)."""
    data = batch_data if which == "batch" else stream_data
    expected = gait_states(run["in_contact"], run["in_stance"])
    for k, leg in enumerate(stick_insect.leg_names):
        entry = data[f"/gait/{leg}"]
        assert entry["static"]["StateConfiguration:values"] == list(GAIT_STATES)
        assert [GAIT_STATES.index(s) for s in _lane_states(entry, run["time"])] == expected[:, k].tolist()
        # One change per stance start and end, plus the first sample: no redundant rows.
        assert len(entry["time"]) == 1 + np.count_nonzero(np.diff(expected[:, k]))
        starts = np.array(run["time"])[1:][np.diff(expected[:, k].astype(int)) != 0]
        np.testing.assert_allclose(sorted(entry["time"])[1:], starts, atol=1e-9)


def test_a_walks_gait_diagram_and_block_lane(stick_insect, tmp_path):
    """A real walk with a block: the lanes follow its contact and stance history, and the block
    lane holds L2 from block_time to block_time + block_duration."""
    path = tmp_path / "walk.rrd"
    config = SimulationConfig(duration=0.6, block_leg="L2", block_time=0.2, block_duration=0.15)
    simulation = Simulation(config)
    simulation.recorder = RerunRecorder(simulation.robot, config, save_path=path, send_blueprint=False)
    result = simulation.run()
    simulation.recorder.close()
    data = read_recording(path)
    expected = gait_states(result.in_contact, result.in_stance)
    for k, leg in enumerate(stick_insect.leg_names):
        states = _lane_states(data[f"/gait/{leg}"], result.time)
        assert [GAIT_STATES.index(s) for s in states] == expected[:, k].tolist(), leg
    block = _sorted_rows(data["/gait/block"])
    assert block["time"] == pytest.approx([0.2, 0.35])
    assert [row[0] for row in block["StateChange:state"]] == ["L2 held", "free"]


class _Signals:
    """A stand-in gait generator's signals(): a PEP shift and a stumble flag, per leg, that
    change at each call (the recorder calls it once per appended sample)."""

    def __init__(self, n: int) -> None:
        self.n, self.calls = n, 0

    def __call__(self) -> dict[str, np.ndarray]:
        k, self.calls = self.calls, self.calls + 1
        stumbles = np.zeros(self.n)
        stumbles[(k // 50) % self.n] = float(k % 50 in (10, 11))  # one leg's, on for two samples every 50
        return {"pep_shift": 1e-3 * np.arange(self.n) + 1e-6 * k, "stumbles": stumbles}


def test_signals_are_plotted_and_stumbles_are_events(stick_insect, run, tmp_path):
    path = tmp_path / "signals.rrd"
    source = _Signals(stick_insect.n_feet)
    recorder = RerunRecorder(stick_insect, CONFIG, save_path=path, signals=source)
    source.calls = 0  # the recorder called it once to learn the names
    assert recorder.signal_names == ("pep_shift", "stumbles")
    for i in range(SAMPLES):
        recorder.append(**{key: value[i] for key, value in run.items()})
        if i % 37 == 36:
            recorder.flush()
    recorder.close()
    data = read_recording(path)
    shifts = _sorted_rows(data["/plots/signals/pep_shift"])
    reference = _Signals(stick_insect.n_feet)
    np.testing.assert_allclose(shifts["Scalars:scalars"], [reference()["pep_shift"] for _ in range(SAMPLES)])
    np.testing.assert_allclose(shifts["time"], run["time"])
    events = _sorted_rows(data["/events/stumbles"])
    onsets = [k for k in range(SAMPLES) if k % 50 == 10]  # the flag turns on at k, stays on at k + 1
    np.testing.assert_allclose(events["time"], np.array(run["time"])[onsets])
    legs = [stick_insect.leg_names[(k // 50) % 6] for k in onsets]
    assert [row[0] for row in events["TextLog:text"]] == [f"stumbles {leg}" for leg in legs]
    assert "/events/pep_shift" not in data  # only the event signals make events


def test_no_signals_without_a_source(batch_data):
    assert not any(path.startswith("/plots/signals") or path == "/events/stumbles" for path in batch_data)


def test_feet_names_do_not_cover_the_legs(batch_data):
    feet = batch_data["/world/feet/actual"]["static"]
    assert feet["Points3D:labels"] == ["L1", "L2", "L3", "R1", "R2", "R3"]  # on hover
    assert feet["Points3D:show_labels"] == [False]


def test_the_tracked_entity_is_drawn_in_the_body_frame(stick_insect, batch_data):
    """The 3D view's eye follows RobotDrawing.body_entity: it must be in the recording, in the
    frame the body pose moves (an entity without a frame of its own stays at the origin)."""
    from stickinsect.sim.viz.geometry import RobotDrawing

    entity = batch_data[RobotDrawing(stick_insect).body_entity]["static"]
    assert entity["CoordinateFrame:frame"] == ["body"]
    assert batch_data["/transforms/body"]["Transform3D:child_frame"][0] == ["body"]


def test_plots_keep_the_leg_colours_with_a_ground_mesh(stick_insect, tmp_path):
    """The ground mesh's vertex colours once replaced the legs' in every later plot's style."""
    from stickinsect.sim.viz.style import leg_colour

    path = tmp_path / "ground.rrd"
    steps = Blocks.staircase(1e-3, 0.02, 2, 0.0, 0.1)
    RerunRecorder(stick_insect, None, save_path=path, send_blueprint=False, terrain=steps).close()
    data = read_recording(path)
    expected = [int.from_bytes(bytes([*leg_colour(k), 255]), "big") for k in range(6)]
    assert data["/plots/cpg/phase"]["static"]["SeriesLines:colors"] == expected
    assert data["/plots/gait/L1"]["static"]["SeriesLines:colors"][0] == expected[0]


def _rgb(packed: int) -> np.ndarray:
    """An RGBA colour packed as Rerun stores it (0xRRGGBBAA) as (R, G, B, A)."""
    return np.array([(packed >> shift) & 0xFF for shift in (24, 16, 8, 0)])


def _luminance(rgb) -> float:
    """Relative luminance (0-1) of an sRGB colour, as WCAG computes it."""
    c = np.asarray(rgb[:3], dtype=float) / 255.0
    linear = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return float(linear @ [0.2126, 0.7152, 0.0722])


def test_the_insect_is_solid_opaque_and_stands_out_on_the_ground(stick_insect, batch_data):
    """Every link is a solid, opaque cylinder (the URDF loader's own are wireframes), with a
    contrast ratio of at least 3 (WCAG's for graphics) against both ends of the ground's colours."""
    from stickinsect.sim.viz.geometry import RobotDrawing

    links = RobotDrawing(stick_insect).link_colours
    assert len(links) == 1 + 3 * stick_insect.n_feet  # the body and three links per leg
    ground = [_luminance(GROUND_LOW_COLOUR), _luminance(GROUND_HIGH_COLOUR)]
    for path in links:
        static = batch_data[path]["static"]
        assert static["Cylinders3D:fill_mode"] == [rr.components.FillMode.Solid.value], path
        (colour,) = static["Cylinders3D:colors"]
        assert _rgb(colour)[3] == 255, path
        link = _luminance(_rgb(colour))
        assert min((g + 0.05) / (link + 0.05) for g in ground) >= 3.0, path


def test_phase_planes_have_labelled_axes_and_no_overlapping_labels(batch_data):
    """Each phase plane has its two axes with ticks, titled with the legs' names; the current
    points' labels (drawn side by side, they overlapped) show on hover only."""
    from stickinsect.sim.viz.style import PHASE_PLANE_EXTENT

    for a, b in (("L1", "L2"), ("R2", "R3"), ("L3", "R3")):
        kind = "ipsilateral" if a[0] == b[0] else "contralateral"
        path = f"/phase_planes/{kind}/{a}_{b}"
        strips = batch_data[f"{path}/axes"]["static"]["LineStrips2D:strips"]
        assert [[-PHASE_PLANE_EXTENT, 0.0], [PHASE_PLANE_EXTENT, 0.0]] in strips  # the x axis
        assert [[0.0, -PHASE_PLANE_EXTENT], [0.0, PHASE_PLANE_EXTENT]] in strips  # the y axis
        labels = batch_data[f"{path}/axes/labels"]["static"]
        assert {f"{a} forward (mm)", f"{b} forward (mm)", "2", "-2"} <= set(labels["Points2D:labels"])
        assert labels["Points2D:show_labels"] == [True]
        assert batch_data[f"{path}/now"]["static"]["Points2D:show_labels"] == [False]


def _blueprint_views(path: Path) -> list[str]:
    """The class of every view in a recording's blueprint."""
    reader = rr.chunk.RrdReader(path)
    views = []
    for chunk in reader.stream(store=reader.blueprints()[0]):
        batch = chunk.to_record_batch()
        if "ViewBlueprint:class_identifier" in batch.schema.names:
            views.append(batch.column("ViewBlueprint:class_identifier").to_pylist()[-1][0])
    return views


def test_the_event_log_is_shown_only_when_the_run_can_have_events(stick_insect, files, tmp_path):
    """A block (or a generator's stumble signal) gets the Events view; a plain walk, whose log
    would stay empty, does not."""
    assert "TextLog" not in _blueprint_views(files[0])
    blocked = tmp_path / "block.rrd"
    config = SimulationConfig(block_leg="L2", block_time=0.5, block_duration=0.3)
    RerunRecorder(stick_insect, config, save_path=blocked).close()
    assert "TextLog" in _blueprint_views(blocked)
    stumbling = tmp_path / "stumbles.rrd"
    RerunRecorder(stick_insect, None, save_path=stumbling, signals=lambda: {"stumbles": np.zeros(6)}).close()
    assert "TextLog" in _blueprint_views(stumbling)


def test_a_streamed_file_is_written_in_few_chunks(files, stick_insect, run, tmp_path):
    """A recorder with only a file output gathers its flushes (of 37 or 50 samples here) into
    chunks of FILE_CHUNK_SAMPLES: a chunk per entity per flush gave a 10 s walk 1,684 chunks,
    each with its own schema. The content is the same (test_streaming_equals_record_run)."""
    from stickinsect.sim.viz.recorder import FILE_CHUNK_SAMPLES

    def chunks_per_entity(path: Path) -> collections.Counter:
        return collections.Counter(
            chunk.entity_path for chunk in rr.chunk.RrdReader(path).stream() if not chunk.is_static
        )

    assert SAMPLES < FILE_CHUNK_SAMPLES
    assert set(chunks_per_entity(files[1]).values()) == {1}  # the whole stream in one chunk each
    longer = tmp_path / "longer.rrd"
    recorder = RerunRecorder(stick_insect, CONFIG, save_path=longer)
    repeats = -(-(FILE_CHUNK_SAMPLES + 1) // SAMPLES)  # just over one chunk's samples
    for k in range(repeats):
        for i in range(SAMPLES):
            fields = {key: value[i] for key, value in run.items()}
            recorder.append(**fields | {"time": fields["time"] + k * DURATION})
            if i % 50 == 49:
                recorder.flush()
        recorder.flush()
    recorder.close()
    assert recorder.samples_sent == repeats * SAMPLES
    assert chunks_per_entity(longer)["/transforms/body"] == -(-repeats * SAMPLES // FILE_CHUNK_SAMPLES)

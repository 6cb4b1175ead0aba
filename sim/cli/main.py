"""The ``stickinsect`` command line."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from stickinsect.insect.errors import StickInsectError


def _command_urdf(arguments: argparse.Namespace) -> int:
    from stickinsect.insect.urdf import write_urdf

    print(write_urdf(arguments.output))
    return 0


def _command_bench(arguments: argparse.Namespace) -> int:
    from stickinsect.sim import bench

    unknown = sorted(set(arguments.stage or []) - set(bench.STAGES))
    if unknown:
        print(f"unknown stage(s) {unknown}; stages are {sorted(bench.STAGES)}", file=sys.stderr)
        return 2
    print(bench.format_table(bench.run(arguments.stage, arguments.calls)))
    return 0


def _add_config_options(parser: argparse.ArgumentParser) -> None:
    """One option per scalar field of the run's configuration, named after the field.

    Generated from the dataclasses so that every gain and parameter is settable from
    the command line and the CLI never falls out of step with the configuration.
    """
    import dataclasses

    from stickinsect.control import ControllerConfig
    from stickinsect.sim.config import SimulationConfig

    defaults = SimulationConfig()
    fields = [(f, getattr(defaults.controller, f.name)) for f in dataclasses.fields(ControllerConfig)]
    fields += [(f, getattr(defaults, f.name)) for f in dataclasses.fields(SimulationConfig) if f.name != "controller"]
    for field, default in fields:
        flag = "--" + field.name.replace("_", "-")
        if isinstance(default, bool):
            parser.add_argument(flag, dest=field.name, type=_parse_bool, default=None, metavar="{true,false}",
                                help=f"(default {default})")
        elif isinstance(default, (int, float)) or default is None:
            integer = "int" in str(field.type) and "float" not in str(field.type)
            parser.add_argument(flag, dest=field.name, type=_parse_integer if integer else _parse_float,
                                default=None, help=f"(default {default})")
        elif isinstance(default, str):
            parser.add_argument(flag, dest=field.name, default=None, help=f"(default {default})")


def _parse_bool(text: str) -> bool:
    lowered = text.lower()
    if lowered not in ("true", "false", "1", "0", "yes", "no"):
        raise argparse.ArgumentTypeError(f"expected true or false, got {text!r}")
    return lowered in ("true", "1", "yes")


def _parse_float(text: str) -> float | None:
    if text.lower() == "none":
        return None
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None


def _parse_integer(text: str) -> int | None:
    if text.lower() == "none":
        return None
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None


def _config_from_arguments(arguments: argparse.Namespace):
    import dataclasses

    from stickinsect.control import ControllerConfig
    from stickinsect.sim.config import SimulationConfig

    names = {f.name for f in dataclasses.fields(ControllerConfig)}
    names |= {f.name for f in dataclasses.fields(SimulationConfig)} - {"controller"}
    changes = {name: getattr(arguments, name) for name in names if getattr(arguments, name, None) is not None}
    return SimulationConfig().replace(**changes)


def _command_run(arguments: argparse.Namespace) -> int:
    from stickinsect.sim.simulation import Simulation

    simulation = Simulation(_config_from_arguments(arguments))
    recorder = None
    if arguments.save or arguments.spawn or arguments.connect or arguments.serve_web:
        from stickinsect.sim.viz import RerunRecorder

        recorder = RerunRecorder(
            simulation.robot,
            simulation.resolved_config.to_dict(),
            save_path=arguments.save,
            spawn=arguments.spawn,
            connect_url=arguments.connect,
            serve_web=arguments.serve_web,
            terrain=simulation.ground,
        )
        simulation.recorder = recorder
        if recorder.web_url:
            print(f"web viewer: {recorder.web_url}", flush=True)
    try:
        result = simulation.run(progress=not arguments.quiet)
        if arguments.summary:
            result.write_summary(arguments.summary)
        if not arguments.quiet:
            _print_summary(result, arguments.save)
        if arguments.serve_web:
            _serve_until_interrupted()
    finally:
        if recorder is not None:
            recorder.close()
    return 1 if result.fell else 0


def _print_summary(result, recording) -> None:
    metrics = result.metrics
    status = f"FELL ({result.fall_reason})" if result.fell else "walked"
    print(
        f"{status}: {metrics['duration_s']:.2f} s, mean forward speed "
        f"{metrics['mean_forward_speed'] * 1e3:.2f} mm/s (path speed {metrics['path_speed'] * 1e3:.2f} mm/s), "
        f"height rms error {metrics['height_rms_error'] * 1e3:.3f} mm, "
        f"{metrics['steps_per_second']:.0f} steps/s"
    )
    if recording:
        print(f"recording: {recording}")


def _serve_until_interrupted() -> None:
    """Keep the web viewer's server up after the run until Ctrl-C."""
    import time

    print("serving the recording to the web viewer; Ctrl-C to stop", flush=True)
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass


def _command_replay(arguments: argparse.Namespace) -> int:
    from stickinsect.sim.viz import replay

    replay(arguments.recording)
    return 0


def _command_results(arguments: argparse.Namespace) -> int:
    from stickinsect.sim.experiments import walks as results

    # The thesis's three speeds in both dynamics, and the tripod r = 1 it could not walk.
    cases = results.walk_cases(duration=arguments.duration)
    cases += results.walk_cases(ratios=(1.0,), dynamics=("exact", "thesis"), duration=arguments.duration)
    runs = results.run_walks(cases, processes=arguments.processes)
    table = results.results_markdown([run.summary() for run in runs])
    print(table)
    if arguments.output:
        arguments.output.write_text(table + "\n", encoding="utf-8")
    if arguments.figures:
        for case, run in zip(cases, runs):
            if case.dynamics == "exact" and case.method == "svd":
                results.write_figures(run, arguments.figures, f"walk_r{case.r:.2f}_{case.method}")
    return 0


def _command_compare_dynamics(arguments: argparse.Namespace) -> int:
    import stickinsect.insect as insect
    from stickinsect.sim.experiments.compare_dynamics import compare_thesis_and_exact, differences_markdown

    robot = insect.load()
    differences = compare_thesis_and_exact(robot, robot.initial_configuration(), arguments.samples, arguments.seed)
    print(differences_markdown(differences))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="stickinsect",
        description="Simulate and control Marvin's (1992) walking stick insect.",
    )
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")

    urdf = commands.add_parser("urdf", help="regenerate urdf/stick_insect.urdf from the parameters")
    urdf.add_argument("--output", type=Path, default=None, help="file to write")
    urdf.set_defaults(handler=_command_urdf)

    bench = commands.add_parser("bench", help="print microseconds per call of every stage")
    bench.add_argument("--stage", action="append", help="only this stage (repeatable)")
    bench.add_argument("--calls", type=int, default=2000, help="calls per timing (default 2000)")
    bench.set_defaults(handler=_command_bench)

    run = commands.add_parser("run", help="walk, optionally recorded to Rerun")
    _add_config_options(run)
    run.add_argument("--save", type=Path, default=None, help="write the recording to this .rrd file")
    run.add_argument("--summary", type=Path, default=None, help="write the summary JSON here")
    run.add_argument("--spawn", action="store_true", help="open a local Rerun viewer")
    run.add_argument("--connect", default=None, metavar="URL", help="stream to a remote Rerun viewer (gRPC URL)")
    run.add_argument("--serve-web", action="store_true", help="serve the browser viewer")
    run.add_argument("--quiet", action="store_true", help="no progress bar or summary line")
    run.set_defaults(handler=_command_run)

    table = commands.add_parser("results", help="rerun the thesis's walks (4.4) and tabulate them")
    table.add_argument("--duration", type=float, default=10.0, help="simulated seconds per walk (default 10)")
    table.add_argument("--processes", type=int, default=2, help="walks run in parallel (default 2)")
    table.add_argument("--output", type=Path, default=None, help="write the markdown table here")
    table.add_argument("--figures", type=Path, default=None, help="write Figs. 4.8-4.20 (PNG) here")
    table.set_defaults(handler=_command_results)

    compare = commands.add_parser("compare-dynamics", help="thesis (3.7) vs exact body accelerations on random stances")
    compare.add_argument("--samples", type=int, default=200, help="random states (default 200)")
    compare.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    compare.set_defaults(handler=_command_compare_dynamics)

    replay = commands.add_parser("replay", help="open a saved .rrd recording in the viewer")
    replay.add_argument("recording", type=Path)
    replay.set_defaults(handler=_command_replay)

    from stickinsect.sim.experiments import push_test as push_search, sweep
    from stickinsect.sim.service import server

    server.add_command(commands)
    push_search.add_command(commands)
    sweep.add_command(commands)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    arguments = parser.parse_args(argv)
    if not hasattr(arguments, "handler"):
        parser.print_help()
        return 0
    try:
        return arguments.handler(arguments)
    except StickInsectError as error:
        print(f"stickinsect: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())

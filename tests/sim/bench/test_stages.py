"""Every stage of ``stickinsect bench`` (sim/bench) imports what it runs: a name used at run
time but imported only under ``TYPE_CHECKING`` (``bench --stage loop`` once ended in a NameError
on ``SimulationConfig``) fails here, without timing anything. The stages themselves run in the
CLI smoke test (tests/sim/cli/test_smoke.py)."""

from __future__ import annotations

import ast
import importlib
import inspect

import pytest

from stickinsect.sim import bench


def _type_checking_names(tree: ast.Module) -> set[str]:
    """The names a module imports under ``if TYPE_CHECKING:`` only."""
    names: set[str] = set()
    for node in tree.body:
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            for statement in ast.walk(node):
                if isinstance(statement, ast.ImportFrom | ast.Import):
                    names.update(alias.asname or alias.name.split(".")[0] for alias in statement.names)
    return names


def _names_used_at_run_time(tree: ast.Module) -> set[str]:
    """The names the module's code loads, leaving out annotations (which ``from __future__
    import annotations`` never evaluates), the ``TYPE_CHECKING`` block itself, and the names
    it also imports at run time (a function's own import, as bench_env's)."""

    class Loads(ast.NodeVisitor):
        def __init__(self) -> None:
            self.names: set[str] = set()
            self.imported: set[str] = set()

        def visit_Import(self, node: ast.Import | ast.ImportFrom) -> None:
            self.imported.update(alias.asname or alias.name.split(".")[0] for alias in node.names)

        visit_ImportFrom = visit_Import

        def visit_If(self, node: ast.If) -> None:
            if not (isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"):
                self.generic_visit(node)

        def visit_arguments(self, node: ast.arguments) -> None:
            for default in [*node.defaults, *node.kw_defaults]:
                if default is not None:
                    self.visit(default)

        def visit_FunctionDef(self, node: ast.FunctionDef) -> None:
            for decorator in node.decorator_list:
                self.visit(decorator)
            self.visit(node.args)
            for statement in node.body:
                self.visit(statement)

        def visit_AnnAssign(self, node: ast.AnnAssign) -> None:
            self.visit(node.target)
            if node.value is not None:
                self.visit(node.value)

        def visit_Name(self, node: ast.Name) -> None:
            if isinstance(node.ctx, ast.Load):
                self.names.add(node.id)

    loads = Loads()
    loads.visit(tree)
    return loads.names - loads.imported


@pytest.mark.parametrize("stage", list(bench.STAGES))
def test_no_stage_uses_at_run_time_a_name_imported_for_annotations_only(stage):
    module = importlib.import_module(bench.STAGES[stage].split(":")[0])
    tree = ast.parse(inspect.getsource(module))
    misused = _type_checking_names(tree) & _names_used_at_run_time(tree)
    assert not misused, f"{module.__name__} uses {sorted(misused)} at run time but imports them under TYPE_CHECKING"


def test_the_check_finds_the_loop_stage_mistake():
    source = (
        "from typing import TYPE_CHECKING\n"
        "if TYPE_CHECKING:\n"
        "    from stickinsect.sim.config import SimulationConfig\n"
        "def best(config: SimulationConfig) -> float:\n"
        "    return 1.0\n"
        "def bench_loop(calls: int) -> list:\n"
        "    return [SimulationConfig(duration=calls * 1e-4)]\n"
    )
    tree = ast.parse(source)
    assert _type_checking_names(tree) & _names_used_at_run_time(tree) == {"SimulationConfig"}
    annotations_only = source.rsplit("def bench_loop", 1)[0]
    assert not _type_checking_names(ast.parse(annotations_only)) & _names_used_at_run_time(ast.parse(annotations_only))


def test_bench_help_lists_every_stage(capsys):
    from stickinsect.sim.cli.main import main

    assert main(["bench", "--help"]) == 0
    help_text = " ".join(capsys.readouterr().out.split())
    assert f"Stages: {', '.join(bench.STAGES)}." in help_text

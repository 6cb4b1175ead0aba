"""``python -m stickinsect`` and the ``stickinsect`` console script: the command line, with
SIGINT and SIGTERM answered from its first line (issue 26, D4).

Importing this module imports only :mod:`stickinsect.sim.signals` (the front doors of the
root and :mod:`stickinsect.sim` are lazy), so the handlers are in place about 0.1 s after
the interpreter starts, before the commands' modules load.
"""

from stickinsect.sim.signals import exit_on_signals


def main(argv: list[str] | None = None) -> int:
    """Run the command line (:func:`stickinsect.sim.cli.main`); its exit code. From here on
    SIGINT and SIGTERM end the start-up with 130 and 143 and no traceback
    (:func:`~stickinsect.sim.signals.exit_on_signals`); while the commands' modules import,
    the process ends without unwinding (nothing is open yet, and an extension module being
    initialised would turn the exit into an ImportError traceback)."""
    with exit_on_signals():
        with exit_on_signals(at_once=True):
            from stickinsect.sim.cli import main as run_command
            from stickinsect.sim.cli.commands import COMMANDS  # noqa: F401  the import-heavy part, here

        return run_command(argv)


if __name__ == "__main__":
    raise SystemExit(main())

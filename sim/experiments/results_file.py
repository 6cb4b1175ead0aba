"""A sweep's results file: one JSON line per finished case, appended as the case ends.

JSON lines rather than Parquet: a line is appended with one ``write`` on a file opened
``O_APPEND`` and made durable with ``fsync`` before the next case is counted, so a killed
sweep leaves every finished case readable and needs no new dependency (Parquet is written
per row group and has its footer at the end, so a killed writer leaves a file that no
reader opens). A kill in the middle of a ``write`` can leave at most one torn last line;
:class:`ResultsFile` drops it when it opens the file to resume, and skips, with a warning
naming it, a line that is not UTF-8 text (a damaged disk block, a binary file appended).

A line is ``{"config": ..., "summary": ..., "row": ...}``: the case's configuration as
given (:meth:`SimulationConfig.to_dict`, every field), the run's summary
(``SimulationResult.summary()``) and the command's own condensed row (a sweep's
:class:`~stickinsect.sim.experiments.sweep.SweepRow`, a push trial), or None. A case is
known by its whole configuration (:func:`case_key`), never by its index, so a resumed sweep
with other cases or another order still skips exactly the cases already run.
"""

from __future__ import annotations

import json
import os
import stat
import warnings
from pathlib import Path
from typing import Any

from stickinsect.errors import InvalidInputError
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.output_files import strict_json


def case_key(config: SimulationConfig | dict[str, Any]) -> str:
    """The identity of a case: its configuration's :meth:`~SimulationConfig.to_dict` as
    JSON with sorted keys (tuples and lists alike; floats written exactly, as ``repr``)."""
    values = config.to_dict() if isinstance(config, SimulationConfig) else config
    return json.dumps(values, sort_keys=True)


class ResultsFile:
    """A JSON-lines results file, opened to start anew or to resume.

    Parameters
    ----------
    path : str or Path
    resume : bool
        Keep the records already in the file (``records``) and append after them;
        otherwise the file is emptied. A missing file starts empty either way.

    Attributes
    ----------
    path : Path
    records : dict of str to dict
        The records read when resuming, by :func:`case_key` of their ``config`` (the first
        of a key wins), and those appended since.

    Raises
    ------
    InvalidInputError
        A line other than a torn last one is not a record (not JSON, or without a
        ``config``), naming the file and the line number; or the file cannot be opened or
        is not a regular file (it is opened without blocking: a FIFO would wait for ever).

    Warns
    -----
    UserWarning
        A line that is not UTF-8 text, naming the file and the line number; the line is
        skipped (its case runs again).
    """

    def __init__(self, path: str | Path, resume: bool) -> None:
        self.path = Path(path)
        self.records: dict[str, dict[str, Any]] = {}
        try:
            flags = os.O_RDWR | os.O_CREAT | os.O_APPEND | os.O_NONBLOCK | os.O_CLOEXEC
            self._descriptor = os.open(self.path, flags, 0o666)
        except OSError as error:
            raise InvalidInputError(f"cannot open the results file {str(self.path)!r}: {error.strerror}") from None
        if not stat.S_ISREG(os.fstat(self._descriptor).st_mode):
            os.close(self._descriptor)
            raise InvalidInputError(f"the results file {str(self.path)!r} is not a regular file")
        try:
            if resume:
                self._read_and_drop_a_torn_line()
            else:
                os.ftruncate(self._descriptor, 0)
        except BaseException:
            os.close(self._descriptor)
            raise

    def _read_and_drop_a_torn_line(self) -> None:
        with open(self._descriptor, "rb", closefd=False) as file:
            data = file.read()
        complete = data.rfind(b"\n") + 1  # a kill mid-write leaves a last line without its newline
        for number, raw in enumerate(data[:complete].splitlines(), start=1):
            try:
                line = raw.decode("utf-8")
            except UnicodeDecodeError as error:
                warnings.warn(
                    f"the results file {str(self.path)!r} has a line that is not UTF-8 text at line {number} "
                    f"(byte {error.start}); skipped, its case runs again",
                    stacklevel=4,
                )
                continue
            if not line.strip():
                continue
            try:
                record = json.loads(line)
                key = case_key(record["config"])
            except (ValueError, KeyError, TypeError):
                raise InvalidInputError(
                    f"the results file {str(self.path)!r} has a line that is not a case's record at line {number}"
                ) from None
            self.records.setdefault(key, record)
        if complete < len(data):
            os.ftruncate(self._descriptor, complete)

    def append(self, record: dict[str, Any]) -> None:
        """Append ``record`` as one line and flush it to disk (``fsync``) before returning."""
        line = (strict_json(record, sort_keys=True) + "\n").encode("utf-8")
        written = 0
        while written < len(line):
            written += os.write(self._descriptor, line[written:])
        os.fsync(self._descriptor)
        self.records.setdefault(case_key(record["config"]), record)

    def close(self) -> None:
        """Close the file (appending after that raises ``OSError``)."""
        os.close(self._descriptor)

    def __enter__(self) -> ResultsFile:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()


__all__ = ["ResultsFile", "case_key"]

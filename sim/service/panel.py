"""A live control panel for the simulation server, in a Jupyter notebook (ipywidgets).

The thesis's graphics client (4.3.1) had three panels, and so has :class:`ControlPanel`:

==================  ===========================================================
Control Settings    r, the leg gains, the time step, the update interval, the
                    duration and the force distribution; RESET, SIM and STOP;
                    a status line (simulated time, running or stopped, the last
                    run's outcome, the last error)
Legs                one slider per degree of freedom of the 24-number state
                    (body x, y, z, yaw, pitch, roll and the 18 leg joints): moved
                    while stopped, a slider sends STATE with the new pose; while
                    running, the sliders show the live state of UPDATE messages
Graphics            an embedded Rerun viewer of the stream at ``viewer_url``
                    (needs the ``rerun-notebook`` package), else how to open one
==================  ===========================================================

The panel talks to the server only through a :class:`stickinsect.sim.service.client.SimulationClient` (or
anything with its interface). It never blocks on the server's pushes: :meth:`ControlPanel.poll`
drains the UPDATE and DONE messages received so far and refreshes the widgets; a notebook
calls it from a periodic task (:meth:`ControlPanel.start_polling`), a test calls it directly.

Sliders show millimetres and degrees; the state they send and receive is the thesis's
joint-space position in SI units (m, rad).
"""

from __future__ import annotations

import asyncio
import html
import math
import os
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

import ipywidgets as widgets
import numpy as np

from stickinsect.errors import InvalidInputError, StickInsectError
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, InsectParameters
from stickinsect.sim.config import SimulationConfig, field_setting
from stickinsect.sim.service.panel_fields import DegreeOfFreedom, default_settings, degrees_of_freedom
from stickinsect.sim.service.protocol import STATE_SIZE, TABLE_FIELDS

if TYPE_CHECKING:  # annotations only
    from stickinsect.sim.service.client import SimulationClient

#: Height (px) of the embedded viewer.
VIEWER_HEIGHT = 480
#: Version of the ``rerun-notebook`` package that matches rerun-sdk 0.41.
RERUN_NOTEBOOK_REQUIREMENT = "rerun-notebook==0.41.0"


_ERRORS = (StickInsectError, OSError)  # a server's refusal, a bad value, a lost connection
_DESCRIPTION_STYLE = {"description_width": "110px"}
_SLIDER_STYLE = {"description_width": "95px"}
_FIELD_LAYOUT = widgets.Layout(width="260px")
_BUTTON_LAYOUT = widgets.Layout(width="84px")


# --------------------------------------------------------------------------- Legs
def _slider(dof: DegreeOfFreedom) -> widgets.FloatSlider:
    return widgets.FloatSlider(
        value=min(max(0.0, dof.lower), dof.upper) * dof.scale,
        min=dof.lower * dof.scale,
        max=dof.upper * dof.scale,
        step=0.1,
        description=f"{dof.label} ({'°' if dof.unit == 'deg' else dof.unit})",
        readout_format=".1f",
        continuous_update=False,
        style=_SLIDER_STYLE,
        layout=widgets.Layout(width="245px"),
    )


# --------------------------------------------------------------- Control Settings
def _button(description: str, style: str, tooltip: str, action: Callable[[], object]) -> widgets.Button:
    button = widgets.Button(description=description, button_style=style, tooltip=tooltip, layout=_BUTTON_LAYOUT)
    button.on_click(lambda _: action())
    return button


# ----------------------------------------------------------------------- Graphics
def graphics_section(viewer_url: str | None, height: int = VIEWER_HEIGHT) -> widgets.Widget:
    """The Graphics panel: a Rerun viewer connected to ``viewer_url``, or instructions.

    Parameters
    ----------
    viewer_url : str or None
        A Rerun gRPC URL the run is streamed to, e.g.
        ``"rerun+http://127.0.0.1:9876/proxy"`` (:func:`~stickinsect.sim.service.processes.start_rerun_proxy`).
    height : int
        Viewer height in pixels.

    Returns
    -------
    ipywidgets.Widget
        The ``rerun_notebook`` viewer widget when that package imports (it is not a
        dependency of rerun-sdk: ``pip install rerun-notebook==0.41.0``); otherwise an
        HTML note saying how to install it, or to open a native viewer with
        ``rerun --connect URL``. Never raises for a missing package.

    Notes
    -----
    The viewer's JavaScript and Wasm come from the address in the environment variable
    ``RERUN_NOTEBOOK_ASSET``. Unless it is set, it is set here to ``serve-local``: a small
    HTTP server in the kernel serves them from the installed package, so the viewer works
    without internet (rerun-notebook's own default fetches them from app.rerun.io). The
    browser must run on the machine of the kernel, as it must anyway to reach a loopback
    stream.
    """
    if viewer_url is None:
        return widgets.HTML(
            "<p>No Rerun stream: pass <code>viewer_url</code> (a <code>rerun+http://…/proxy</code> URL the run "
            "is streamed to) to embed a live viewer.</p>"
        )
    os.environ.setdefault("RERUN_NOTEBOOK_ASSET", "serve-local")
    try:
        import rerun_notebook  # lazy: optional, and it loads the viewer's assets on import
    except ImportError as error:
        url = html.escape(viewer_url)
        return widgets.HTML(
            f"<p>No embedded viewer ({html.escape(str(error))}): <code>pip install {RERUN_NOTEBOOK_REQUIREMENT}"
            f"</code> to embed one. Meanwhile open a native viewer on the stream: <code>rerun --connect {url}</code>."
            "</p>"
        )
    # rerun.notebook.Viewer wraps this widget but can only display itself, not nest in a layout.
    return rerun_notebook.Viewer(width="auto", height=height, url=viewer_url)


# -------------------------------------------------------------------------- panel
class ControlPanel:
    """The three panels of the thesis's graphics client, on a simulation server.

    Parameters
    ----------
    client : SimulationClient
        A connected client (:mod:`stickinsect.sim.service.client`); the panel sends every command through it.
    viewer_url : str, optional
        Rerun gRPC URL of the run's stream, shown in the Graphics panel
        (:func:`graphics_section`).
    parameters : InsectParameters
        Source of the Legs sliders' joint ranges.

    Attributes
    ----------
    widget : ipywidgets.Widget
        The whole panel; a notebook displays the panel itself (``display(panel)``).
    settings : dict of str to ipywidgets.FloatText
        The numeric Control Settings by client keyword (``r``, ``leg_kp``, ``leg_kd``,
        ``time_step``, ``time_interval``, ``duration``).
    r_slider : ipywidgets.FloatSlider
        A slider for r, kept equal to ``settings["r"]``.
    method : ipywidgets.Dropdown
        The force distribution, ``"svd"`` or ``"qp"``.
    reset_button, sim_button, stop_button : ipywidgets.Button
        RESET, SIM and STOP.
    sliders : list of ipywidgets.FloatSlider
        The 24 Legs sliders in state order (mm and degrees).
    status : ipywidgets.HTML
        The status line.
    time : float
        Simulated time (s) of the last reply or UPDATE.
    running : bool
        Whether the server is running a simulation, as last heard.
    error : str or None
        Message of the last failed command, None after a successful one.
    last_run : dict or None
        The last DONE message (``fell``, ``fall_reason``, ``metrics``).
    """

    def __init__(
        self, client: SimulationClient, viewer_url: str | None = None, parameters: InsectParameters = DEFAULT_PARAMETERS
    ) -> None:
        self.client = client
        self.time = 0.0
        self.running = False
        self.error: str | None = None
        self.last_run: dict[str, Any] | None = None
        self._state = np.zeros(STATE_SIZE)
        self._syncing = False
        self._poll_task: asyncio.Task | None = None
        self.dofs = degrees_of_freedom(parameters)
        self._build_settings()
        self._build_legs()
        self.status = widgets.HTML()
        self.widget = self._layout(graphics_section(viewer_url))
        self.sync()

    # ------------------------------------------------------------------ building
    def _build_settings(self) -> None:
        self._settings = {setting.name: setting for setting in default_settings()}
        self._applied = {setting.name: setting.default for setting in self._settings.values()}
        self.settings = {
            setting.name: widgets.FloatText(
                value=setting.default, description=setting.label, style=_DESCRIPTION_STYLE, layout=_FIELD_LAYOUT
            )
            for setting in self._settings.values()
        }
        for name, field in self.settings.items():
            field.observe(lambda change, name=name: self._on_setting(name, change["new"]), names="value")
        r = self._settings["r"]
        self.r_slider = widgets.FloatSlider(
            value=r.default,
            min=r.schema.minimum,
            max=r.schema.maximum,
            step=0.01,
            description="r slider",
            continuous_update=False,
            style=_DESCRIPTION_STYLE,
            layout=_FIELD_LAYOUT,
        )
        self.r_slider.observe(self._on_r_slider, names="value")
        method = field_setting("method")
        self.method = widgets.Dropdown(
            options=method.allowed(),
            value=SimulationConfig().controller.method,
            description="method",
            tooltip=method.help,
            style=_DESCRIPTION_STYLE,
            layout=_FIELD_LAYOUT,
        )
        self.method.observe(self._on_method, names="value")
        self.reset_button = _button("RESET", "", "back to the initial condition (4.4)", self.reset)
        self.sim_button = _button("SIM", "success", "run for the duration with these settings", self.sim)
        self.stop_button = _button("STOP", "danger", "end the run", self.stop)

    def _build_legs(self) -> None:
        self.sliders = [_slider(dof) for dof in self.dofs]
        for dof, slider in zip(self.dofs, self.sliders, strict=True):
            slider.observe(lambda change, dof=dof: self._on_slider(dof, change["new"]), names="value")

    def _layout(self, graphics: widgets.Widget) -> widgets.Widget:
        def panel(title: str, body: widgets.Widget) -> widgets.Widget:
            return widgets.VBox(
                [widgets.HTML(f"<h3 style='margin:4px 0'>{title}</h3>"), body],
                layout=widgets.Layout(border="1px solid #ccc", padding="6px", margin="4px"),
            )

        s = self.settings
        control = widgets.VBox(
            [
                s["r"],
                self.r_slider,
                s["leg_kp"],
                s["leg_kd"],
                self.method,
                s["time_step"],
                s["time_interval"],
                s["duration"],
                widgets.HBox([self.reset_button, self.sim_button, self.stop_button], layout=_FIELD_LAYOUT),
                self.status,
            ]
        )
        legs = widgets.GridBox(self.sliders, layout=widgets.Layout(grid_template_columns="repeat(3, 250px)"))
        return widgets.VBox(
            [
                panel("Graphics", graphics),
                widgets.HBox(
                    [panel("Control Settings", control), panel("Legs", legs)],
                    layout=widgets.Layout(flex_flow="row wrap"),
                ),
            ]
        )

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.widget)

    # ------------------------------------------------------------------ commands
    @property
    def state(self) -> np.ndarray:
        """The 24-number state (m, rad) last heard from the server (a copy)."""
        return self._state.copy()

    def slider(self, label: str) -> widgets.FloatSlider:
        """The Legs slider of one degree of freedom, by its label (``"L2 femur"``, ``"body z"``)."""
        for dof in self.dofs:
            if dof.label == label:
                return self.sliders[dof.index]
        raise InvalidInputError(f"no degree of freedom {label!r}; they are {[dof.label for dof in self.dofs]}")

    def reset(self) -> None:
        """RESET: the server's insect back to the initial condition."""
        self._run(self.client.reset)

    def sim(self) -> None:
        """SIM: run for the duration with every setting of the panel."""
        values = {name: self.settings[name].value for name in self._settings}
        if self._check_all(values):
            self._run(self.client.sim, values.pop("duration"), method=self.method.value, **values)

    def stop(self) -> None:
        """STOP: end the run at the server's next step."""
        self._run(self.client.stop)

    def sync(self) -> None:
        """Read the server's state and time (STATE without arguments) and show them."""
        self._run(self.client.state)

    def poll(self) -> list[dict[str, Any]]:
        """Drain the UPDATE and DONE messages received so far and refresh the widgets.

        The sliders show the last UPDATE's state. After a DONE (the run ended: its
        duration, a STOP, a fall or a failure of the numerics, whose message the status
        line then shows) the panel reads the final state with :meth:`sync`.

        Returns
        -------
        list of dict
            The messages drained, oldest first.
        """
        messages = self.client.updates()
        latest, ended = None, False
        for message in messages:
            if message.get("command") == "UPDATE":
                latest, ended = message, False
            elif message.get("command") == "DONE":
                latest, ended = None, True
                self.last_run = message
        if latest is not None:
            self._show(float(latest["time"]), latest["state"], bool(latest.get("running", True)))
        elif ended:
            self.sync()
            if self.last_run is not None and self.last_run.get("ok") is False:
                self._fail(str(self.last_run.get("error", {}).get("message", "the run failed")))
        return messages

    def start_polling(self, period: float = 0.1) -> None:
        """Call :meth:`poll` every ``period`` seconds from the running asyncio loop
        (in Jupyter: the kernel's, between cell executions).

        Raises
        ------
        RuntimeError
            No asyncio loop is running (a plain script: call :meth:`poll` or :meth:`wait`).
        """
        self.stop_polling()
        self._poll_task = asyncio.get_running_loop().create_task(self._poll_forever(period))

    def stop_polling(self) -> None:
        """End the periodic polling of :meth:`start_polling`, if any."""
        if self._poll_task is not None:
            self._poll_task.cancel()
            self._poll_task = None

    def wait(self, timeout: float = 60.0, period: float = 0.02) -> bool:
        """Poll until the run in progress ends (a script's or a test's SIM, then wait).

        Returns
        -------
        bool
            True if the run has ended, False if ``timeout`` seconds passed first.
        """
        deadline = time.monotonic() + timeout
        while self.running and time.monotonic() < deadline:
            time.sleep(period)
            self.poll()
        return not self.running

    async def _poll_forever(self, period: float) -> None:
        while True:
            self.poll()
            await asyncio.sleep(period)

    # ------------------------------------------------------------------ plumbing
    def _run(self, command: Callable[..., Any], *args: Any, **kwargs: Any) -> bool:
        """Send one command; show its reply, or its error in the status line."""
        try:
            reply = command(*args, **kwargs)
        except _ERRORS as error:
            self._fail(_message(error))
            return False
        self.error = None
        self._show_settings(reply.raw)
        self._show(reply.time, reply.state, reply.running)
        return True

    def _show_settings(self, raw: dict[str, Any]) -> None:
        """Show the server's settings of a reply that carries them (``parameters``)."""
        parameters = raw.get("parameters")
        if not isinstance(parameters, dict):
            return
        values = {name: parameters.get(TABLE_FIELDS[name]) for name in self._settings if TABLE_FIELDS.get(name)}
        values["time_interval"] = raw.get("time_interval")
        with self._synchronising():
            for name, value in values.items():
                if isinstance(value, (int, float)):
                    self.settings[name].value = self._applied[name] = float(value)
            self.r_slider.value = self.settings["r"].value
            if parameters.get("method") in self.method.options:
                self.method.value = parameters["method"]

    def _check_all(self, values: dict[str, float]) -> bool:
        try:
            for name, value in values.items():
                self._settings[name].check(value)
        except InvalidInputError as error:
            self._fail(str(error))
            return False
        return True

    def _fail(self, message: str) -> None:
        self.error = message
        self._refresh_status()

    def _show(self, sim_time: float, state: Sequence[float], running: bool) -> None:
        """Show a state from the server, without echoing it back as STATE."""
        self.time, self.running = float(sim_time), bool(running)
        self._state = np.asarray(state, dtype=float).reshape(STATE_SIZE).copy()
        with self._synchronising():
            for dof, slider in zip(self.dofs, self.sliders, strict=True):
                slider.value = self._state[dof.index] * dof.scale  # clamped to the slider's range
                slider.disabled = self.running
        self._refresh_status()

    @contextmanager
    def _synchronising(self) -> Iterator[None]:
        """Widgets changed inside this block are the panel's own doing: send nothing."""
        previous, self._syncing = self._syncing, True
        try:
            yield
        finally:
            self._syncing = previous

    def _set_quietly(self, widget: widgets.Widget, value: Any) -> None:
        with self._synchronising():
            widget.value = value

    def _on_slider(self, dof: DegreeOfFreedom, value: float) -> None:
        if self._syncing:
            return
        if self.running:
            self._fail("the pose can be changed only while the simulation is stopped")
            self._set_quietly(self.sliders[dof.index], self._state[dof.index] * dof.scale)
            return
        pose = self._state.copy()
        pose[dof.index] = value / dof.scale
        if not self._run(self.client.state, state=pose.tolist()):
            self._set_quietly(self.sliders[dof.index], self._state[dof.index] * dof.scale)

    def _on_setting(self, name: str, value: float) -> None:
        if self._syncing:
            return
        accepted = self._check_all({name: value})
        if accepted and self._settings[name].live:
            accepted = self._run(self.client.state, **{name: value})
        if not accepted:
            self._set_quietly(self.settings[name], self._applied[name])
            return
        self._applied[name] = value
        if name == "r":
            self._set_quietly(self.r_slider, value)

    def _on_r_slider(self, change: dict[str, Any]) -> None:
        if not self._syncing:
            self.settings["r"].value = change["new"]

    def _on_method(self, change: dict[str, Any]) -> None:
        if not self._syncing and not self._run(self.client.state, method=change["new"]):
            self._set_quietly(self.method, change["old"])

    @property
    def status_text(self) -> str:
        """The status line as plain text: time, running or stopped, last run, error."""
        text = " · ".join(self._status_parts())
        return text if self.error is None else f"{text} · error: {self.error}"

    def _status_parts(self) -> list[str]:
        parts = [f"t = {self.time:.3f} s", "running" if self.running else "stopped"]
        if self.last_run is not None:
            parts.append(_run_outcome(self.last_run))
        return parts

    def _refresh_status(self) -> None:
        text = html.escape(" · ".join(self._status_parts()))
        if self.error is not None:
            text += f"<br><span style='color:#c00'>error: {html.escape(self.error)}</span>"
        self.status.value = text


def _message(error: Exception) -> str:
    """What the status line says of an error: a server's own message, else the error's."""
    return str(getattr(error, "message", None) or error)


def _run_outcome(done: dict[str, Any]) -> str:
    """One phrase for a DONE message: how the last run ended."""
    if done.get("ok") is False:
        return "last run: failed"
    if done.get("fell"):
        return f"last run: fell ({done.get('fall_reason')})"
    speed = done.get("metrics", {}).get("mean_forward_speed")
    if isinstance(speed, (int, float)) and math.isfinite(speed):
        return f"last run: walked, {speed * 1e3:.1f} mm/s"
    return "last run: ended"


__all__ = [
    "ControlPanel",
    "graphics_section",
]

"""The studio's web page (Panel and Bokeh, served locally with no CDN): ``geomotion studio``.

The page binds Bokeh glyphs and Panel widgets to a
:class:`~geomotion.studio.locomotion_tab.LocomotionTab`: the constraint-curvature heat map of
the chosen direction, the shape bounds, the drawn gait through draggable control points (drag,
tap to add, select and Backspace to delete), the readout of the library's numbers on every edit,
"optimise" with the optimum drawn beside the drawing, and exports (CSV readable by ``geomotion
displacement --gait csv``, JSON) with the equivalent command line.
"""

from __future__ import annotations

from typing import Any

from geomotion.studio.locomotion_view import locomotion_page

__all__ = ["free_port", "serve_studio", "studio_tab"]


def studio_tab(system: str) -> str:
    """Which tab shows ``system``: ``"fixed base"`` for a mechanism, else ``"locomotion"``.

    Parameters
    ----------
    system : str
        A catalogue name, a ``.toml`` file (a chain or a locomotor) or a saved fit.

    Returns
    -------
    str
        Raises the library's error (one line) when neither tab can show it.
    """
    from geomotion.errors import GeomotionError, InvalidParameterError, UnknownSystemError
    from geomotion.studio.fixed_base_session import FixedBaseSession
    from geomotion.studio.locomotion_session import LocomotionSession
    from geomotion.systems import is_robot_name
    from geomotion.systems.catalogue import CATALOGUE
    from geomotion.systems.locomotors import LOCOMOTORS

    if is_robot_name(system):
        raise InvalidParameterError(
            f"the studio has no tab for URDF robots ({system!r}) yet: plan them with "
            f"`geomotion plan {system} …` (--plot draws the paths in 3-D)"
        )
    if system in LOCOMOTORS or system.endswith((".npz", ".json")):
        LocomotionSession(system)
        return "locomotion"
    try:
        FixedBaseSession(system)
    except GeomotionError as fixed:
        try:
            LocomotionSession(system)
        except GeomotionError as moving:
            if isinstance(fixed, UnknownSystemError) and isinstance(moving, UnknownSystemError):
                raise UnknownSystemError(
                    f"unknown system {system!r}; the studio shows the locomotors "
                    f"({', '.join(LOCOMOTORS)}), the fixed-base mechanisms "
                    f"({', '.join(sorted(CATALOGUE))}), a .toml file or a saved fit"
                ) from None
            if isinstance(fixed, UnknownSystemError):
                raise moving from None
            if isinstance(moving, UnknownSystemError):
                raise fixed from None
            raise type(fixed)(f"{fixed}; as a locomotor: {moving}") from None
        return "locomotion"
    return "fixed base"


def serve_studio(
    system: str = "low-re-swimmer", *, port: int = 0, open_browser: bool = True
) -> Any:
    """Serve the studio on 127.0.0.1 (all resources from the local server, no CDN).

    Parameters
    ----------
    system : str
        The system shown first: a locomotor (locomotion tab) or a fixed-base mechanism (the
        fixed-base tab opens first).
    port : int
        TCP port (0: a free one).
    open_browser : bool
        Open the page in the user's browser.

    Returns
    -------
    panel.io.server.Server
        Running in a thread until stopped (``server.stop()``); its port is ``server.port``.

    Notes
    -----
    Limits BLAS to one thread in this process (:func:`geomotion.blas.limit_blas_threads`):
    the page's readouts are many small matrix products, which multithreaded OpenBLAS slows
    down on a busy machine.
    """
    import panel as pn

    from geomotion.blas import limit_blas_threads
    from geomotion.studio.fixed_base_page import fixed_base_page

    # the page's hot paths are many small matrix products: one BLAS thread (geomotion.blas)
    limit_blas_threads()
    fixed_base = studio_tab(system) == "fixed base"
    pn.extension(inline=True)
    port = port or free_port()
    return pn.serve(
        {
            "studio": lambda: pn.Tabs(
                ("locomotion", locomotion_page() if fixed_base else locomotion_page(system)),
                ("fixed base", fixed_base_page(system) if fixed_base else fixed_base_page()),
                active=1 if fixed_base else 0,
            )
        },
        port=port,
        address="127.0.0.1",
        show=open_browser,
        threaded=True,
        title="geomotion studio",
        websocket_origin=[f"127.0.0.1:{port}", f"localhost:{port}"],
    )


def free_port() -> int:
    """A TCP port on 127.0.0.1 that is free now.

    Returns
    -------
    int
    """
    import socket

    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])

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

__all__ = ["free_port", "locomotion_page", "serve_studio"]


def serve_studio(
    system: str = "low-re-swimmer", *, port: int = 0, open_browser: bool = True
) -> Any:
    """Serve the studio on 127.0.0.1 (all resources from the local server, no CDN).

    Parameters
    ----------
    system : str
        The locomotor shown first.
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
    Limits BLAS to one thread in this process (threadpoolctl): the page's readouts are many
    small matrix products, which multithreaded OpenBLAS slows down on a busy machine.
    """
    import panel as pn
    from threadpoolctl import threadpool_limits

    # the page's hot paths are many small matrix products: one BLAS thread each (multithreaded
    # OpenBLAS is several times slower on them when the machine is busy)
    threadpool_limits(limits=1, user_api="blas")
    pn.extension(inline=True)
    port = port or free_port()
    return pn.serve(
        {"studio": lambda: pn.Tabs(("locomotion", locomotion_page(system)))},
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

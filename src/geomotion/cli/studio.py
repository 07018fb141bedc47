"""``geomotion studio``: the interactive studio in the browser (issue 14)."""

from __future__ import annotations

import time

import click

from geomotion.cli.common import friendly

__all__ = ["studio"]


@click.command()
@click.argument("system", default="low-re-swimmer")
@click.option("--port", type=click.IntRange(0, 65535), default=0, help="TCP port (0: a free one)")
@click.option("--no-browser", is_flag=True, help="do not open the page in a browser")
@friendly
def studio(system: str, port: int, no_browser: bool) -> None:
    """Design gaits and plans in the browser (a locomotion tab and a fixed-base tab).

    SYSTEM (default low-re-swimmer) is a locomotor, a fixed-base mechanism, a .toml file or a
    saved fit; its tab opens first. Serves a page on 127.0.0.1 (no network, no CDN) until
    Ctrl-C.
    """
    from geomotion.studio.app import free_port, serve_studio, studio_tab

    studio_tab(system)  # an unknown or unsuitable system is one error line, before serving
    port = port or free_port()
    server = serve_studio(system, port=port, open_browser=not no_browser)
    click.echo(f"geomotion studio at http://127.0.0.1:{port}/studio (Ctrl-C stops it)")
    try:
        while server.is_alive():
            time.sleep(0.2)
    except KeyboardInterrupt:
        pass
    finally:
        server.stop()
    click.echo("studio stopped")
